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
// on the free end: one particle's elastic rattle at the coarse end is not the length), radius of
// the impact face on the deformed surface x^h(X) of the approximation (SurfacePoint: the largest
// distance from the axis of x^h on the face's rim; the mushroom radius: the largest over the side
// surface up to 2 h above the face). The kernel is not interpolating, so a particle is not a
// material point: without stabilisation the face's particles scatter about x^h by up to a few h
// (a soft particle-level mode, README "The Taylor bar"; discretisation.stabilisation holds it,
// stabilisation.hpp); their largest radius is kept as face_particle_radius, and the scatter
// |x_I - x^h(X_I)| / h as particle_scatter_h (rms over all particles and over the face's, the
// face's largest). Also the largest equivalent plastic strain and where (all quadrature points,
// and over the stress points alone), energies (kinetic, elastic, plastic work, wall,
// stabilisation), a time history in time_series.csv, and
// the mid-section (reference 0 <= Y <= h/2) at [taylor] snapshots (15, 30, 60 us) in
// mid_section_<t>us.csv for Figure 6.
#pragma once

#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab {

/// A reference point of the bar's surface and its first-order (linearly complete) shape functions:
/// x^h(X) = sum_J phi_J x_J, phi_J = w_J + g~_J . (X - sum_K w_K X_K), the Shepard functions w_J and
/// corrected gradients g~_J of the Lagrangian kernel at X (kernel.hpp): x^h reproduces every
/// linear field, x^h(X) = F X + c for x_J = F X_J + c, and its gradient is the method's F (eq. 15).
/// Beside symmetry planes the neighbours include mirror images (mirror_planes.hpp): entry k is
/// then R_m x_J with mask mirror[k].
struct SurfacePoint {
  Vec3 X;
  std::vector<int> particle;
  std::vector<double> phi;
  std::vector<unsigned char> mirror; // per entry, 0 = the particle itself
  /// x^h(X) = sum_k phi_k x_k for the particles' stacked positions x (m).
  Vec3 approximation(const Eigen::VectorXd& x, const MirrorPlanes<3>& planes) const;
};

struct TaylorBarObserver : Observer<3> {
  std::vector<int> face, free_end;        // particles on the impact face; all particles
  std::vector<SurfacePoint> rim;          // side surface points 0 <= Z <= 2 h above the face
  std::vector<SurfacePoint> at_particles; // x^h at each particle's reference position
  double h = 0.0;                         // mean edge length (m)
  std::vector<std::size_t> section;       // quadrature points of the mid-section
  std::vector<double> snapshot_times;
  double wall = 0.0, fraction = 0.25; // wall position (m); modelled fraction of the bar
  double wall_reference = 0.0;        // reference height of the impact face (m)
  // latest values (record) and energies of the last output row (csv_row)
  double length = 0.0, radius = 0.0, max_radius = 0.0, max_eps_p = 0.0, max_penetration = 0.0;
  double surface_radius = 0.0, face_radius = 0.0; // of x^h: the side surface, the face's rim (m)
  double max_eps_p_stress_points = 0.0;
  // rms of |x_I - x^h(X_I)| / h over all particles and over the face's, the face's largest
  double scatter_rms = 0.0, scatter_rms_face = 0.0, scatter_max_face = 0.0;
  long max_at = -1;
  Vec3 max_X = Vec3::Zero(), max_x = Vec3::Zero();
  mutable double kinetic = 0.0, elastic = 0.0, plastic = 0.0, wall_energy = 0.0;
  mutable double stabilisation = 0.0;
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

/// Points of the side surface X = (R cos t, R sin t, z_min + Z), 0 <= Z <= 2 h in steps of h / 4,
/// t over the modelled angle (quarter: [0, pi/2], else [0, 2 pi)) in steps of about h / (4 R), with
/// their first-order shape functions phi_J = w_J - g~_J . sum_K w_K (X_K - X) from the force's own
/// kernel (Shepard functions w_J, corrected gradients g~_J, the same support).
std::vector<SurfacePoint> taylor_surface_points(const InternalForce<3>& force, double R,
                                                double z_min, double h, bool quarter);

/// The first-order shape functions of the force's kernel at the given reference points (as in
/// taylor_surface_points).
std::vector<SurfacePoint> first_order_points(const InternalForce<3>& force,
                                             const std::vector<Vec3>& points);

/// Element size h (m) of a resolution name: coarse, paper, fine.
double taylor_bar_element_size(const std::string& resolution);

} // namespace mfstab
