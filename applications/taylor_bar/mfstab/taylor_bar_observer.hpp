// What the Taylor bar measures while it runs (taylor_bar_scene.hpp): its length (the mean height
// above the wall of the particles that started on the free end: one particle's elastic rattle at
// the coarse end is not the length), the radius of the impact face on the deformed surface x^h of
// the approximation (surface_points.hpp: the largest distance from the axis of x^h on the face's
// rim; the mushroom radius: the largest over the side surface up to 2 h above the face), the
// face's particles' largest radius (face_particle_radius: the particles scatter about x^h by up to
// a few h without stabilisation, README "The Taylor bar") and their scatter |x_I - x^h(X_I)| / h
// (particle_scatter_h: rms over all particles and over the face's, the face's largest; in
// time_series.csv also the largest over all particles and where it starts), the
// largest equivalent plastic strain and where (all quadrature points, and over the stress points
// alone), energies (kinetic, elastic, plastic work, wall, stabilisation), a time history in
// time_series.csv, and the mid-section (reference 0 <= Y <= h/2) at the snapshot times in
// mid_section_<t>us.csv for Figure 6.
#pragma once

#include "mfstab/observers.hpp"
#include "mfstab/surface_points.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace mfstab {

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
  double scatter_max = 0.0;          // the largest over all particles (in time_series.csv)
  Vec3 scatter_max_X = Vec3::Zero(); // and that particle's reference position (m)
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

} // namespace mfstab
