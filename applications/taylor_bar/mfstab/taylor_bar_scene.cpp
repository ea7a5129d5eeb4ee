#include "mfstab/taylor_bar_scene.hpp"

#include "mfstab/history_material.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/io/process.hpp"
#include "mfstab/mesh_unfolding.hpp"
#include "mfstab/time_step_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

namespace mfstab {

namespace fs = std::filesystem;

double taylor_bar_element_size(const std::string& resolution) {
  if (resolution == "coarse") return 1.5e-3;
  if (resolution == "paper") return 0.56e-3;
  if (resolution == "fine") return 0.40e-3;
  throw InvalidInput("taylor.resolution = '" + resolution + "': allowed are coarse, paper, fine");
}

namespace {

// A relative path is taken from the scene file's folder if it exists there, else as given.
std::string resolve(const Scene& s, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path dir = fs::path(s.name()).parent_path();
  if (!dir.empty() && fs::exists(dir / path)) return (dir / path).string();
  return path;
}

// `gmsh -3` of the .geo at element size h into the cache folder, unless the file is there;
// written under a temporary name and renamed, so that an interrupted generation leaves nothing.
// Gmsh runs without a shell (io/process.hpp), its output in <mesh>.log.
std::string generate_mesh(const std::string& gmsh, const std::string& geo, double h, bool quarter,
                          const std::string& cache) {
  if (!fs::exists(geo))
    throw InvalidInput("mesh.geo = '" + geo +
                       "': no such file (the shipped one is "
                       "solver/meshes/taylor_bar.geo)");
  char name[96];
  std::snprintf(name, sizeof name, "taylor_bar_%s_h%.0fum.msh", quarter ? "quarter" : "full",
                h * 1e6);
  fs::create_directories(cache);
  const std::string target = (fs::path(cache) / name).string();
  if (fs::exists(target)) return target;
  const std::string part = target + ".part" + std::to_string(::getpid()) + ".msh";
  char size[32];
  std::snprintf(size, sizeof size, "%.9g", h);
  ProcessRequest r;
  r.argv = {gmsh, "-3", "-setnumber", "h",  size, "-setnumber", "quarter", quarter ? "1" : "0",
            geo,  "-o", part,         "-v", "2"};
  r.log = target + ".log";
  ProcessResult done;
  try {
    done = run_process(r);
  } catch (const ProcessError& e) {
    throw InvalidInput("mesh.gmsh = '" + gmsh + "': " + e.what());
  }
  if (!done.succeeded() || !fs::exists(part)) {
    fs::remove(part);
    require_success(done, r, "mesh generation of " + geo);
    throw std::runtime_error("mesh generation of " + geo + ": gmsh wrote no mesh; see " + r.log);
  }
  fs::rename(part, target);
  return target;
}

// The cylinder's radius: the largest distance from the axis of the face's particles.
double bar_radius(const ParticleModel<3>& m, double z_min, double h) {
  double R = 0.0;
  for (const Vec3& X : m.X)
    if (X(2) < z_min + 1e-6 * h) R = std::max(R, std::hypot(X(0), X(1)));
  return R;
}

double kinetic_energy(const LeapfrogState& s, const ParticleSystem<3>& sys) {
  return 0.5 * s.v.cwiseProduct(sys.mass()).dot(s.v);
}

} // namespace

std::vector<SurfacePoint> first_order_points(const InternalForce<3>& force,
                                             const std::vector<Vec3>& points) {
  const ParticleModel<3>& m = force.model();
  const NeighbourSearch<3> search(m.X, m.box, force.support_radius());
  std::vector<SurfacePoint> out;
  for (const Vec3& X : points) {
    SurfacePoint p;
    p.X = X;
    std::vector<Vec3> offsets;
    m.mirrors.for_each_neighbour(
        search, p.X, m.X, force.plane_tolerance(),
        [&](int j, const Vec3& d, const Eigen::Matrix<int, 3, 1>&, unsigned mask) {
          p.particle.push_back(j);
          p.mirror.push_back(static_cast<unsigned char>(mask));
          offsets.push_back(d);
        });
    const KernelAtPoint<3, double> k = evaluate_kernel<3, double>(
        offsets, force.settings().weight, force.support_radius(), GradientKind::corrected);
    Vec3 centre = Vec3::Zero(); // sum_K w_K X_K - X
    for (std::size_t j = 0; j < offsets.size(); ++j)
      centre += k.w[j] * offsets[j];
    for (std::size_t j = 0; j < offsets.size(); ++j)
      p.phi.push_back(k.w[j] - k.grad[j].dot(centre));
    out.push_back(std::move(p));
  }
  return out;
}

Vec3 SurfacePoint::approximation(const Eigen::VectorXd& x, const MirrorPlanes<3>& planes) const {
  Vec3 xh = Vec3::Zero();
  for (std::size_t k = 0; k < particle.size(); ++k) {
    const Vec3 xk = x.segment<3>(3 * particle[k]);
    xh += phi[k] * (mirror[k] != 0 ? planes.reflect_point(xk, mirror[k]) : xk);
  }
  return xh;
}

std::vector<SurfacePoint> taylor_surface_points(const InternalForce<3>& force, double R,
                                                double z_min, double h, bool quarter) {
  const double angle = quarter ? 0.5 * M_PI : 2.0 * M_PI;
  const int n_t = std::max(4, int(std::ceil(angle * R / (0.25 * h))));
  std::vector<Vec3> points;
  for (int iz = 0; iz <= 8; ++iz)
    for (int it = 0; it <= n_t - (quarter ? 0 : 1); ++it) {
      const double t = angle * it / n_t;
      points.emplace_back(R * std::cos(t), R * std::sin(t),
                          iz == 0 ? z_min : z_min + 0.25 * h * iz);
    }
  return first_order_points(force, points);
}

// ---- observer -----------------------------------------------------------------------------------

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
  scatter_max_face = 0.0;
  for (std::size_t I = 0; I < at_particles.size(); ++I)
    sum_all += std::pow(scatter(I), 2);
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
         "scatter_rms_h,scatter_rms_face_h";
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
         "," + fmt(scatter_rms) + "," + fmt(scatter_rms_face);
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
               scatter_max_face}};
  for (const auto& snap : snapshots)
    c.series.push_back(snap);
}

