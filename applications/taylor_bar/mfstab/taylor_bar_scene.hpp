// Scene kind taylor_bar: the paper's Taylor bar (section 4.1, Table 1, Figure 6). A copper
// cylinder (radius 3.2 mm, length 32.4 mm, axis z) moving at 227 m/s hits a rigid frictionless
// wall at z = 0; J2 plasticity with linear isotropic hardening (j2_plasticity.hpp), rho 8930
// kg/m^3, E 117 GPa, nu 0.35, sigma_y 400 MPa, H 100 MPa; to 80 us.
//
// Particles at the nodes of a Gmsh tetrahedral mesh (taylor_bar_mesh.hpp: generated from the
// shipped solver/meshes/taylor_bar.geo at the resolution's element size on the first run, or
// [mesh] file), one stress point per tetrahedron by the finite-element mapping (eq. 11-12,
// equilateral parent), Lagrangian kernel. model = quarter (default: x >= 0, y >= 0, symmetry
// planes x = 0 and y = 0 holding the normal velocity, mirror particles across them), full, or
// unfolded (the whole bar on the quarter's mesh mirrored). The wall is a penalty plane (RigidWall,
// omega = wall.omega_dt / dt). What the run measures: taylor_bar_observer.hpp.
//
//   const TaylorBarSettings t = read_taylor_bar_settings(Scene::from_file("taylor_bar.toml"));
//   SceneSetup<3> st = setup_taylor_bar(t, read_run(scene, "out"), info);
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/scene_kind.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab {

/// The keys of a taylor_bar scene beyond [run].
struct TaylorBarSettings {
  DiscretisationSpec spec;
  std::string resolution = "coarse"; // coarse | paper | fine (taylor_bar_mesh.hpp)
  std::string model = "quarter";     // quarter | full | unfolded
  double element_size = 0.0;         // m: taylor.element_size, else the resolution's
  double velocity = 227.0;           // m/s, towards the wall
  std::vector<double> snapshots;     // s: the mid-section's times
  J2Plasticity material;
  double wall_position = 0.0; // m
  double wall_omega_dt = 0.5; // the wall's penalty frequency times the time step
  // the mesh: a ready .msh (file), else generated from geo by the program gmsh into cache; paths
  // relative to the scene file's folder where the file is there
  std::string mesh_file, geo, cache, gmsh;
  bool particle_quadrature = true; // false: the tetrahedra's stress points alone carry the volume
  bool mirror_particles = true;    // quarter only: mirror images across the symmetry planes
  bool quarter() const { return model == "quarter"; }
};

/// Reads and checks every key (InvalidInput for an unknown resolution or model, nu >= 0.5, a
/// negative yield stress, ...); builds nothing.
TaylorBarSettings read_taylor_bar_settings(const Scene& s);

/// Generates or reads the mesh, builds the system (J2 material, wall, symmetry planes), the
/// observer, the initial state (all particles at -velocity along z) and dt; records the model in
/// info. Throws InvalidInput for an inverted or zero-volume tetrahedron or a wall the bar already
/// penetrates.
SceneSetup<3> setup_taylor_bar(const TaylorBarSettings& t, const RunSettings& rs,
                               nlohmann::json& info);

/// The kind taylor_bar (dimension 3; its runs also write mid_section_*.csv).
SceneKind taylor_bar_kind();

} // namespace mfstab
