// Shepard kernel (paper eq. 3) and corrected gradients, evaluated at one point from its neighbours.
//
// Given neighbour offsets d_J = x_J - x (x the evaluation point, x_J the particles within the
// support radius R0, in whichever frame the kernel lives: reference X for the Lagrangian kernel,
// current x for the Eulerian kernel), the Shepard functions and their gradients are
//   w_J = W_J / sum_K W_K,   grad w_J = (grad W_J - w_J grad sum_K W_K) / sum_K W_K,
//   grad W_J = W'(q)/(q R0^2) (x - x_J),  q = |x - x_J| / R0.
// They reproduce constants: sum_J w_J = 1, sum_J grad w_J = 0.
//
// Corrected gradient (right-multiplied moment matrix, after Belytschko, Krongauz, Dolbow & Gerlach
// 1998):
//   M = sum_K d_K (x) grad w_K,   grad~ w_J = M^-T grad w_J,
// so that sum_J x_J (x) grad~ w_J = I and sum_J grad~ w_J = 0 exactly (linear completeness of the
// derivatives). The correction changes gradients only; the functions stay Shepard functions.
// A singular M (the kernel lost its neighbours) raises DegenerateDiscretisation.
//
// Plain SPH gradient (no Shepard normalisation, the form of most SPH solid codes):
//   grad w_J = V_J grad W_J / (c_dim R0^dim),   c_dim = weight_integral(weight, dim),
// with V_J the neighbour's volume; sum_J grad w_J = 0 holds only where the neighbourhood is
// symmetric, and sum_J d_J (x) grad w_J ~ I only for a full, uniform neighbourhood. The functions
// w_J stay Shepard functions (they slave the stress points, eq. 2).
//
// Around a crack tip the distance may be a path bent around the tip instead of |x - x_J| (the
// diffraction method, see internal_force.cpp): W_J = W(r_J / R0), grad_x W_J = W'(q)/R0 grad_x r_J.
// The correction above keeps the derivatives linearly complete for any such weights.
//
// Templated on the scalar so that the Eulerian kernel can be differentiated with respect to
// positions.
#pragma once

#include "mfstab/enum_names.hpp"
#include "mfstab/types.hpp"
#include "mfstab/weight_function.hpp"

#include <cmath>
#include <vector>

