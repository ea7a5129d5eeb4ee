#include "mfstab/plastic_flow.hpp"

#include "mfstab/history_material.hpp"
#include "mfstab/j2_scene_material.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {

Mat3 diagonal_log(const Mat3& F0) {
  Mat3 L = Mat3::Zero();
  for (int a = 0; a < 3; ++a)
    L(a, a) = std::log(F0(a, a));
  return L;
}

Mat3 deviator(const Mat3& A) {
  return A - A.trace() / 3.0 * Mat3::Identity();
}

} // namespace

J2State PlasticFlow::history(double t, int steps) const {
  J2State h = history0;
  for (int n = 1; n <= steps; ++n)
    h = j2_update(material, F(t * n / steps), h).state;
  return h;
}

nlohmann::json PlasticFlow::to_json() const {
  auto diag = [](const Mat3& A) { return std::vector<double>{A(0, 0), A(1, 1), A(2, 2)}; };
  return {{"F0_diagonal", diag(F0)},
          {"dF_dt_diagonal_per_s", diag(rate)},
          {"equivalent_strain_rate_per_s", strain_rate},
          {"plastic_strain_start", history0.eps_p},
          {"plastic_log_strain_start", plastic_log_strain},
          {"youngs_modulus_Pa", material.youngs_modulus},
          {"poisson_ratio", material.poisson_ratio},
          {"yield_stress_Pa", material.yield_stress},
          {"hardening_modulus_Pa", material.hardening_modulus}};
}

PlasticFlow plastic_flow(const J2Plasticity& m, const Mat3& F0, std::optional<double> eps_p,
                         double strain_rate) {
  m.validate();
  if (!F0.isDiagonal() || !(F0.diagonal().minCoeff() > 0.0))
    throw InvalidInput("a plastic flow from a stretch: F0 diagonal and positive");
  if (!(strain_rate > 0.0 && strain_rate <= 1e6))
    throw InvalidInput("state.strain_rate = " + num(strain_rate) + " 1/s: allowed (0, 1e6]");
  const Mat3 L = diagonal_log(F0), N = deviator(L);
  const double dev = N.norm(), G = m.shear_modulus(), H = m.hardening_modulus;
  if (!(dev > 1e-12))
    throw InvalidInput("state.lambda1, lambda2 give a pure dilatation (|dev ln F| = " + num(dev) +
                       "): no plastic flow; allowed stretches with a deviator");
  // the radial path's hardening, eps_p = sqrt(2/3) a with a = (|dev L| - sy / (sqrt6 G)) / (1 + H/3G)
  const double radial =
      std::sqrt(2.0 / 3.0) * (dev - m.yield_stress / (std::sqrt(6.0) * G)) / (1.0 + H / (3.0 * G));
  const double e = eps_p.value_or(std::max(radial, 0.0));
  if (!(e >= 0.0) || !std::isfinite(e))
    throw InvalidInput("state.plastic_strain = " + num(e) + ": must be >= 0 and finite");
  const double a = dev - m.flow_stress(e) / (std::sqrt(6.0) * G);
  if (!(a >= 0.0))
    throw InvalidInput("state.lambda1, lambda2 with state.plastic_strain = " + num(e) +
                       ": inside the yield surface (q = " + num(std::sqrt(6.0) * G * dev) +
                       " Pa < flow stress " + num(m.flow_stress(e)) +
                       " Pa); allowed: a larger stretch or a smaller plastic strain");
  if (e < std::sqrt(2.0 / 3.0) * a * (1.0 - 1e-12))
    throw InvalidInput("state.plastic_strain = " + num(e) +
                       ": below the equivalent strain of the plastic deformation this state "
                       "needs on the yield surface; allowed >= " +
                       num(radial));
  PlasticFlow f;
  f.material = m;
  f.F0 = F0;
  f.strain_rate = strain_rate;
  f.plastic_log_strain = a;
  f.rate = F0 * (strain_rate / (std::sqrt(2.0 / 3.0) * dev)) * L;
  for (int i = 0; i < 3; ++i) // C^p^-1 = exp(-2 a N / |N|)
    f.history0.plastic_metric_inverse(i, i) = std::exp(-2.0 * a * N(i, i) / dev);
  f.history0.eps_p = e;
  return f;
}

