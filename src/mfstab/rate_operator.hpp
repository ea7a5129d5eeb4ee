// What the first-order (rate-form) analysis needs of a discretisation: a rate operator.
//
// A rate operator describes y' = F(y) for particles carrying m unknowns each (the state vector is
// particle-major, y[a m + i]). It is a class with
//
//   static constexpr int dimension;   // the space dimension
//   static constexpr int unknowns;    // m
//   int particles() const;
//   std::vector<RateSource<dimension>> sources(int a) const;
//       // the particles whose state the rate of particle a depends on, each once, a itself
//       // included, with the offset of the source from a in the lattice the wave vectors refer to
//   template <class S, class StateOf>
//   Eigen::Matrix<S, unknowns, 1> rate(int a, StateOf&& state_of) const;
//       // dy_a/dt, where state_of(b) returns the m unknowns of source b as S (double, or an AD
//       // scalar carrying derivatives with respect to some of them)
//
// The rate-form SPH (ulsph_patch.hpp, UlsphRateOperator) is one; a total-Lagrangian scheme with
// velocity-dependent damping is another through its first-order form y = (x, v), x' = v,
// v' = M^-1 f(x, v), whose sources are the particles its force on a reaches. The analysis
// (analysis/mfstab/rate_jacobian.hpp) differentiates rate() at a base particle of a periodic
// lattice; the solver integrates the same rate() or a faster evaluation proven equal to it.
#pragma once

#include "mfstab/types.hpp"

namespace mfstab {

template <int dim>
struct RateSource {
  int particle;
  Vec<dim> offset; // m: source position minus particle position (the image's, when periodic)
};

} // namespace mfstab
