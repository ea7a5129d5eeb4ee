// The state of one particle of the rate-form updated-Lagrangian SPH and its place in the flat state
// vector that integrators and the analysis see.
//
// Per particle, m = 2 dim + 1 + n_S unknowns, particle-major (y[a m + i]):
//   x (dim, m), v (dim, m/s), rho (kg/m^3), S (n_S components of the deviatoric Cauchy stress, Pa)
// with the components PySPH carries: in 2D (plane strain) S00, S01, S11 and S22 (S22 evolves:
// dS22/dt = -(2G/3) tr D; S02 = S12 = 0 stay zero and are not carried), m = 9; in 3D S00, S01, S02,
// S11, S12, S22, m = 13. The pressure p and the artificial stress R are not state: they are
// functions of (rho, S), recomputed at every evaluation (PySPH recomputes them in the first group
// of every stage, SCHEME.md section 5).
#pragma once

#include "mfstab/types.hpp"

#include <utility>

namespace mfstab {

template <int dim>
struct UlsphLayout {
  static_assert(dim == 2 || dim == 3, "the rate-form SPH is written for 2D (plane strain) and 3D");
  static constexpr int stress_components = dim == 2 ? 4 : 6;
  static constexpr int unknowns = 2 * dim + 1 + stress_components;
  static constexpr int position = 0;
  static constexpr int velocity = dim;
  static constexpr int density = 2 * dim;
  static constexpr int stress = 2 * dim + 1;
  /// (i, j) of stress component c: 2D 00 01 11 22; 3D 00 01 02 11 12 22.
  static constexpr std::pair<int, int> stress_index(int c) {
    if (dim == 2) {
      constexpr std::pair<int, int> two[4] = {{0, 0}, {0, 1}, {1, 1}, {2, 2}};
      return two[c];
    }
    constexpr std::pair<int, int> three[6] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    return three[c];
  }
};

template <int dim, class S = double>
using UlsphVector = Eigen::Matrix<S, UlsphLayout<dim>::unknowns, 1>;

template <int dim, class S = double>
struct UlsphParticleState {
  Vec<dim, S> x; // m
  Vec<dim, S> v; // m/s
  S rho;         // kg/m^3
  Mat<3, S> dev; // deviatoric Cauchy stress S (Pa), symmetric 3 x 3
};

template <int dim, class S, class Derived>
UlsphParticleState<dim, S> unpack_particle(const Eigen::MatrixBase<Derived>& y) {
  using L = UlsphLayout<dim>;
  UlsphParticleState<dim, S> s;
  s.x = y.template segment<dim>(L::position);
  s.v = y.template segment<dim>(L::velocity);
  s.rho = y(L::density);
  s.dev.setZero();
  for (int c = 0; c < L::stress_components; ++c) {
    const auto [i, j] = L::stress_index(c);
    s.dev(i, j) = s.dev(j, i) = y(L::stress + c);
  }
  return s;
}

/// The m unknowns of one particle from its parts (x, v, rho, the carried components of S).
template <int dim, class S>
UlsphVector<dim, S> pack_particle(const Vec<dim, S>& x, const Vec<dim, S>& v, const S& rho,
                                  const Mat<3, S>& dev) {
  using L = UlsphLayout<dim>;
  UlsphVector<dim, S> y;
  y.template segment<dim>(L::position) = x;
  y.template segment<dim>(L::velocity) = v;
  y(L::density) = rho;
  for (int c = 0; c < L::stress_components; ++c) {
    const auto [i, j] = L::stress_index(c);
    y(L::stress + c) = dev(i, j);
  }
  return y;
}

} // namespace mfstab
