#include "mfstab/taylor_bar_scene.hpp"

#include "mfstab/history_material.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/j2_scene_material.hpp"
#include "mfstab/loop_scene.hpp"
#include "mfstab/mesh_unfolding.hpp"
#include "mfstab/taylor_bar_mesh.hpp"
#include "mfstab/taylor_bar_observer.hpp"
#include "mfstab/time_step_choice.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace mfstab {

TaylorBarSettings read_taylor_bar_settings(const Scene& s) {
  TaylorBarSettings t;
  t.spec = read_discretisation(s, 3);
  t.resolution = s.text("taylor.resolution", "coarse");
  // quarter: two symmetry planes; full: the whole bar on its own mesh; unfolded: the whole bar on
  // the quarter's mesh and its three mirror images (mesh_unfolding.hpp), which the quarter with
  // mirror particles must equal under symmetric motion
  t.model = s.text("taylor.model", "quarter");
  if (t.model != "quarter" && t.model != "full" && t.model != "unfolded")
    throw InvalidInput("taylor.model = '" + t.model + "': allowed are quarter, full, unfolded");
  t.element_size = s.number("taylor.element_size", 0.0) > 0.0
                       ? s.number("taylor.element_size", 0.0)
                       : taylor_bar_element_size(t.resolution);
  t.velocity = s.number("taylor.velocity", 227.0, 0.0, 1e4);
  for (const char* key : {"taylor.snapshot1", "taylor.snapshot2", "taylor.snapshot3"})
    t.snapshots.push_back(s.number(key, key[15] == '1' ? 15e-6 : key[15] == '2' ? 30e-6 : 60e-6));
  t.material = read_j2_material(s);
  t.wall_position = s.number("wall.position", 0.0, -1.0, 1.0);
  t.wall_omega_dt = s.number("wall.omega_dt", 0.5, 1e-3, 1.5);
  // the mesh: a given .msh, or generated from the .geo at the resolution's element size
  t.mesh_file = scene_relative_path(s, s.text("mesh.file", ""));
  t.geo = scene_relative_path(s, s.text("mesh.geo", "../meshes/taylor_bar.geo"));
  t.cache = s.text("mesh.cache", "out/meshes");
  t.gmsh = s.text("mesh.gmsh", "gmsh");
  // taylor.particle_quadrature = false: the tetrahedra's stress points alone carry the volume
  // (the README's experiment; the paper's arrangement, the default, integrates at both)
  t.particle_quadrature = s.boolean("taylor.particle_quadrature", true);
  // the quarter's symmetry planes X = 0 and Y = 0 by mirror particles (mirror_planes.hpp): the
  // kernels there two-sided as in the whole bar; taylor.mirror_particles = false leaves them
  // one-sided, as at a free surface (the README's comparison)
  t.mirror_particles = s.boolean("taylor.mirror_particles", true) && t.quarter();
  return t;
}

namespace {

MirrorPlanes<3> quarter_planes() {
  MirrorPlanes<3> planes;
  planes.mirrored = {true, true, false};
  return planes;
}

// The cylinder's radius: the largest distance from the axis of the face's particles.
double bar_radius(const ParticleModel<3>& m, double z_min, double h) {
  double R = 0.0;
  for (const Vec3& X : m.X)
    if (X(2) < z_min + 1e-6 * h) R = std::max(R, std::hypot(X(0), X(1)));
  return R;
}

// The particles and quadrature points of the bar's mesh (generated on the first run), and its
// mesh's size for the record.
struct BarModel {
  ParticleModel<3> model;
  std::string mesh;
  std::size_t tetrahedra = 0;
  double h = 0.0; // mean edge length (m)
};

BarModel bar_model(const TaylorBarSettings& t) {
  const bool unfolded = t.model == "unfolded";
  BarModel b;
  b.mesh = t.mesh_file.empty() ? generate_taylor_bar_mesh(t.gmsh, t.geo, t.element_size,
                                                          t.quarter() || unfolded, t.cache)
                               : t.mesh_file;
  const std::string& msh = b.mesh;
  if (gmsh_dimension(msh) != 3)
    throw InvalidInput("mesh '" + msh + "' holds no tetrahedra: the Taylor bar needs a 3D mesh");
  SimplexMesh<3> mesh = read_gmsh<3>(msh);
  if (unfolded) mesh = unfold_mesh<3>(mesh, quarter_planes(), 1e-6 * t.element_size);
  require_memory(double(mesh.nodes.size() + mesh.elements.size()) * bytes_per_particle(3),
                 "the mesh '" + msh + "'");
  b.tetrahedra = mesh.elements.size();
  b.h = mean_edge_length<3>(mesh);
  try {
    b.model = model_from_mesh<3>(mesh, t.spec.integration, b.h);
  } catch (const DegenerateDiscretisation& e) {
    throw InvalidInput("mesh '" + msh + "': " + e.what());
  }
  if (!t.particle_quadrature) {
    std::vector<QuadraturePoint<3>> qs;
    for (const QuadraturePoint<3>& q : b.model.quadrature)
      if (q.is_stress_point()) qs.push_back({q.X, q.volume / parent_centroid_fraction(3), -1});
    b.model.quadrature = qs;
  }
  if (t.mirror_particles) b.model.mirrors = quarter_planes();
  return b;
}

// The observer's particle and point sets, and the symmetry planes' velocity conditions.
std::unique_ptr<TaylorBarObserver> bar_observer(const TaylorBarSettings& t, ParticleSystem<3>& sys,
                                                const BarModel& b, double z_min, double z_max) {
  const ParticleModel<3>& m = sys.force().model();
  const double h = b.h;
  const bool quarter = t.quarter();
  auto obs = std::make_unique<TaylorBarObserver>();
  obs->wall = t.wall_position;
  obs->fraction = quarter ? 0.25 : 1.0;
  obs->snapshot_times = t.snapshots;
  VelocityCondition plane_x, plane_y; // symmetry planes hold the normal velocity
  plane_x.component = 0, plane_y.component = 1;
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const Vec3& X = m.X[I];
    if (X(2) < z_min + 1e-6 * h) obs->face.push_back(int(I));
    if (X(2) > z_max - 1e-6 * h) obs->free_end.push_back(int(I));
    if (quarter && std::abs(X(0)) < 1e-6 * h) plane_x.particles.push_back(int(I));
    if (quarter && std::abs(X(1)) < 1e-6 * h) plane_y.particles.push_back(int(I));
  }
  for (std::size_t q = 0; q < m.quadrature.size(); ++q)
    if (m.quadrature[q].X(1) > -1e-6 * h && m.quadrature[q].X(1) <= 0.5 * h)
      obs->section.push_back(q);
  obs->wall_reference = z_min;
  obs->rim = taylor_surface_points(sys.force(), bar_radius(m, z_min, h), z_min, h, quarter);
  obs->at_particles = first_order_points(sys.force(), m.X);
  obs->h = h;
  if (quarter) {
    if (plane_x.particles.empty() || plane_y.particles.empty())
      throw InvalidInput("taylor.model = 'quarter' but the mesh '" + b.mesh +
                         "' has no nodes on the plane x = 0 or y = 0");
    sys.add_velocity_condition(plane_x);
    sys.add_velocity_condition(plane_y);
  }
  return obs;
}