PlasticFlow read_plastic_flow(const Scene& s, const Mat3& F0) {
  const J2Plasticity m = read_j2_material(s);
  std::optional<double> eps_p;
  const double given = s.number("state.plastic_strain", 0.0); // read even when absent: a known key
  if (s.contains("state.plastic_strain")) eps_p = given;
  return plastic_flow(m, F0, eps_p, s.number("state.strain_rate", 10.0));
}

template <int dim>
InternalForce<dim> plastic_patch_force(ParticleModel<dim> model, const KernelSettings& kernel,
                                       const PlasticFlow& flow) {
  auto j2 = std::make_shared<J2HistoryMaterial>(flow.material);
  return InternalForce<dim>(std::move(model), kernel, j2->elastic_equivalent(), j2);
}

template <int dim>
void start_plastic_flow(ParticleSystem<dim>& system, const PlasticFlow& flow) {
  std::vector<double> h = system.committed_history();
  for (std::size_t i = 0; i + J2State::size <= h.size(); i += J2State::size)
    flow.history0.store(h.data() + i);
  system.set_committed_history(h);
  system.set_cell_rate(flow.rate.template topLeftCorner<dim, dim>());
}

template <int dim>
Eigen::VectorXd flow_velocities(const ParticleSystem<dim>& system) {
  const auto& X = system.force().model().X;
  Eigen::VectorXd v(system.size());
  for (std::size_t I = 0; I < X.size(); ++I)
    v.template segment<dim>(I * dim) = system.cell_rate() * X[I];
  return v;
}

template <int dim>
void PlasticPatchObserver<dim>::record(const LeapfrogState& s, const ParticleSystem<dim>& sys) {
  this->x_hom = x_hom0 + s.t * v_hom;
  PatchObserver<dim>::record(s, sys);
  const std::size_t n = sys.force().model().quadrature.size();
  std::vector<double> eps(n);
  for (std::size_t q = 0; q < n; ++q)
    eps[q] = sys.equivalent_plastic_strain(q);
  if (eps_previous.size() == n && s.step > last_step) { // unloading: eps_p not grown in a step
    double unloading = 0;
    for (std::size_t q = 0; q < n; ++q)
      unloading += eps[q] > eps_previous[q] ? 0 : 1;
    unloading_point_steps += unloading, point_steps += double(n);
    max_unloading = std::max(max_unloading, unloading);
  }
  eps_previous = eps;
  last_step = double(s.step);
  eps_p_end = *std::max_element(eps.begin(), eps.end());
}

template <int dim>
void PlasticPatchObserver<dim>::save(Checkpoint& c) const {
  PatchObserver<dim>::save(c);
  c.series.push_back({unloading_point_steps, point_steps, max_unloading, eps_p_end, last_step});
  c.series.push_back(eps_previous);
}

template <int dim>
void PlasticPatchObserver<dim>::load(const Checkpoint& c) {
  PatchObserver<dim>::load(c);
  const std::vector<double>& n = c.series.at(2);
  unloading_point_steps = n.at(0), point_steps = n.at(1), max_unloading = n.at(2);
  eps_p_end = n.at(3), last_step = n.at(4);
  eps_previous = c.series.at(3);
}

template <int dim>
nlohmann::json PlasticPatchObserver<dim>::summary() const {
  nlohmann::json j = PatchObserver<dim>::summary();
  j["measured"]["plastic_flow"] = {{"unloading_point_steps", unloading_point_steps},
                                   {"point_steps", point_steps},
                                   {"max_unloading_points_in_a_step", max_unloading},
                                   {"plastic_strain_start", eps_p_start},
                                   {"plastic_strain_end", eps_p_end}};
  return j;
}

template InternalForce<2> plastic_patch_force<2>(ParticleModel<2>, const KernelSettings&,
                                                 const PlasticFlow&);
template void start_plastic_flow<2>(ParticleSystem<2>&, const PlasticFlow&);
template Eigen::VectorXd flow_velocities<2>(const ParticleSystem<2>&);
template struct PlasticPatchObserver<2>;

} // namespace mfstab
