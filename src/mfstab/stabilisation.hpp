// Non-affine (hourglass-type) stabilisation of the Lagrangian kernel: a stiffness against the
// particle-scale motion that the quadrature point's deformation gradient does not see. Not in the
// paper; after the idea of Ganzenmueller's hourglass control for total-Lagrangian SPH (CMAME 286,
// 2015), written here as an exact quadratic energy instead of a force correction.
//
// At a quadrature point q with Shepard functions N_J = w_J(X_q), corrected gradients g_J and the
// reference offsets d_J = (X_J - X_q) - sum_K N_K (X_K - X_q) = X_J - X^h_q, the non-affine
// residual of neighbour J is (x^h_q = sum_K N_K x_K, F_q = sum_K x_K (x) g_K of eq. 15)
//   e_qJ = (x_J - x^h_q) - F_q d_J = sum_K c_qJK x_K,   c_qJK = delta_JK - N_K - g_K . d_J,
// zero for every affine field x = A X + b (since sum_K N_K = 1, sum_K g_K = 0, sum_K x_K (x) g_K
// = A), so it leaves homogeneous states alone; and objective, e(R x + t) = R e(x). The energy
//   W_s = (alpha G / (2 R0^2)) sum_q V_q sum_J N_J |e_qJ|^2          (J; G shear modulus, Pa)
// is quadratic with a constant matrix, W_s = 1/2 sum_KL K_KL x_K . x_L, and its forces are
//   f_K = dW_s/dx_K = (alpha G V_q / R0^2) sum_q [N_K (e_qK - E0_q) - E1_q g_K],
//   E0_q = sum_J N_J e_qJ (zero up to round-off), E1_q = sum_J N_J e_qJ (x) d_J,
// so the term conserves energy and its tangent is exact (state-independent). For a plane wave
// u_K = u exp(i k.X_K) it adds (alpha G / R0^2) sum_q V_q sum_J N_J |sum_K c_qJK exp(i k.X_K)|^2
// times the identity to the stiffness (the dispersion symbol). alpha = 0 switches it off.
//
// Periodic images: x_K above is the image position x_K + cell * n_K; all sums run over the
// stencil's entries (particle and image), the force going to the particle.
//
// Two evaluations of the same term: point() per quadrature point, O(n) in its n neighbours
// (templated: the analysis differentiates it), and, for a model without periodic directions, the
// assembled K (particles x particles, one scalar per pair: the term acts alike on every
// component), f = K u with u = x - X, which the solver uses (one sparse product instead of three
// passes per point; the energy is always summed point by point, free of the cancellation in
// 1/2 u . K u for large u). Their block per point,
//   S_jk = c_q sum_J N_J c_qJj c_qJk
//        = c_q (N_j delta_jk - N_j N_k - N_j g_k.d_j - N_k g_j.d_k + g_j . M_q g_k),
// M_q = sum_J N_J d_J (x) d_J, c_q = alpha G V_q / R0^2, uses sum_J N_J = 1, sum_J N_J d_J = 0.
// Mirror images (mirror_planes.hpp): entry j at particle J with mask m_j has x_j - X_j =
// S_j (x_J - X_J) and passes its force on as S_j f_j, so the block adds
// S_jk sign_a(m_j) sign_a(m_k) to component a of K_JK: one matrix per component then.
#pragma once

