// Steady plastic flow of a periodic patch: the background that the plastic twin check perturbs
// (periodic_patch with [material] name = "j2", plane strain; the twin: diagnostics/plastic_twin).
//
// The state at t = 0 is F0 = diag(lambda1, lambda2, 1) on the yield surface, with a committed
// history h0 = (C^p^-1, eps_p) whose plastic strain is coaxial with the flow (Hencky-J2,
// j2_plasticity.hpp):
//   L = ln F0,  N = dev L / |dev L|,  C^p^-1 = exp(-2 a N)  =>  dev eps^e_tr = (|dev L| - a) N,
//   q_tr = sqrt(3/2) 2 G (|dev L| - a) = sigma_y + H eps_p
//   =>  a = |dev L| - (sigma_y + H eps_p) / (sqrt(6) G)        (plastic log strain, >= 0).
// eps_p ([state] plastic_strain, the hardening the history carries) is at least the equivalent
// strain of that plastic strain, sqrt(2/3) a: any path to it accumulates at least as much. Its
// default is the radial path's from F = I, a = (|dev L| - sigma_y / (sqrt(6) G)) / (1 + H / (3 G)).
//
// The flow: the periodic cell stretched at the constant rate
//   dF/dt = F0 D,   D = rate L / (sqrt(2/3) |dev L|)      ([state] strain_rate = rate, 1/s: the
//                                                          equivalent log-strain rate at t = 0)
//   x_I(t) = F(t) X_I = (F0 + t F0 D) X_I,   v_I = F0 D X_I,
// is force-free (uniform F at every point, x'' = 0: the leapfrog carries it exactly), and radial to
// first order: d ln F / dt = D / (1 + D t), whose deviator turns away from N only by O(rate t) of
// the window, ~1e-4 rad. The trial stress moves out of the yield surface at dq_tr/dt ~
// sqrt(6) G rate |dev L| / |dev L| > 0: every point keeps loading, deps_p/dt = rate 3 G / (3 G + H).
//
// Why the frozen consistent tangent at the background state describes a perturbation delta u of
// this flow with growth (or frequency) gamma, and what the run checks:
//  1. loading branch. The perturbation's strain rate gamma |k delta u| must stay below the
//     background's rate, so that every point's trial stress keeps leaving the yield surface. The
//     observer (PlasticPatchObserver) counts the points whose eps_p did not grow in a step: with
//     [run] stop_amplitude = 1e-7 h, |k| <= pi sqrt 2 / h and gamma <= 1e6 1/s the perturbation's
//     rate stays below 0.5 1/s against a background of 10 1/s.
//  2. history frozen. The radial return turns the flow direction with the stress, which relaxes a
//     stress perturbation orthogonal to N at r = 3 G (deps_p/dt) / q (1/s); the frozen tangent
//     holds for r << gamma (10 1/s, copper: r = 3e3 1/s against gamma ~ 1e5 1/s). The drift of the
//     state over the window (strain rate x window) is below 1e-3.
//  3. the solver's step. It evaluates P(F_n+1, h_n): its algorithmic tangent differs from the one
//     on the yield surface (loading branch at f = 0, the continuum elastoplastic tangent) by
//     3 G dgamma / q_tr = r dt ~ 1e-3 (dt ~ 2e-7 s).
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/observers.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>

namespace mfstab {

struct PlasticFlow {
  J2Plasticity material;
  Mat3 F0 = Mat3::Identity();      // at t = 0 (plane strain: F0(2, 2) = 1)
  Mat3 rate = Mat3::Zero();        // dF/dt, 1/s
  J2State history0;                // committed at t = 0, on the yield surface at F0
  double strain_rate = 0.0;        // equivalent log-strain rate, 1/s
  double plastic_log_strain = 0.0; // a above
  Mat3 F(double t) const { return F0 + t * rate; }
  /// The homogeneous history at time t (s): the solver's return (j2_update) along F(s) in `steps`
  /// equal steps from history0.
  J2State history(double t, int steps = 64) const;
  nlohmann::json to_json() const;
};

/// The flow at F0 (3D, diagonal) with the hardening eps_p (none: the radial path's) and the rate.
/// InvalidInput naming the value: F0 without deviator, inside the yield surface at eps_p, eps_p
/// below sqrt(2/3) a or negative, a rate outside (0, 1e6] 1/s.
PlasticFlow plastic_flow(const J2Plasticity& m, const Mat3& F0, std::optional<double> eps_p,
                         double strain_rate);

/// The keys of a J2 patch: [material] youngs_modulus (GPa), poisson_ratio, yield_stress (MPa),
/// hardening_modulus (MPa); [state] plastic_strain, strain_rate (1/s), with F0 from the stretches.
PlasticFlow read_plastic_flow(const Scene& s, const Mat3& F0);

/// The patch's force with the J2 history material and its elastic equivalent.
template <int dim>
InternalForce<dim> plastic_patch_force(ParticleModel<dim> model, const KernelSettings& kernel,
                                       const PlasticFlow& flow);

/// Every point's committed history h0 and the cell's rate (the in-plane block of dF/dt).
template <int dim>
void start_plastic_flow(ParticleSystem<dim>& system, const PlasticFlow& flow);

/// The background velocities v_I = dF/dt X_I (m/s).
template <int dim>
Eigen::VectorXd flow_velocities(const ParticleSystem<dim>& system);

/// The patch observer on the moving background x_hom(t) = x_hom(0) + t v_hom, counting the points
/// that unload (eps_p not growing in a step).
template <int dim>
struct PlasticPatchObserver : PatchObserver<dim> {
  Eigen::VectorXd x_hom0, v_hom;
  std::vector<double> eps_previous; // per quadrature point, at the last record
  double unloading_point_steps = 0, point_steps = 0, max_unloading = 0;
  double last_step = 0; // of the last record: the start (step 0) and a resumption count no step
  double eps_p_start = 0.0, eps_p_end = 0.0;

  void record(const LeapfrogState& s, const ParticleSystem<dim>& system) override;
  void save(Checkpoint& c) const override;
  void load(const Checkpoint& c) override;
  nlohmann::json summary() const override;
};

} // namespace mfstab
