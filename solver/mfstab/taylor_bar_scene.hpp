// Scene kind taylor_bar: the paper's Taylor bar (section 4.1, Table 1, Figure 6). A copper
// cylinder (radius 3.2 mm, length 32.4 mm, axis z) moving at 227 m/s hits a rigid frictionless
// wall at z = 0; J2 plasticity with linear isotropic hardening (j2_plasticity.hpp), rho 8930
// kg/m^3, E 117 GPa, nu 0.35, sigma_y 400 MPa, H 100 MPa; to 80 us.
//
// Particles at the nodes of a Gmsh tetrahedral mesh, one stress point per tetrahedron by the
// finite-element mapping (eq. 11-12, equilateral parent), Lagrangian kernel. The mesh comes from
// the shipped solver/meshes/taylor_bar.geo: `gmsh -3` at the resolution's element size, on the
// scene's first run, into [mesh] cache (a file already there is reused); [mesh] file names a
// ready .msh instead. Resolutions (element size h; full-bar nodes / tetrahedra with Gmsh 4.8):
//   coarse 1.5 mm (515 / 1698: the paper's 520 / 1920), paper 0.56 mm (5988 / ~29000: the
//   paper's 6171 / 30000), fine 0.4 mm.
// model = quarter (default: x >= 0, y >= 0, symmetry planes x = 0 and y = 0 holding the normal
// velocity) or full. The wall is a penalty plane (RigidWall, omega = wall.omega_dt / dt).
//
// Measured (TaylorBarObserver): length (mean height above the wall of the particles that started
// on the free end: one particle's elastic rattle at the coarse end is not the length), radius of the impact
// face (largest distance from the axis of the particles that started on it), largest equivalent
// plastic strain and where, energies (kinetic, elastic, plastic work, wall), a time history in
// time_series.csv, and the mid-section (reference 0 <= Y <= h/2) at [taylor] snapshots (15, 30,
// 60 us) in mid_section_<t>us.csv for Figure 6.
#pragma once

#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab {

struct TaylorBarObserver : Observer<3> {
  std::vector<int> face, free_end;  // particles on the impact face; all particles
  std::vector<std::size_t> section; // quadrature points of the mid-section
  std::vector<double> snapshot_times;
  double wall = 0.0, fraction = 0.25; // wall position (m); modelled fraction of the bar
  // latest values (record) and energies of the last output row (csv_row)
  double length = 0.0, radius = 0.0, max_radius = 0.0, max_eps_p = 0.0, max_penetration = 0.0;
  long max_at = -1;
  Vec3 max_X = Vec3::Zero(), max_x = Vec3::Zero();
  mutable double kinetic = 0.0, elastic = 0.0, plastic = 0.0, wall_energy = 0.0;
  std::vector<std::vector<double>> snapshots; // per time: t, then (X, Z, x, z, eps_p) rows

  void record(const LeapfrogState& s, const ParticleSystem<3>& sys) override;
  std::string csv_header() const override;
  std::string csv_row(const LeapfrogState& s, const ParticleSystem<3>& sys) const override;
  void save(Checkpoint& c) const override;
  void load(const Checkpoint& c) override;
  nlohmann::json summary() const override;
  std::vector<std::pair<std::string, std::string>> files() const override;
};

/// Reads the Taylor bar's keys, generates or reads the mesh, builds the system (J2 material,
/// wall, symmetry planes), the initial state (all particles at -velocity along z) and dt.
/// Throws InvalidInput for bad values: an inverted or zero-volume tetrahedron, a wall the bar
/// already penetrates, nu >= 0.5, a negative yield stress, an unknown resolution or model.
SceneSetup<3> setup_taylor_bar(const Scene& s, const RunSettings& rs, nlohmann::json& info);

/// Element size h (m) of a resolution name: coarse, paper, fine.
double taylor_bar_element_size(const std::string& resolution);

} // namespace mfstab