void TaylorBarObserver::load(const Checkpoint& c) {
  if (c.series.empty() || c.series[0].size() != 23)
    throw InvalidInput("checkpoint: not a taylor_bar checkpoint (its measurement series differ)");
  const std::vector<double>& v = c.series[0];
  length = v[0], radius = v[1], max_radius = v[2], max_eps_p = v[3], max_penetration = v[4];
  max_at = long(v[5]);
  max_X = Vec3(v[6], v[7], v[8]), max_x = Vec3(v[9], v[10], v[11]);
  kinetic = v[12], elastic = v[13], plastic = v[14], wall_energy = v[15];
  surface_radius = v[16], face_radius = v[17], max_eps_p_stress_points = v[18];
  stabilisation = v[19], scatter_rms = v[20], scatter_rms_face = v[21], scatter_max_face = v[22];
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

// ---- set-up -------------------------------------------------------------------------------------

SceneSetup<3> setup_taylor_bar(const Scene& s, const RunSettings& rs, nlohmann::json& info) {
  DiscretisationSpec spec = read_discretisation(s, 3);
  const std::string resolution = s.text("taylor.resolution", "coarse");
  // quarter: two symmetry planes; full: the whole bar on its own mesh; unfolded: the whole bar on
  // the quarter's mesh and its three mirror images (mesh_unfolding.hpp), which the quarter with
  // mirror particles must equal under symmetric motion
  const std::string model_kind = s.text("taylor.model", "quarter");
  if (model_kind != "quarter" && model_kind != "full" && model_kind != "unfolded")
    throw InvalidInput("taylor.model = '" + model_kind + "': allowed are quarter, full, unfolded");
  const bool quarter = model_kind == "quarter", unfolded = model_kind == "unfolded";
  const double h_mesh = s.number("taylor.element_size", 0.0) > 0.0
                            ? s.number("taylor.element_size", 0.0)
                            : taylor_bar_element_size(resolution);
  const double velocity = s.number("taylor.velocity", 227.0, 0.0, 1e4);
  std::vector<double> snaps;
  for (const char* key : {"taylor.snapshot1", "taylor.snapshot2", "taylor.snapshot3"})
    snaps.push_back(s.number(key, key[15] == '1' ? 15e-6 : key[15] == '2' ? 30e-6 : 60e-6));
  J2Plasticity j2;
  j2.youngs_modulus = s.number("material.youngs_modulus", 117.0) * 1e9;
  j2.poisson_ratio = s.number("material.poisson_ratio", 0.35);
  j2.yield_stress = s.number("material.yield_stress", 400.0) * 1e6;
  j2.hardening_modulus = s.number("material.hardening_modulus", 100.0) * 1e6;
  try {
    j2.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("[material] ") + e.what());
  }
  const double wall_z = s.number("wall.position", 0.0, -1.0, 1.0);
  const double omega_dt = s.number("wall.omega_dt", 0.5, 1e-3, 1.5);

  // the mesh: a given .msh, or generated from the .geo at the resolution's element size
  std::string msh = resolve(s, s.text("mesh.file", ""));
  const std::string geo = resolve(s, s.text("mesh.geo", "../meshes/taylor_bar.geo"));
  const std::string cache = s.text("mesh.cache", "out/meshes");
  const std::string gmsh = s.text("mesh.gmsh", "gmsh");
  if (msh.empty()) msh = generate_mesh(gmsh, geo, h_mesh, quarter || unfolded, cache);
  if (gmsh_dimension(msh) != 3)
    throw InvalidInput("mesh '" + msh + "' holds no tetrahedra: the Taylor bar needs a 3D mesh");
  MirrorPlanes<3> quarter_planes;
  quarter_planes.mirrored = {true, true, false};
  SimplexMesh<3> mesh = read_gmsh<3>(msh);
  if (unfolded) mesh = unfold_mesh<3>(mesh, quarter_planes, 1e-6 * h_mesh);
  require_memory(double(mesh.nodes.size() + mesh.elements.size()) * bytes_per_particle(3),
                 "the mesh '" + msh + "'");
  const double h = mean_edge_length<3>(mesh);
  ParticleModel<3> model;
  try {
    model = model_from_mesh<3>(mesh, spec.integration, h);
  } catch (const DegenerateDiscretisation& e) {
    throw InvalidInput("mesh '" + msh + "': " + e.what());
  }
  // taylor.particle_quadrature = false: the tetrahedra's stress points alone carry the volume
  // (the README's experiment; the paper's arrangement, the default, integrates at both)
  if (!s.boolean("taylor.particle_quadrature", true)) {
    std::vector<QuadraturePoint<3>> qs;
    for (const QuadraturePoint<3>& q : model.quadrature)
      if (q.is_stress_point()) qs.push_back({q.X, q.volume / parent_centroid_fraction(3), -1});
    model.quadrature = qs;
  }
  // the quarter's symmetry planes X = 0 and Y = 0 by mirror particles (mirror_planes.hpp): the
  // kernels there two-sided as in the whole bar; taylor.mirror_particles = false leaves them
  // one-sided, as at a free surface (the README's comparison)
  const bool mirrors = s.boolean("taylor.mirror_particles", true) && quarter;
  if (mirrors) model.mirrors = quarter_planes;
  double z_min = INFINITY, z_max = -INFINITY;
  for (const Vec3& X : model.X)
    z_min = std::min(z_min, X(2)), z_max = std::max(z_max, X(2));
  if (wall_z > z_min + 1e-9 * h)
    throw InvalidInput("wall.position = " + num(wall_z) + " m: the bar (lowest particle at z = " +
                       num(z_min) + " m) already penetrates it; allowed <= " + num(z_min));

  auto j2m = std::make_shared<J2HistoryMaterial>(j2);
  SceneSetup<3> st;
  st.system = std::make_unique<ParticleSystem<3>>(
      InternalForce<3>(std::move(model), spec.kernel, j2m->elastic_equivalent(), j2m), spec.density,
      Mat3::Identity());
  const ParticleModel<3>& m = st.system->force().model();
  auto obs = std::make_unique<TaylorBarObserver>();
  obs->wall = wall_z;
  obs->fraction = quarter ? 0.25 : 1.0;
  obs->snapshot_times = snaps;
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
  obs->rim = taylor_surface_points(st.system->force(), bar_radius(m, z_min, h), z_min, h, quarter);
  obs->at_particles = first_order_points(st.system->force(), m.X);
  obs->h = h;
  if (quarter) {
    if (plane_x.particles.empty() || plane_y.particles.empty())
      throw InvalidInput("taylor.model = 'quarter' but the mesh '" + msh +
                         "' has no nodes on the plane x = 0 or y = 0");
    st.system->add_velocity_condition(plane_x);
    st.system->add_velocity_condition(plane_y);
  }
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  for (std::size_t I = 0; I < m.num_particles(); ++I)
    st.initial.v(3 * I + 2) = -velocity;
  st.dt = choose_time_step<3>(*st.system, st.initial.x, spec.density, rs, 0.0, 0.0, info);
  RigidWall wall;
  wall.component = 2, wall.position = wall_z, wall.side = 1, wall.frequency = omega_dt / st.dt;
  st.system->add_rigid_wall(wall);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 80e-6;
  double mass = 0.0;
  for (std::size_t I = 0; I < m.num_particles(); ++I)
    mass += st.system->mass()(3 * I);
  info["taylor_bar_model"] = {
      {"resolution", resolution},
      {"model", model_kind},
      {"mirror_particles", mirrors},
      {"mesh", msh},
      {"element_size_m", h_mesh},
      {"mean_edge_length_m", h},
      {"particles", m.num_particles()},
      {"tetrahedra", mesh.elements.size()},
      {"quadrature_points", m.quadrature.size()},
      {"mass_kg", mass},
      {"length_m", z_max - z_min},
      {"initial_kinetic_J", 0.5 * mass * velocity * velocity},
      {"full_bar_initial_kinetic_J", 0.5 * mass * velocity * velocity / obs->fraction},
      {"material",
       {{"model", j2m->name()},
        {"youngs_modulus_Pa", j2.youngs_modulus},
        {"poisson_ratio", j2.poisson_ratio},
        {"yield_stress_Pa", j2.yield_stress},
        {"hardening_modulus_Pa", j2.hardening_modulus}}},
      {"wall", {{"position_m", wall_z}, {"omega_rad_s", wall.frequency}}}};
  st.observer = std::move(obs);
  return st;
}

} // namespace mfstab
