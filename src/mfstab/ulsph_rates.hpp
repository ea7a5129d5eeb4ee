// The rate-form updated-Lagrangian SPH of elastic solids (Gray, Monaghan & Swift 2001, "SPH
// elastic dynamics", CMAME 190; Monaghan 2000, "SPH without a tensile instability", JCP 159): the
// right-hand side y' = F(y) of the state of ulsph_state.hpp, as PySPH's ElasticSolidsScheme forms
// it (Debian python3-pysph 1.0b1; tests/pysph/SCHEME.md section 4 gives each term with PySPH's
// file). One routine, templated on the scalar: the solver evaluates it in double, the analysis
// differentiates it (forward-mode AD) for the Jacobian of the very same right-hand side.
//
// Notation: a the particle, b its neighbours within the support (periodic images included),
// x_ab = x_a - x_b, r = |x_ab|, v_ab = v_a - v_b, W_ab = W(r), grad_a W_ab = W'(r) x_ab / r
// (sph_kernel.hpp), rho_ab = (rho_a + rho_b)/2, sigma = S - p I (tension positive). Units SI.
// PySPH's equation (file under pysph/sph/) in brackets.
//
//   p_a        = c0^2 (rho_a - rho_ref), c0^2 = K / rho_ref   [IsothermalEOS, solid_mech/basic.py]
//   (grad v)_a = sum_b (m_b / rho_b) (v_b - v_a) (x) grad_a W_ab
//                uncorrected, the neighbours' current volumes; mfstab forms all dim x dim
//                components in 3D, where 1.0b1 uses the 2D equation [VelocityGradient2D,
//                basic_equations.py]
//   R_a        = -eps sigma_a+ / rho_a^2  (positive principal part, positive_part.hpp)
//                                                      [MonaghanArtificialStress, solid_mech]
//   drho_a/dt  = sum_b m_b v_ab . grad_a W_ab             [ContinuityEquation, basic_equations]
//   dv_a/dt    = sum_b m_b [sigma_a/rho_a^2 + sigma_b/rho_b^2 + f_ab^n (R_a + R_b)] grad_a W_ab
//                - sum_b w_ab m_b Pi_ab grad_a W_ab,   f_ab = W_ab / W(dp)
//                          [MomentumEquationWithStress, solid_mech; MonaghanArtificialViscosity,
//                          basic_equations]
//   Pi_ab      = (-alpha c mu_ab + beta mu_ab^2) / rho_ab,  mu_ab = h v_ab.x_ab / (r^2 + eta^2 h^2)
//   dS_a/dt    = 2G (D_a - tr(D_a)/3 I) + Omega_a S_a - S_a Omega_a, D = sym grad v,
//                Omega = skew grad v (Jaumann), tr D over 3 dimensions
//                                                   [HookesDeviatoricStressRate, solid_mech]
//   dx_a/dt    = v_a - eps_X sum_b (m_b / rho_ab) v_ab W_ab          [XSPHCorrection, basic_eq.]
//
// w_ab is the viscosity's pair weight, chosen by the caller: the switch of the settings for the
// solver (1 if v_ab . x_ab < 0, else 0: PySPH; or 1 always), a fixed weight for a linearisation
// (ulsph_patch.hpp). Everything is evaluated at the current state, p and R included: what PySPH
// does for real particles, and for periodic ghosts only with an extra group (SCHEME.md section 7).
#pragma once

#include "mfstab/positive_part.hpp"
#include "mfstab/ulsph_settings.hpp"
#include "mfstab/ulsph_state.hpp"

#include <vector>

