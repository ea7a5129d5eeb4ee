#include "mfstab/taylor_bar_observer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mfstab {

namespace {

double kinetic_energy(const LeapfrogState& s, const ParticleSystem<3>& sys) {
  return 0.5 * s.v.cwiseProduct(sys.mass()).dot(s.v);
}

} // namespace

void TaylorBarObserver::record(const LeapfrogState& s, const ParticleSystem<3>& sys) {
  const Eigen::Index n = s.x.size() / 3;
  double pen = max_penetration, top = 0.0;
  for (Eigen::Index I = 0; I < n; ++I)
    pen = std::max(pen, wall - s.x(3 * I + 2));
  for (int I : free_end) // the mean height of the particles that started on the free end
    top += s.x(3 * I + 2) / double(free_end.size());
  length = top - wall;
  max_penetration = pen;
  radius = 0.0, max_radius = 0.0;
  for (int I : face)
    radius = std::max(radius, std::hypot(s.x(3 * I), s.x(3 * I + 1)));
  for (Eigen::Index I = 0; I < n; ++I)
    max_radius = std::max(max_radius, std::hypot(s.x(3 * I), s.x(3 * I + 1)));
  surface_radius = 0.0, face_radius = 0.0;
  const MirrorPlanes<3>& planes = sys.force().model().mirrors;
  for (const SurfacePoint& p : rim) {
    const Vec3 xh = p.approximation(s.x, planes); // x^h(X) = sum_J phi_J x_J
    const double r = std::hypot(xh(0), xh(1));
    surface_radius = std::max(surface_radius, r);
    if (p.X(2) == wall_reference) face_radius = std::max(face_radius, r);
  }
  // the particles' scatter about the approximation: |x_I - x^h(X_I)| / h
  auto scatter = [&](std::size_t I) {
    const Vec3 xh = at_particles[I].approximation(s.x, planes);
    return (s.x.segment<3>(3 * I) - xh).norm() / h;
  };
  double sum_face = 0.0, sum_all = 0.0;
  scatter_max_face = 0.0, scatter_max = 0.0;
  for (std::size_t I = 0; I < at_particles.size(); ++I) {
    const double d = scatter(I);
    sum_all += d * d;
    if (d > scatter_max) scatter_max = d, scatter_max_X = sys.force().model().X[I];
  }
  for (int I : face) {
    const double d = at_particles.empty() ? 0.0 : scatter(std::size_t(I));
    sum_face += d * d, scatter_max_face = std::max(scatter_max_face, d);
  }
  scatter_rms = at_particles.empty() ? 0.0 : std::sqrt(sum_all / double(at_particles.size()));
  scatter_rms_face = face.empty() ? 0.0 : std::sqrt(sum_face / double(face.size()));
  const ParticleModel<3>& m = sys.force().model();
  max_eps_p = 0.0, max_at = -1, max_eps_p_stress_points = 0.0;
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    const double e = sys.equivalent_plastic_strain(q);
    if (e > max_eps_p) max_eps_p = e, max_at = long(q);
    if (m.quadrature[q].is_stress_point())
      max_eps_p_stress_points = std::max(max_eps_p_stress_points, e);
  }
  auto pos = [&](int J) -> Vec3 { return s.x.segment<3>(3 * J); };
  if (max_at >= 0) {
    max_X = m.quadrature[max_at].X;
    max_x = sys.force().quadrature_position<double>(max_at, pos, Mat3::Identity());
  }
  const std::size_t k = snapshots.size();
  if (k < snapshot_times.size() && s.t >= snapshot_times[k] * (1.0 - 1e-9)) {
    std::vector<double> snap{s.t};
    for (std::size_t q : section) {
      const Vec3 x = sys.force().quadrature_position<double>(q, pos, Mat3::Identity());
      const Vec3& X = m.quadrature[q].X;
      for (double v : {X(0), X(2), x(0), x(2), sys.equivalent_plastic_strain(q)})
        snap.push_back(v);
    }
    snapshots.push_back(std::move(snap));
  }
}

std::string TaylorBarObserver::csv_header() const {
  return ",length_m,face_radius_m,max_radius_m,max_eps_p,elastic_J,plastic_work_J,wall_J,"
         "face_particle_radius_m,surface_radius_m,max_eps_p_stress_points,stabilisation_J,"
         "scatter_rms_h,scatter_rms_face_h,scatter_max_face_h,scatter_max_h,scatter_max_X_m,"
         "scatter_max_Y_m,scatter_max_Z_m";
}

