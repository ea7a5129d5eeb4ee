#include "mfstab/finite_body_problem.hpp"

#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/run.hpp"
#include "mfstab/stability.hpp" // plane_stretch

#include <algorithm>

namespace mfstab {

FiniteBody make_finite_body(const FiniteBodyRequest& r, const SceneKinds& kinds) {
  if (int(!r.mesh.empty()) + int(r.lattice != 0) + int(!r.scene.empty()) != 1)
    throw InvalidInput("give one of a mesh file, a lattice size and a scene file");
  if (!(r.lambda1 > 0.0) || !(r.lambda2 > 0.0))
    throw InvalidInput("stretches (" + num(r.lambda1) + ", " + num(r.lambda2) +
                       "): must be positive");
  FiniteBody b;
  b.spec = r.spec;
  b.density = r.spec.density;
  ParticleModel<2> model;
  if (!r.mesh.empty()) {
    const SimplexMesh<2> mesh = read_gmsh<2>(r.mesh);
    if (!r.spacing_given) b.spec.spacing = mean_edge_length<2>(mesh);
    model = model_from_mesh(mesh, b.spec.integration, b.spec.spacing);
    for (const auto& e : mesh.elements)
      b.cells.push_back({e[0], e[1], e[2]});
    b.mesh_nodes = mesh.nodes.size();
    b.mesh_triangles = mesh.elements.size();
    if (r.fix == HeldNodes::boundary) {
      b.fixed.assign(model.num_particles() * 2, 0);
      for (int n : boundary_nodes<2>(mesh))
        b.fixed[2 * n] = b.fixed[2 * n + 1] = 1;
    } else if (r.lambda1 != 1.0 || r.lambda2 != 1.0) {
      throw InvalidInput("a stretched free mesh is not in equilibrium: hold its boundary (fix "
                         "boundary) with the stretches lambda1, lambda2");
    }
  } else if (r.lattice != 0) {
    if (r.lattice < 3 || r.lattice > 2000)
      throw InvalidInput("lattice = " + std::to_string(r.lattice) + ": allowed 3 to 2000");
    model = make_lattice(b.spec.arrangement, r.lattice, r.lattice, b.spec.spacing,
                         b.spec.integration, true);
  }
  if (!r.scene.empty()) {
    Scene scene = Scene::from_file(r.scene);
    for (const std::string& a : r.sets)
      scene.set(a);
    SceneBody2D body = scene_modes_body(std::move(scene), kinds);
    b.system = std::move(body.system);
    b.owned = std::move(body.force);
    b.configuration = std::move(body.configuration);
    b.fixed = std::move(body.fixed);
    b.density = body.density;
    if (body.kernel) b.spec.kernel = *body.kernel;
    b.loaded_strain = body.loaded_strain;
    b.omega2_unit = body.omega2_unit;
  } else {
    b.owned = std::make_unique<InternalForce<2>>(std::move(model), b.spec.kernel, r.material);
    b.configuration =
        homogeneous_configuration(b.owned->model(), plane_stretch(r.lambda1, r.lambda2));
  }
  if (std::find(b.fixed.begin(), b.fixed.end(), 1) == b.fixed.end()) b.fixed.clear();
  return b;
}

} // namespace mfstab