namespace mfstab {

/// The constants the rate function reads, from validated settings.
template <int dim>
struct UlsphModel {
  explicit UlsphModel(const UlsphSettings& s)
      : settings(validated(s)), kernel(s.sph_kernel(dim)), G(s.shear_modulus()),
        c0_squared(s.bulk_modulus() / s.reference_density), rho_ref(s.reference_density),
        h(s.smoothing_length()), eta2_h2(s.eta * s.eta * h * h), c_visc(s.viscosity_sound_speed()),
        wdeltap(s.artificial_stress_on() ? s.kernel_at_deltap(dim) : 0.0) {}
  UlsphSettings settings;
  SphKernel kernel;
  double G, c0_squared, rho_ref; // Pa, m^2/s^2, kg/m^3
  double h, eta2_h2, c_visc;     // m, m^2, m/s
  double wdeltap;                // W(dp), 1/m^dim (0 without artificial stress)

private:
  static const UlsphSettings& validated(const UlsphSettings& s) {
    s.validate();
    return s;
  }
};

/// A neighbour b of a particle: the image x_b + shift lies within the support.
template <int dim>
struct UlsphNeighbour {
  int b;
  Vec<dim> shift; // m: a multiple of the periodic cell
};

/// What a particle contributes to its neighbours' rates, from its own state: p, sigma/rho^2, R.
template <int dim, class S>
struct UlsphDerived {
  S p;                  // Pa
  Mat<3, S> sigma_rho2; // sigma / rho^2 (Pa m^6/kg^2)
  Mat<3, S> artificial; // R (Pa m^6/kg^2)
};

template <int dim, class S>
UlsphDerived<dim, S> derived_quantities(const UlsphModel<dim>& model,
                                        const UlsphParticleState<dim, S>& s) {
  UlsphDerived<dim, S> d;
  d.p = model.c0_squared * (s.rho - model.rho_ref);
  const Mat<3, S> sigma = s.dev - d.p * Mat<3, S>::Identity();
  const S inv_rho2 = 1.0 / (s.rho * s.rho);
  d.sigma_rho2 = sigma * inv_rho2;
  if (model.settings.artificial_stress_on())
    d.artificial = positive_part(sigma) * S(-model.settings.artificial_stress_eps * inv_rho2);
  else
    d.artificial.setZero();
  return d;
}

/// dy_a/dt of particle a (ulsph_state.hpp layout). state(b) and derived(b) return particle b's
/// UlsphParticleState and UlsphDerived (b = a included); pair_weight(slot, v_ab . x_ab) returns the
/// viscosity's weight w_ab of neighbour `slot` (the plain value of v_ab . x_ab, m^2/s).
template <int dim, class S, class StateOf, class DerivedOf, class PairWeight>
UlsphVector<dim, S> particle_rate(const UlsphModel<dim>& model, const std::vector<double>& mass,
                                  int a, const std::vector<UlsphNeighbour<dim>>& neighbours,
                                  StateOf&& state, DerivedOf&& derived, PairWeight&& pair_weight) {
  using std::sqrt;
  const UlsphSettings& set = model.settings;
  const UlsphParticleState<dim, S>& A = state(a);
  const UlsphDerived<dim, S>& DA = derived(a);
  const double support2 = model.kernel.support() * model.kernel.support();
  Mat<dim, S> grad_v = Mat<dim, S>::Zero();
  Vec<dim, S> acceleration = Vec<dim, S>::Zero(), smoothing = Vec<dim, S>::Zero();
  S drho(0.0);
  for (std::size_t slot = 0; slot < neighbours.size(); ++slot) {
    const int b = neighbours[slot].b;
    const UlsphParticleState<dim, S>& B = state(b);
    const UlsphDerived<dim, S>& DB = derived(b);
    const Vec<dim, S> x_ab = A.x - B.x - neighbours[slot].shift.template cast<S>();
    const S r2 = x_ab.squaredNorm();
    if (!(value_of(r2) < support2) || !(value_of(r2) > 0.0)) continue;
    const S r = sqrt(r2);
    const Vec<dim, S> grad_W = model.kernel.gradient(x_ab, r);
    const Vec<dim, S> v_ab = A.v - B.v;
    const double m_b = mass[b];
    grad_v -= (m_b / B.rho) * v_ab * grad_W.transpose();
    drho += m_b * v_ab.dot(grad_W);
    Mat<3, S> T = DA.sigma_rho2 + DB.sigma_rho2;
    S W(0.0);
    if (set.artificial_stress_on() || set.xsph_eps > 0.0) W = model.kernel.value(r);
    if (set.artificial_stress_on()) {
      const S f = W / model.wdeltap;
      S fn(1.0);
      for (int k = 0; k < set.artificial_stress_exponent; ++k)
        fn *= f;
      T += fn * (DA.artificial + DB.artificial);
    }
    acceleration += m_b * (T.template topLeftCorner<dim, dim>() * grad_W);
    const S rho_ab = 0.5 * (A.rho + B.rho);
    if (set.viscosity_on()) {
      const S vx = v_ab.dot(x_ab);
      const double w = pair_weight(slot, value_of(vx));
      if (w != 0.0) {
        const S mu = model.h * vx / (r2 + model.eta2_h2);
        const S Pi = (-set.alpha * model.c_visc * mu + set.beta * mu * mu) / rho_ab;
        acceleration -= (w * m_b) * Pi * grad_W;
      }
    }
    if (set.xsph_eps > 0.0) smoothing += (m_b / rho_ab) * W * v_ab;
  }
  Mat<3, S> L = Mat<3, S>::Zero();
  L.template topLeftCorner<dim, dim>() = grad_v;
  const Mat<3, S> D = 0.5 * (L + L.transpose());
  const Mat<3, S> Omega = 0.5 * (L - L.transpose());
  const S trace_third = D.trace() / 3.0;
  const Mat<3, S> dS =
      2.0 * model.G * (D - trace_third * Mat<3, S>::Identity()) + Omega * A.dev - A.dev * Omega;
  const Vec<dim, S> dx = A.v - set.xsph_eps * smoothing;
  return pack_particle<dim, S>(dx, acceleration, drho, dS);
}

} // namespace mfstab
