// The Jacobian of a first-order system y' = F(y) on a periodic lattice, by forward-mode automatic
// differentiation of its rate operator (src/mfstab/rate_operator.hpp), and its Bloch (plane-wave)
// form.
//
// local_rate_jacobian: J_as = d F_a / d y_s (m x m) for every source s of particle a, one AD pass
// per source with the m unknowns of s as the directions: the exact linearisation of the rate()
// that the solver evaluates.
//
// Bloch form: about a uniform state on a lattice (one particle per cell, cell vectors the columns
// of B, offsets of the sources x_s - x_0 = B n_s), a plane wave y_s = y^ exp(i k.x_s) has
//   dy^/dt = J(k) y^,   J(k) = sum_s J_0s exp(i k.(x_s - x_0)) = sum_s J_0s exp(i pi xi.n_s)
// with xi = B^T k / pi the reduced wave vector (the Brillouin zone is xi in (-1, 1]^dim, its
// boundary |xi_i| = 1). J is real, so J(-k) = conj J(k). Units: J in 1/s when y's unknowns are
// consistently scaled; the eigenvalues lambda of J(k) are growth rates (Re, 1/s) and angular
// frequencies (Im, rad/s).
#pragma once

#include "mfstab/eigenvalues.hpp"
#include "mfstab/rate_operator.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <vector>

namespace mfstab {

template <int dim>
struct RateBlock {
  int particle;
  Vec<dim> offset;   // m
  Eigen::MatrixXd J; // d F_a / d y_s
};

/// d F_a / d y_s for the sources of particle a at the state y (particle-major, Op::unknowns each).
template <class Op>
std::vector<RateBlock<Op::dimension>> local_rate_jacobian(const Op& op, const Eigen::VectorXd& y,
                                                          int a) {
  constexpr int m = Op::unknowns;
  using Derivatives = Eigen::Matrix<double, m, 1>;
  using AD = Eigen::AutoDiffScalar<Derivatives>;
  std::vector<RateBlock<Op::dimension>> blocks;
  for (const RateSource<Op::dimension>& source : op.sources(a)) {
    auto state_of = [&](int b) {
      Eigen::Matrix<AD, m, 1> s;
      for (int i = 0; i < m; ++i) {
        s(i) = AD(y(b * m + i), Derivatives::Zero());
        if (b == source.particle) s(i).derivatives()(i) = 1.0;
      }
      return s;
    };
    const Eigen::Matrix<AD, m, 1> rate = op.template rate<AD>(a, state_of);
    Eigen::MatrixXd J(m, m);
    for (int i = 0; i < m; ++i)
      J.row(i) = rate(i).derivatives().transpose();
    blocks.push_back({source.particle, source.offset, J});
  }
  return blocks;
}

/// The Bloch form of a first-order system about a uniform lattice state.
template <int dim>
struct BlochOperator {
  int unknowns = 0; // m per particle
  Mat<dim> lattice; // cell vectors (columns, m) of the lattice the offsets belong to
  struct Block {
    Eigen::Matrix<int, dim, 1> n; // x_s - x_0 = lattice n
    Eigen::MatrixXd J;
  };
  std::vector<Block> blocks;
  /// Roots zero at every k that are no mode of motion (the rest states: the rate-form SPH's
  /// density and stress, m - 2 dim of them; 0 for an (x, v) system). A k with more roots within
  /// the zero tolerance has a zero-energy mode (the verdict "neutral").
  int rest_roots = 0;
  /// Per unknown of a particle: kicked by the leapfrog form (a velocity) or drifted.
  std::vector<bool> kicked;
};

/// J_0s of the base particle as a BlochOperator; the offsets must be lattice vectors (within
/// 1e-9 of one: InvalidInput otherwise).
template <class Op>
BlochOperator<Op::dimension> bloch_operator(const Op& op, const Eigen::VectorXd& y, int base,
                                            const Mat<Op::dimension>& lattice) {
  constexpr int dim = Op::dimension;
  BlochOperator<dim> out;
  out.unknowns = Op::unknowns;
  out.lattice = lattice;
  const Mat<dim> inverse = lattice.inverse();
  for (const RateBlock<dim>& b : local_rate_jacobian(op, y, base)) {
    const Vec<dim> s = inverse * b.offset;
    const Eigen::Matrix<int, dim, 1> n = s.array().round().template cast<int>();
    if ((s - n.template cast<double>()).cwiseAbs().maxCoeff() > 1e-9)
      throw InvalidInput("source offset " + format_point(b.offset) + " m is not a lattice vector");
    out.blocks.push_back({n, b.J});
  }
  return out;
}

/// J(k) at the reduced wave vector xi (k = pi B^-T xi).
template <int dim>
ComplexDynMat bloch_matrix(const BlochOperator<dim>& op, const Vec<dim>& xi);

/// The physical wave vector k = pi B^-T xi (rad/m) of a reduced one.
template <int dim>
Vec<dim> wave_vector(const BlochOperator<dim>& op, const Vec<dim>& xi);

} // namespace mfstab