namespace mfstab {

enum class GradientKind { shepard, corrected, sph };
constexpr std::array<EnumName<GradientKind>, 3> names_of(GradientKind) {
  return {{{GradientKind::corrected, "corrected"},
           {GradientKind::shepard, "shepard"},
           {GradientKind::sph, "sph"}}};
}

/// Kernel values and gradients at one evaluation point; entry J belongs to the J-th neighbour
/// offset.
template <int dim, class S = double>
struct KernelAtPoint {
  std::vector<S> w;              // Shepard functions w_J
  std::vector<Vec<dim, S>> grad; // (corrected) gradients, in 1/m
};

/// A neighbour's distance bent around a crack tip: r (m) and its gradient with respect to the
/// evaluation point. r < 0 marks a straight line of sight (r = |d_J|).
template <int dim>
struct BentDistance {
  double r = -1.0;
  Vec<dim> grad = Vec<dim>::Zero();
};

/// Reciprocal-condition threshold below which the moment matrix counts as singular.
inline constexpr double moment_matrix_rcond_limit = 1e-8;

/// Evaluates Shepard functions and gradients from the offsets d_J = x_J - x. The SPH gradient
/// needs the neighbours' volumes `volumes[J]` (m^dim; InvalidInput without them).
/// `bent[J]`, where given, replaces the J-th distance (diffraction around a crack tip).
/// Throws DegenerateDiscretisation if no neighbour carries weight, or (corrected gradients) if the
/// moment matrix is singular; the caller adds where the point is.
template <int dim, class S>
KernelAtPoint<dim, S> evaluate_kernel(const std::vector<Vec<dim, S>>& offsets, WeightKind weight,
                                      double support_radius, GradientKind gradient,
                                      const std::vector<double>* volumes = nullptr,
                                      const std::vector<BentDistance<dim>>* bent = nullptr) {
  using std::sqrt;
  const std::size_t n = offsets.size();
  const double inv_R0_sq = 1.0 / (support_radius * support_radius);
  std::vector<S> W(n);
  std::vector<Vec<dim, S>> gradW(n);
  S sumW(0.0);
  Vec<dim, S> grad_sumW = Vec<dim, S>::Constant(S(0.0));
  for (std::size_t J = 0; J < n; ++J) {
    if (bent != nullptr && (*bent)[J].r >= 0.0) {
      const double q = (*bent)[J].r / support_radius;
      W[J] = S(weight_value(weight, q));
      // grad_x W_J = W'(q) / R0 grad_x r_J, W'(q) = q (W'(q)/q)
      const double slope = weight_slope_over_q(weight, q) * q / support_radius;
      for (int a = 0; a < dim; ++a)
        gradW[J](a) = S(slope * (*bent)[J].grad(a));
      sumW += W[J];
      grad_sumW += gradW[J];
      continue;
    }
    const S r2 = offsets[J].squaredNorm();
    // At R = 0 use q = 0 exactly: W'(q)/q is finite there and sqrt would have no derivative.
    const S q = (value_of(r2) > 0.0) ? S(sqrt(r2 * inv_R0_sq)) : S(0.0);
    W[J] = weight_value(weight, q);
    // grad_x W_J = W'(q)/(q R0^2) (x - x_J) = -W'(q)/(q R0^2) d_J
    gradW[J] = offsets[J] * S(-weight_slope_over_q(weight, q) * inv_R0_sq);
    sumW += W[J];
    grad_sumW += gradW[J];
  }
  if (!(value_of(sumW) > 0.0))
    throw DegenerateDiscretisation(
        "no neighbour within the support radius R0 = " + num(support_radius) + " m (" +
        std::to_string(n) + " candidates): the kernel is empty");
  KernelAtPoint<dim, S> k;
  k.w.resize(n);
  k.grad.resize(n);
  const S inv_sum = 1.0 / sumW;
  for (std::size_t J = 0; J < n; ++J) {
    k.w[J] = W[J] * inv_sum;
    k.grad[J] = (gradW[J] - grad_sumW * k.w[J]) * inv_sum;
  }
  if (gradient == GradientKind::shepard) return k;
  if (gradient == GradientKind::sph) {
    if (volumes == nullptr || volumes->size() != n)
      throw InvalidInput("the SPH gradient needs one volume per neighbour");
    const double norm =
        1.0 / (weight_integral(weight, dim) * std::pow(support_radius, static_cast<double>(dim)));
    for (std::size_t J = 0; J < n; ++J)
      k.grad[J] = gradW[J] * S((*volumes)[J] * norm);
    return k;
  }

  Mat<dim, S> M = Mat<dim, S>::Constant(S(0.0));
  for (std::size_t J = 0; J < n; ++J)
    M += offsets[J] * k.grad[J].transpose();
  Mat<dim> Mv;
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b)
      Mv(a, b) = value_of(M(a, b));
  const double scale = Mv.cwiseAbs().maxCoeff();
  const double rcond = (scale > 0.0) ? std::abs(Mv.determinant()) / std::pow(scale, dim) : 0.0;
  if (!(rcond > moment_matrix_rcond_limit))
    throw DegenerateDiscretisation(
        "singular moment matrix: det M / max|M|^" + std::to_string(dim) + " = " + num(rcond) +
        " (must exceed " + num(moment_matrix_rcond_limit) + "); " + std::to_string(n) +
        " neighbours within R0 = " + num(support_radius) +
        " m; corrected gradients need at least " + std::to_string(dim + 1) +
        " neighbours not on one line or plane");
  const Mat<dim, S> C = M.inverse().transpose();
  for (std::size_t J = 0; J < n; ++J)
    k.grad[J] = C * k.grad[J];
  return k;
}

} // namespace mfstab