std::string TaylorBarObserver::csv_row(const LeapfrogState& s, const ParticleSystem<3>& sys) const {
  kinetic = kinetic_energy(s, sys);
  elastic = sys.elastic_energy();
  plastic = sys.plastic_work();
  wall_energy = sys.wall_energy();
  stabilisation = sys.stabilisation_energy();
  return "," + fmt(length) + "," + fmt(face_radius) + "," + fmt(max_radius) + "," + fmt(max_eps_p) +
         "," + fmt(elastic) + "," + fmt(plastic) + "," + fmt(wall_energy) + "," + fmt(radius) +
         "," + fmt(surface_radius) + "," + fmt(max_eps_p_stress_points) + "," + fmt(stabilisation) +
         "," + fmt(scatter_rms) + "," + fmt(scatter_rms_face) + "," + fmt(scatter_max_face) + "," +
         fmt(scatter_max) + "," + fmt(scatter_max_X(0)) + "," + fmt(scatter_max_X(1)) + "," +
         fmt(scatter_max_X(2));
}

void TaylorBarObserver::save(Checkpoint& c) const {
  c.series = {{length,
               radius,
               max_radius,
               max_eps_p,
               max_penetration,
               double(max_at),
               max_X(0),
               max_X(1),
               max_X(2),
               max_x(0),
               max_x(1),
               max_x(2),
               kinetic,
               elastic,
               plastic,
               wall_energy,
               surface_radius,
               face_radius,
               max_eps_p_stress_points,
               stabilisation,
               scatter_rms,
               scatter_rms_face,
               scatter_max_face,
               scatter_max,
               scatter_max_X(0),
               scatter_max_X(1),
               scatter_max_X(2)}};
  for (const auto& snap : snapshots)
    c.series.push_back(snap);
}

void TaylorBarObserver::load(const Checkpoint& c) {
  if (c.series.empty() || c.series[0].size() != 27)
    throw InvalidInput("checkpoint: not a taylor_bar checkpoint (its measurement series differ)");
  const std::vector<double>& v = c.series[0];
  length = v[0], radius = v[1], max_radius = v[2], max_eps_p = v[3], max_penetration = v[4];
  max_at = long(v[5]);
  max_X = Vec3(v[6], v[7], v[8]), max_x = Vec3(v[9], v[10], v[11]);
  kinetic = v[12], elastic = v[13], plastic = v[14], wall_energy = v[15];
  surface_radius = v[16], face_radius = v[17], max_eps_p_stress_points = v[18];
  stabilisation = v[19], scatter_rms = v[20], scatter_rms_face = v[21], scatter_max_face = v[22];
  scatter_max = v[23], scatter_max_X = Vec3(v[24], v[25], v[26]);
  snapshots.assign(c.series.begin() + 1, c.series.end());
}

nlohmann::json TaylorBarObserver::summary() const {
  const double total = kinetic + elastic + plastic + wall_energy + stabilisation;
  nlohmann::json j;
  j["taylor_bar"] = {
      {"final_length_mm", length * 1e3},
      {"impact_face_radius_mm", face_radius * 1e3},
      {"mushroom_radius_mm", surface_radius * 1e3},
      {"face_particle_radius_mm", radius * 1e3},
      {"max_radius_mm", max_radius * 1e3},
      {"max_equivalent_plastic_strain", max_eps_p},
      {"max_equivalent_plastic_strain_stress_points", max_eps_p_stress_points},
      {"max_at",
       {{"quadrature_point", max_at},
        {"reference_mm", {max_X(0) * 1e3, max_X(1) * 1e3, max_X(2) * 1e3}},
        {"current_mm", {max_x(0) * 1e3, max_x(1) * 1e3, max_x(2) * 1e3}}}},
      {"max_wall_penetration_mm", max_penetration * 1e3},
      {"particle_scatter_h",
       {{"rms", scatter_rms}, {"rms_face", scatter_rms_face}, {"max_face", scatter_max_face}}},
      {"modelled_fraction", fraction},
      {"energy_at_end_J",
       {{"kinetic", kinetic},
        {"elastic", elastic},
        {"plastic_work", plastic},
        {"wall", wall_energy},
        {"stabilisation", stabilisation},
        {"total", total},
        {"full_bar_total", total / fraction}}},
      {"mid_section_snapshots_us", [&] {
         std::vector<double> t;
         for (const auto& s : snapshots)
           t.push_back(s[0] * 1e6);
         return t;
       }()}};
  return j;
}

std::vector<std::pair<std::string, std::string>> TaylorBarObserver::files() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& snap : snapshots) {
    char name[64];
    std::snprintf(name, sizeof name, "mid_section_%03.0fus.csv", snap[0] * 1e6);
    std::string text = "# t = " + fmt(snap[0]) +
                       " s; mid-section points (reference 0 <= Y <= h/2), lengths in m\n"
                       "X,Z,x,z,eps_p\n";
    for (std::size_t i = 1; i + 4 < snap.size(); i += 5)
      text += fmt(snap[i]) + "," + fmt(snap[i + 1]) + "," + fmt(snap[i + 2]) + "," +
              fmt(snap[i + 3]) + "," + fmt(snap[i + 4]) + "\n";
    out.emplace_back(name, text);
  }
  return out;
}

} // namespace mfstab
