// The plane-wave analysis of the rate-form SPH (src/mfstab/ulsph_rates.hpp) about a uniformly
// prestressed lattice at rest: J(k) by automatic differentiation of the very rate function the
// solver integrates (rate_jacobian.hpp), on a periodic lattice patch large enough that no particle
// is seen twice; eigenvalues, growth and verdict by rate_stability.hpp, time steps by
// amplification.hpp.
//
// The state: particles at rest on a lattice whose cell vectors (current configuration) are the
// columns of `lattice`, all with density rho and deviatoric stress S (prestressed_state gives the
// state a stretch F reaches), masses rho |det lattice|. Any such state is an exact equilibrium (all
// pair sums are odd over a centrosymmetric lattice; checked by uniform_state_residual). About it,
// the (x, v, rho, S) unknowns give m = 9 in 2D; rho and S are rest roots (BlochOperator::
// rest_roots = m - 2 dim): at rest their rates depend on the velocities only.
//
// The viscosity's switch (PySPH: only approaching pairs, v_ab . x_ab < 0) is only piecewise
// linear, and about a state at rest (v_ab = 0) it has no derivative. The linearisations offered:
//   always_on  every pair, weight 1 (the default): the unswitched viscosity (LAMMPS smd's), an
//              upper bound of the switched one's damping; exact for a scheme without the switch;
//   half       weight 1/2 on every pair: the first harmonic of the switched viscosity for any
//              plane wave (min(u, 0) = (u - |u|)/2, and |u| has no component at k), a describing
//              function, exact at the zone boundary only (there it equals pattern);
//   pattern    the switch fixed to the approaching pairs of one zone-boundary mode (xi with every
//              component in {-1, 0, 1}, velocity direction g): exact for that mode, whose
//              approaching set is fixed in time up to the sign flip that the symmetry b <-> -b
//              makes harmless (SCHEME.md section 10: there the switched viscosity is exactly half
//              the always-on one). For other k no single linear operator is exact.
// The beta (mu^2) term drops out of every linearisation about rest.
#pragma once

#include "mfstab/amplification.hpp"
#include "mfstab/rate_stability.hpp"
#include "mfstab/ulsph_patch.hpp"

#include <string>

namespace mfstab {

enum class ViscosityLinearisation { always_on, half, pattern };
std::string to_string(ViscosityLinearisation v);
ViscosityLinearisation viscosity_linearisation_from_string(const std::string& name);

template <int dim>
class UlsphAnalyser {
public:
  /// InvalidInput for bad settings, a singular lattice or a state with rho <= 0.
  UlsphAnalyser(const UlsphSettings& settings, const Mat<dim>& lattice,
                const UlsphUniformState& state);
  /// J_0s with the viscosity always on or at half weight (pattern: use bloch_on_pattern).
  BlochOperator<dim> bloch(ViscosityLinearisation v = ViscosityLinearisation::always_on) const;
  /// The switched viscosity linearised on the approaching pairs of the zone-boundary mode xi with
  /// velocity direction g. InvalidInput if xi is not on the zone boundary in that sense.
  BlochOperator<dim> bloch_on_pattern(const Vec<dim>& xi, const Vec<dim>& g) const;
  RateStabilityResult<dim> analyse(ViscosityLinearisation v = ViscosityLinearisation::always_on,
                                   const RateStabilityOptions& options = {}) const;
  /// c_ref of the tolerance: c_T = sqrt(G / rho_ref) (m/s).
  double reference_speed() const;
  /// max |dy/dt| of the uniform state over the patch, each unknown measured against its scale
  /// (x: c_L, v: c_L^2 / dx, rho: rho c_L / dx, S: rho c_L^3 / dx): zero to round-off.
  double uniform_state_residual() const;
  const UlsphModel<dim>& model() const { return model_; }
  const UlsphLattice<dim>& patch() const { return lattice_; }

private:
  BlochOperator<dim> with_weights(PairWeightRule rule) const;
  UlsphModel<dim> model_;
  UlsphLattice<dim> lattice_;
};

/// The roots of J(xi) whose eigenvector is a mode of motion polarised along g: its (x, v) part
/// (scaled by length and speed) carries most of the eigenvector's norm (the rest roots' is in rho
/// and S), and most of that (x, v) part lies along g. At the zone boundary, where x and y decouple,
/// these are the two roots of the mode named by xi and g.
template <int dim>
std::vector<std::complex<double>> polarised_roots(const BlochOperator<dim>& op, const Vec<dim>& xi,
                                                  const Vec<dim>& g, double length, double speed,
                                                  double density, double stress);

} // namespace mfstab
