#include "mfstab/time_step.hpp"

#include <cmath>
#include <random>

namespace mfstab {

template <int dim>
TimeStepEstimate estimate_time_step(ParticleSystem<dim>& system, const Eigen::VectorXd& x,
                                    double density, int max_iterations) {
  const int n = system.size();
  const double h = system.force().model().spacing;
  std::mt19937 rng(20061213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd w(n), ap(n), am(n);
  for (int i = 0; i < n; ++i)
    w(i) = u(rng);
  Eigen::VectorXd mask(n); // prescribed unknowns are held
  for (int i = 0; i < n; ++i)
    mask(i) = system.prescribed()[i] ? 0.0 : 1.0;
  w = w.cwiseProduct(mask);
  w /= w.norm();
  const double eps = 1e-7 * h;
  TimeStepEstimate r;
  double lambda = 0.0;
  for (int it = 1; it <= max_iterations; ++it) {
    system.acceleration(0.0, x + eps * w, ap);
    system.acceleration(0.0, x - eps * w, am);
    Eigen::VectorXd Aw = (-(ap - am) / (2.0 * eps)).cwiseProduct(mask);
    const double next = Aw.norm();
    r.iterations = it;
    if (!(next > 0.0)) break;
    w = Aw / next;
    const bool done = it > 5 && std::abs(next - lambda) <= 1e-6 * next;
    lambda = next;
    if (done) break;
  }
  r.omega_max = std::sqrt(lambda);
  r.dt_critical = r.omega_max > 0.0 ? 2.0 / r.omega_max : INFINITY;
  const Material& m = system.force().material();
  r.dt_cfl = h / std::sqrt((lame_lambda(m) + 2.0 * shear_modulus(m)) / density);
  system.acceleration(0.0, x, ap); // leave the system at x
  return r;
}

template TimeStepEstimate estimate_time_step<1>(ParticleSystem<1>&, const Eigen::VectorXd&, double,
                                                int);
template TimeStepEstimate estimate_time_step<2>(ParticleSystem<2>&, const Eigen::VectorXd&, double,
                                                int);
template TimeStepEstimate estimate_time_step<3>(ParticleSystem<3>&, const Eigen::VectorXd&, double,
                                                int);

} // namespace mfstab
