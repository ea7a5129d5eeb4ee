// The finite body whose lowest modes `mfstab modes` and the Python module's modes() compute: a Gmsh
// mesh of triangles (particles at the nodes), a periodic lattice under a plane stretch, or a 2D
// scene's body as its kind gives it (scene_kind.hpp: a dynamic scene's system at its initial
// state, the cracked nanoplate in equilibrium at the end of its load path); with its held
// unknowns, its density and the mesh's triangles for the mode files. One set-up for both front
// ends, which only name their options differently. It builds solver systems, so it lives above
// the solver and the analysis (the modes themselves: analysis/finite_body.hpp).
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/internal_force.hpp"
#include "mfstab/io/vtk_writer.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/scene_kind.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfstab {

/// What a finite body holds: nothing (a free body), or a mesh's boundary nodes.
enum class HeldNodes { none, boundary };
constexpr std::array<EnumName<HeldNodes>, 2> names_of(HeldNodes) {
  return {{{HeldNodes::none, "none"}, {HeldNodes::boundary, "boundary"}}};
}

struct FiniteBodyRequest {
  DiscretisationSpec spec;    // dim 2
  bool spacing_given = false; // false: a mesh's spacing is its mean edge length
  Material material = PaperHyperelastic{};
  std::string mesh, scene;       // a Gmsh file, or a 2D scene file (one of mesh, scene, lattice)
  int lattice = 0;               // n x n periodic cells
  std::vector<std::string> sets; // scene overrides, section.key=value
  HeldNodes fix = HeldNodes::none;
  double lambda1 = 1.0,
         lambda2 = 1.0; // plane stretch of a lattice, or of a mesh held at its boundary
};

struct FiniteBody {
  DiscretisationSpec spec; // the request's, with a mesh's spacing
  Configuration<2> configuration;
  std::vector<char> fixed; // per unknown, 1 held; empty when nothing is held
  double density = 0.0;    // kg/m^3
  VtkCells cells;          // a mesh's triangles (empty otherwise)
  std::size_t mesh_nodes = 0, mesh_triangles = 0;
  std::optional<double> loaded_strain;   // a nanoplate scene: the strain d / H of the loaded state
  std::string omega2_unit = "rad^2/s^2"; // the nanoplate's: 1/tau^2 (reduced LJ units)
  const InternalForce<2>& force() const { return system ? system->force() : *owned; }

  std::unique_ptr<InternalForce<2>> owned;   // a mesh or a lattice
  std::unique_ptr<ParticleSystem<2>> system; // a scene's
};

/// Builds the body; throws InvalidInput naming the value for a lattice outside 3 to 2000 cells,
/// non-positive stretches, a stretched mesh that is free (not in equilibrium)
/// and none or more than one of mesh, lattice and scene. A scene is read by its kind in `kinds`.
FiniteBody make_finite_body(const FiniteBodyRequest& request, const SceneKinds& kinds);

} // namespace mfstab