// The model as summary.json records it.
nlohmann::json model_json(const TaylorBarSettings& t, const BarModel& b,
                          const ParticleSystem<3>& sys, double length, double wall_frequency,
                          double fraction, const std::string& material_name) {
  const ParticleModel<3>& m = sys.force().model();
  const J2Plasticity& j2 = t.material;
  double mass = 0.0;
  for (std::size_t I = 0; I < m.num_particles(); ++I)
    mass += sys.mass()(3 * I);
  const double kinetic = 0.5 * mass * t.velocity * t.velocity;
  return {{"resolution", t.resolution},
          {"model", t.model},
          {"mirror_particles", t.mirror_particles},
          {"mesh", b.mesh},
          {"element_size_m", t.element_size},
          {"mean_edge_length_m", b.h},
          {"particles", m.num_particles()},
          {"tetrahedra", b.tetrahedra},
          {"quadrature_points", m.quadrature.size()},
          {"mass_kg", mass},
          {"length_m", length},
          {"initial_kinetic_J", kinetic},
          {"full_bar_initial_kinetic_J", kinetic / fraction},
          {"material",
           {{"model", material_name},
            {"youngs_modulus_Pa", j2.youngs_modulus},
            {"poisson_ratio", j2.poisson_ratio},
            {"yield_stress_Pa", j2.yield_stress},
            {"hardening_modulus_Pa", j2.hardening_modulus}}},
          {"wall", {{"position_m", t.wall_position}, {"omega_rad_s", wall_frequency}}}};
}

} // namespace

SceneSetup<3> setup_taylor_bar(const TaylorBarSettings& t, const RunSettings& rs,
                               nlohmann::json& info) {
  BarModel b = bar_model(t);
  double z_min = INFINITY, z_max = -INFINITY;
  for (const Vec3& X : b.model.X)
    z_min = std::min(z_min, X(2)), z_max = std::max(z_max, X(2));
  if (t.wall_position > z_min + 1e-9 * b.h)
    throw InvalidInput("wall.position = " + num(t.wall_position) +
                       " m: the bar (lowest particle at z = " + num(z_min) +
                       " m) already penetrates it; allowed <= " + num(z_min));
  auto j2m = std::make_shared<J2HistoryMaterial>(t.material);
  SceneSetup<3> st;
  st.system = std::make_unique<ParticleSystem<3>>(
      InternalForce<3>(std::move(b.model), t.spec.kernel, j2m->elastic_equivalent(), j2m),
      t.spec.density, Mat3::Identity());
  std::unique_ptr<TaylorBarObserver> obs = bar_observer(t, *st.system, b, z_min, z_max);
  const std::size_t n = st.system->force().model().num_particles();
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  for (std::size_t I = 0; I < n; ++I)
    st.initial.v(3 * I + 2) = -t.velocity;
  st.dt = choose_time_step<3>(*st.system, st.initial.x, t.spec.density, rs, 0.0, 0.0, info);
  RigidWall wall;
  wall.component = 2, wall.position = t.wall_position, wall.side = 1;
  wall.frequency = t.wall_omega_dt / st.dt;
  st.system->add_rigid_wall(wall);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 80e-6;
  info["taylor_bar_model"] =
      model_json(t, b, *st.system, z_max - z_min, wall.frequency, obs->fraction, j2m->name());
  st.observer = std::move(obs);
  return st;
}

SceneKind taylor_bar_kind() {
  SceneKind k;
  k.name = "taylor_bar";
  k.dimensions = {3};
  k.files = {"mid_section_*"};
  k.read = [](Scene& s, int, const RunSettings& rs) -> std::unique_ptr<PreparedScene> {
    const TaylorBarSettings t = read_taylor_bar_settings(s);
    return std::make_unique<LoopScene<3>>(
        rs, [t, rs](nlohmann::json& info) { return setup_taylor_bar(t, rs, info); });
  };
  return k;
}

} // namespace mfstab
