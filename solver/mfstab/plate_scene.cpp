#include "mfstab/plate_scene.hpp"

#include <random>

#include "mfstab/input_checks.hpp"
#include "mfstab/time_step_choice.hpp"

#include <array>

namespace mfstab {

PlateSettings read_plate_settings(const Scene& s, int dim) {
  PlateSettings p;
  p.spec = read_discretisation(s, dim);
  p.material = read_material(s);
  constexpr long most = 2000000000L; // the lattice builders count in int
  p.n1 = s.integer("plate.cells1", 20, 2, most), p.n2 = s.integer("plate.cells2", 10, 2, most);
  p.n3 = dim == 3 ? s.integer("plate.cells3", 4, 1, most) : 1;
  // physically absurd values are refused too: a pull faster than any wave these materials carry
  // by 10^2 or more, a traction beyond 1 TPa, a negative ramp
  p.pull = s.number("plate.pull_velocity", 0.05, -1e4, 1e4);
  p.traction = s.number("plate.traction", 0.0, -1e6, 1e6) * 1e6;
  p.ramp = s.number("plate.ramp_time", 2e-4, 0.0, 1e6);
  p.velocity_noise = s.number("plate.velocity_noise", 0.0, 0.0, 1e3);
  p.seed = s.integer("plate.seed", 1, 0, 4294967295L);
  const double particles = double(p.n1 + 1) * double(p.n2 + 1) * double(dim == 3 ? p.n3 + 1 : 1);
  require_memory(particles * bytes_per_particle(dim),
                 "plate.cells1 x cells2" + std::string(dim == 3 ? " x cells3" : "") + " = " +
                     std::to_string(p.n1) + " x " + std::to_string(p.n2) +
                     (dim == 3 ? " x " + std::to_string(p.n3) : ""));
  if (particles > 2e9)
    throw InvalidInput("plate.cells1 x cells2 (x cells3): " + num(particles) +
                       " particles, allowed up to 2e9");
  return p;
}

template <int dim>
SceneSetup<dim> build_plate(const PlateSettings& p) {
  const DiscretisationSpec& spec = p.spec;
  const long n1 = p.n1, n2 = p.n2, n3 = p.n3;
  SceneSetup<dim> st;
  ParticleModel<dim> model;
  if constexpr (dim == 2)
    model = make_lattice(spec.arrangement, int(n1), int(n2), spec.spacing, spec.integration, false);
  else
    model = make_cubic_lattice(int(n1), int(n2), int(n3), spec.spacing, spec.integration, false);
  st.system = std::make_unique<ParticleSystem<dim>>(
      InternalForce<dim>(std::move(model), spec.kernel, p.material), spec.density,
      Mat<dim>::Identity());
  const ParticleModel<dim>& m = st.system->force().model();
  const double h = spec.spacing, L = n1 * h;
  std::array<VelocityCondition, dim> planes; // symmetry plane X_a = 0 holds component a
  VelocityCondition right;
  right.component = 0;
  right.value = p.pull;
  right.ramp_time = p.ramp;
  auto obs = std::make_unique<PlateObserver<dim>>();
  for (int a = 0; a < dim; ++a)
    planes[a].component = a;
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const Vec<dim>& X = m.X[I];
    obs->X.push_back(X(0));
    for (int a = 0; a < dim; ++a)
      if (X(a) < 1e-9 * h) planes[a].particles.push_back(int(I));
    if (X(0) > L - 1e-9 * h) right.particles.push_back(int(I)), obs->pulled.push_back(int(I));
  }
  for (auto& plane : planes)
    st.system->add_velocity_condition(plane);
  if (p.traction != 0.0) { // traction times each particle's tributary face area (length in 2D)
    for (int I : right.particles) {
      double area = 1.0;
      for (int a = 1; a < dim; ++a) {
        const double ext = (a == 1 ? n2 : n3) * h, y = m.X[I](a);
        area *= (y < 1e-9 * h || y > ext - 1e-9 * h) ? 0.5 * h : h;
      }
      NodalLoad l;
      l.component = 0;
      l.particles = {I};
      l.value = p.traction * area;
      l.ramp_time = p.ramp;
      st.system->add_load(l);
    }
  } else {
    st.system->add_velocity_condition(right);
  }
  st.observer = std::move(obs);
  return st;
}

template <int dim>
SceneSetup<dim> setup_plate(const PlateSettings& p, const RunSettings& rs, nlohmann::json& info) {
  SceneSetup<dim> st = build_plate<dim>(p);
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  if (p.velocity_noise > 0.0) {
    // the irregularity of a real run: uniform in [-a, a] on every free unknown, a fixed seed
    std::mt19937_64 rng(static_cast<std::uint64_t>(p.seed));
    std::uniform_real_distribution<double> u(-p.velocity_noise, p.velocity_noise);
    for (Eigen::Index i = 0; i < st.initial.v.size(); ++i) {
      const double r = u(rng);
      if (!st.system->prescribed()[i]) st.initial.v[i] = r;
    }
  }
  st.dt = choose_time_step<dim>(*st.system, st.initial.x, p.spec.density, rs, 0.0, 0.0, info);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 4.0 * p.ramp;
  info["plate"] = {
      {"cells", dim == 2 ? std::vector<long>{p.n1, p.n2} : std::vector<long>{p.n1, p.n2, p.n3}},
      {"particles", st.system->force().model().num_particles()},
      {"loading", p.traction != 0.0 ? "traction" : "prescribed velocity"}};
  return st;
}

template SceneSetup<2> build_plate<2>(const PlateSettings&);
template SceneSetup<3> build_plate<3>(const PlateSettings&);
template SceneSetup<2> setup_plate<2>(const PlateSettings&, const RunSettings&, nlohmann::json&);
template SceneSetup<3> setup_plate<3>(const PlateSettings&, const RunSettings&, nlohmann::json&);

} // namespace mfstab
