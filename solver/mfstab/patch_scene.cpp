#include "mfstab/patch_scene.hpp"

#include "mfstab/history_material.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/time_step_choice.hpp"

#include <cmath>
#include <random>

namespace mfstab {

namespace {

template <int dim>
Mat<dim> patch_deformation(const Scene& s) {
  Mat<dim> F = Mat<dim>::Identity();
  F(0, 0) = s.number("state.lambda1", 1.0);
  if constexpr (dim >= 2) F(1, 1) = s.number("state.lambda2", 1.0);
  for (int a = 0; a < dim; ++a)
    if (!(F(a, a) > 0.0))
      throw InvalidInput("state.lambda" + std::to_string(a + 1) + " = " + num(F(a, a)) +
                         ": must be positive");
    else
      require_stretch(F(a, a), "state.lambda" + std::to_string(a + 1));
  return F;
}

} // namespace

template <int dim>
PatchSettings<dim> read_patch_settings(const Scene& s) {
  PatchSettings<dim> p;
  p.spec = read_discretisation(s, dim);
  p.F = patch_deformation<dim>(s);
  if (s.text("material.name", "paper") == "j2") {
    if (dim != 2)
      throw InvalidInput("material.name = 'j2' on a periodic_patch: allowed in dimension 2 (a "
                         "plane-strain plastic flow)");
    p.plastic = read_plastic_flow(s, embed_in_3d<dim, double>(p.F));
    p.material = J2HistoryMaterial(p.plastic->material).elastic_equivalent();
  } else {
    p.material = read_material(s);
  }
  p.cells = s.integer("patch.cells", 8, 2, 512);
  p.kind = s.text("perturbation.kind", "bloch");
  p.mode = s.text("perturbation.mode", "fastest");
  p.m1 = s.integer("perturbation.m1", 1, -512, 512);
  p.m2 = dim >= 2 ? s.integer("perturbation.m2", 0, -512, 512) : 0;
  p.amplitude = s.number("perturbation.amplitude", 1e-9, 1e-300, 1.0) * p.spec.spacing;
  p.noise_seed = s.integer("perturbation.seed", 1, 0, 4294967295L);
  p.stop_amplitude = s.number("run.stop_amplitude", 1e-4, 1e-300, 1e12) * p.spec.spacing;
  require_memory(std::pow(double(p.cells), dim) * bytes_per_particle(dim),
                 "patch.cells = " + std::to_string(p.cells));
  if (p.kind != "bloch" && p.kind != "noise")
    throw InvalidInput("perturbation.kind = '" + p.kind + "': allowed are bloch, noise");
  if (p.mode != "fastest" && p.mode != "index")
    throw InvalidInput("perturbation.mode = '" + p.mode + "': allowed are fastest, index");
  if (!(p.amplitude > 0.0)) throw InvalidInput("perturbation.amplitude must be > 0");
  return p;
}

template <int dim>
std::unique_ptr<ParticleSystem<dim>> build_patch_system(const PatchSettings<dim>& p) {
  ParticleModel<dim> model = periodic_patch<dim>(p.spec, int(p.cells));
  if constexpr (dim == 2)
    if (p.plastic) {
      auto system = std::make_unique<ParticleSystem<dim>>(
          plastic_patch_force<dim>(std::move(model), p.spec.kernel, *p.plastic), p.spec.density,
          p.F);
      start_plastic_flow<dim>(*system, *p.plastic);
      return system;
    }
  InternalForce<dim> force(std::move(model), p.spec.kernel, p.material);
  return std::make_unique<ParticleSystem<dim>>(std::move(force), p.spec.density, p.F);
}

template <int dim>
SceneSetup<dim> setup_patch(const PatchSettings<dim>& p, const RunSettings& rs,
                            const PatchSeed& seed, nlohmann::json& info) {
  SceneSetup<dim> st;
  st.system = build_patch_system<dim>(p);
  std::unique_ptr<PatchObserver<dim>> obs = std::make_unique<PatchObserver<dim>>();
  obs->x_hom = st.system->homogeneous_positions();
  // Initial state: homogeneous positions plus the perturbation, at rest (in plastic flow: moving
  // with the background, v_I = dF/dt X_I)
  st.initial.x = obs->x_hom;
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  if constexpr (dim == 2)
    if (p.plastic) {
      auto flow = std::make_unique<PlasticPatchObserver<dim>>();
      flow->x_hom0 = flow->x_hom = obs->x_hom;
      flow->v_hom = st.initial.v = flow_velocities<dim>(*st.system);
      flow->eps_previous.assign(st.system->force().model().quadrature.size(),
                                p.plastic->history0.eps_p);
      flow->eps_p_start = flow->eps_p_end = p.plastic->history0.eps_p;
      obs = std::move(flow);
      info["plastic_flow"] = p.plastic->to_json();
    }
  obs->stop_amplitude = p.stop_amplitude;
  const ParticleModel<dim>& m = st.system->force().model();
  if (p.kind == "bloch") {
    Vec<dim> k = Vec<dim>::Zero();
    Eigen::Matrix<std::complex<double>, dim, 1> g =
        Eigen::Matrix<std::complex<double>, dim, 1>::Zero();
    for (int a = 0; a < dim && a < int(seed.k.size()); ++a)
      k(a) = seed.k[a];
    for (int a = 0; a < dim && a < int(seed.g.size()); ++a)
      g(a) = seed.g[a];
    if (g.norm() == 0.0) g(0) = 1.0;
    for (std::size_t I = 0; I < m.num_particles(); ++I) {
      const std::complex<double> phase = std::exp(std::complex<double>(0.0, k.dot(m.X[I])));
      for (int a = 0; a < dim; ++a)
        st.initial.x(I * dim + a) += p.amplitude * std::sqrt(2.0) * (g(a) * phase).real();
    }
  } else {
    std::mt19937 rng(static_cast<unsigned>(p.noise_seed));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Index i = 0; i < st.initial.x.size(); ++i)
      st.initial.x(i) += p.amplitude * std::sqrt(3.0) * u(rng);
  }
  obs->amplitude0 = perturbation_amplitude<dim>(st.initial.x, obs->x_hom);

  const bool unstable = seed.growth_rate > 0.0;
  st.dt = choose_time_step<dim>(*st.system, obs->x_hom, p.spec.density, rs, seed.omega_max,
                                seed.growth_rate, info);
  const double omega_max = 2.0 / info["time_step"]["dt_critical_s"].template get<double>();
  st.end_time = rs.end_time > 0.0
                    ? rs.end_time
                    : (unstable ? 40.0 / seed.growth_rate : rs.periods * 2.0 * M_PI / omega_max);
  info["patch"] = {{"cells", p.cells},
                   {"particles", m.num_particles()},
                   {"quadrature_points", m.quadrature.size()}};
  st.observer = std::move(obs);
  return st;
}

template PatchSettings<1> read_patch_settings<1>(const Scene&);
template PatchSettings<2> read_patch_settings<2>(const Scene&);
template std::unique_ptr<ParticleSystem<1>> build_patch_system<1>(const PatchSettings<1>&);
template std::unique_ptr<ParticleSystem<2>> build_patch_system<2>(const PatchSettings<2>&);
template SceneSetup<1> setup_patch<1>(const PatchSettings<1>&, const RunSettings&, const PatchSeed&,
                                      nlohmann::json&);
template SceneSetup<2> setup_patch<2>(const PatchSettings<2>&, const RunSettings&, const PatchSeed&,
                                      nlohmann::json&);

} // namespace mfstab