#include "mfstab/types.hpp"

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace mfstab {

template <int dim>
class NonAffineStabilisation {
public:
  NonAffineStabilisation() = default;
  /// alpha (dimensionless, >= 0), G the elastic shear modulus (Pa), R0 the support radius (m),
  /// V_q the quadrature volumes and the points' reference stencils (Shepard functions `w`,
  /// corrected gradients `grad`, offsets `offset` = X_J + image - X_q).
  template <class Stencil>
  NonAffineStabilisation(double alpha, double shear_modulus, double support_radius,
                         const std::vector<double>& volumes, const std::vector<Stencil>& stencils)
      : alpha_(alpha) {
    coef_.resize(stencils.size());
    centroid_.resize(stencils.size());
    for (std::size_t q = 0; q < stencils.size(); ++q) {
      coef_[q] = alpha * shear_modulus * volumes[q] / (support_radius * support_radius);
      Vec<dim> c = Vec<dim>::Zero(); // sum_K N_K (X_K - X_q) = X^h_q - X_q
      for (std::size_t k = 0; k < stencils[q].w.size(); ++k)
        c += stencils[q].w[k] * stencils[q].offset[k];
      centroid_[q] = c;
    }
  }

  bool active() const { return alpha_ > 0.0; }
  double alpha() const { return alpha_; }
  /// alpha G V_q / R0^2 (N/m in 3D).
  double coefficient(std::size_t q) const { return coef_[q]; }
  /// X^h_q - X_q (m).
  const Vec<dim>& centroid(std::size_t q) const { return centroid_[q]; }

  /// The term of point q: adds its force on stencil entry k through sink(k, f_k) (N) and returns
  /// its energy V_q alpha G / (2 R0^2) sum_J N_J |e_qJ|^2 (J). y(k) is the current position of
  /// entry k (with its image) minus any fixed point, F = sum_k y(k) (x) g_k the point's F_q.
  template <class S, class Stencil, class Positions, class Sink>
  S point(std::size_t q, const Stencil& st, const Mat<dim, S>& F, const Positions& y,
          const Sink& sink) const {
    const std::size_t n = st.w.size();
    const Vec<dim>& db = centroid_[q];
    Vec<dim, S> yh = Vec<dim, S>::Constant(S(0.0)); // x^h_q
    for (std::size_t k = 0; k < n; ++k)
      yh += y(k) * S(st.w[k]);
    auto residual = [&](std::size_t k) { // e_qk = (x_k - x^h_q) - F d_k
      const Vec<dim> d = st.offset[k] - db;
      return Vec<dim, S>(y(k) - yh - F * d.template cast<S>());
    };
    Vec<dim, S> E0 = Vec<dim, S>::Constant(S(0.0));
    Mat<dim, S> E1 = Mat<dim, S>::Constant(S(0.0));
    S squares = S(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec<dim, S> e = residual(k);
      const Vec<dim, S> we = e * S(st.w[k]);
      E0 += we;
      E1 += we * (st.offset[k] - db).template cast<S>().transpose();
      squares += we.dot(e);
    }
    const double c = coef_[q];
    for (std::size_t k = 0; k < n; ++k)
      sink(k, Vec<dim, S>((residual(k) - E0) * S(c * st.w[k]) -
                          E1 * (st.grad[k] * c).template cast<S>()));
    return S(0.5 * c) * squares;
  }

  /// S_jk of point q over its stencil's entries (row-major, n x n; N/m), see above.
  template <class Stencil>
  std::vector<double> point_block(std::size_t q, const Stencil& st) const {
    const std::size_t nb = st.w.size();
    std::vector<Vec<dim>> d(nb);
    Mat<dim> M = Mat<dim>::Zero();
    for (std::size_t j = 0; j < nb; ++j) {
      d[j] = st.offset[j] - centroid_[q];
      M += st.w[j] * d[j] * d[j].transpose();
    }
    const double c = coef_[q];
    std::vector<double> S(nb * nb);
    for (std::size_t j = 0; j < nb; ++j) {
      const Vec<dim> Mg = M * st.grad[j];
      for (std::size_t k = 0; k < nb; ++k)
        S[j * nb + k] =
            c * ((j == k ? st.w[j] : 0.0) - st.w[j] * st.w[k] - st.w[j] * st.grad[k].dot(d[j]) -
                 st.w[k] * st.grad[j].dot(d[k]) + Mg.dot(st.grad[k]));
    }
    return S;
  }

  /// Assembles K (n_particles x n_particles) from the points' blocks; the stencils' `particle`
  /// names the rows and columns, their `mirror` masks the signs (one K per component if any
  /// entry is a mirror image). For a model without periodic images only.
  template <class Stencil>
  void assemble_matrix(const std::vector<Stencil>& stencils, std::size_t n_particles) {
    bool mirrored = false;
    for (const Stencil& st : stencils)
      mirrored = mirrored || st.any_mirror;
    const int parts = mirrored ? dim : 1;
    const Eigen::Index n = Eigen::Index(n_particles);
    std::vector<Eigen::SparseMatrix<double, Eigen::RowMajor>> K(parts);
    std::vector<std::vector<Eigen::Triplet<double>>> t(parts);
    for (int a = 0; a < parts; ++a)
      K[a].resize(n, n);
    auto flush = [&] { // batches bound the triplets' memory
      for (int a = 0; a < parts; ++a) {
        Eigen::SparseMatrix<double, Eigen::RowMajor> part(n, n);
        part.setFromTriplets(t[a].begin(), t[a].end());
        K[a] += part;
        t[a].clear();
      }
    };
    for (std::size_t q = 0; q < stencils.size(); ++q) {
      const Stencil& st = stencils[q];
      const std::vector<double> S = point_block(q, st);
      const std::size_t nb = st.w.size();
      for (std::size_t j = 0; j < nb; ++j)
        for (std::size_t k = 0; k < nb; ++k)
          for (int a = 0; a < parts; ++a) {
            double sign = 1.0;
            if (st.any_mirror && ((st.mirror[j] ^ st.mirror[k]) >> a & 1u)) sign = -1.0;
            t[a].emplace_back(st.particle[j], st.particle[k], sign * S[j * nb + k]);
          }
      if (t[0].size() > 4000000) flush();
    }
    flush();
    for (int a = 0; a < parts; ++a) {
      K[a].makeCompressed();
      const bool same =
          K[a].nonZeros() == K[0].nonZeros() && // setFromTriplets keeps explicit
          std::equal(K[a].innerIndexPtr(),      // zeros: one pattern
                     K[a].innerIndexPtr() + K[a].nonZeros(), K[0].innerIndexPtr()) &&
          std::equal(K[a].outerIndexPtr(), K[a].outerIndexPtr() + n + 1, K[0].outerIndexPtr());
      if (!same) throw std::logic_error("stabilisation: the components' patterns differ");
    }
    matrix_ = std::move(K);
  }
  bool has_matrix() const { return !matrix_.empty(); }

  /// f_I += sum_J K_IJ u_J for the rows lo <= I < hi (u_J = x_J - X_J; each row summed in its
  /// stored order, so any split of the rows gives the same bits).
  template <class Vectors>
  void add_matrix_forces(const std::vector<Vec<dim>>& x, const std::vector<Vec<dim>>& X, Vectors& f,
                         Eigen::Index lo, Eigen::Index hi) const {
    if (matrix_.size() == 1) { // one scalar K for every component
      const int* outer = matrix_[0].outerIndexPtr();
      const int* inner = matrix_[0].innerIndexPtr();
      const double* value = matrix_[0].valuePtr();
      for (Eigen::Index I = lo; I < hi; ++I) {
        Vec<dim> s = Vec<dim>::Zero();
        for (int p = outer[I]; p < outer[I + 1]; ++p)
          s += value[p] * (x[inner[p]] - X[inner[p]]);
        f[I] += s;
      }
      return;
    }
    // mirror images: K per component, on one pattern (the same triplets' places for each)
    const int* outer = matrix_[0].outerIndexPtr();
    const int* inner = matrix_[0].innerIndexPtr();
    std::array<const double*, dim> value;
    for (int a = 0; a < dim; ++a)
      value[a] = matrix_[a].valuePtr();
    for (Eigen::Index I = lo; I < hi; ++I) {
      Vec<dim> s = Vec<dim>::Zero();
      for (int p = outer[I]; p < outer[I + 1]; ++p) {
        const Vec<dim> u = x[inner[p]] - X[inner[p]];
        for (int a = 0; a < dim; ++a)
          s(a) += value[a][p] * u(a);
      }
      f[I] += s;
    }
  }
  /// The coefficients c_qJK = delta_JK - N_K - g_K . d_J of point q (row J, column K over the
  /// stencil's entries): e_qJ = sum_K c_qJK x_K.
  template <class Stencil>
  std::vector<double> residual_matrix(std::size_t q, const Stencil& st) const {
    const std::size_t n = st.w.size();
    std::vector<double> c(n * n);
    for (std::size_t J = 0; J < n; ++J) {
      const Vec<dim> d = st.offset[J] - centroid_[q];
      for (std::size_t K = 0; K < n; ++K)
        c[J * n + K] = (J == K ? 1.0 : 0.0) - st.w[K] - st.grad[K].dot(d);
    }
    return c;
  }

private:
  double alpha_ = 0.0;
  std::vector<double> coef_;
  std::vector<Vec<dim>> centroid_;
  std::vector<Eigen::SparseMatrix<double, Eigen::RowMajor>> matrix_; // one, or one per component
};

} // namespace mfstab
