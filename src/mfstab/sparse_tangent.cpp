#include "mfstab/sparse_tangent.hpp"

#include "mfstab/tangent.hpp"

#include <algorithm>
#include <optional>

namespace mfstab {

template <int dim>
Eigen::SparseMatrix<double> assemble_tangent(const InternalForce<dim>& force,
                                             const Configuration<dim>& c) {
  const int n = static_cast<int>(force.model().num_particles()) * dim;
  std::optional<NeighbourSearch<dim>> search;
  if (force.settings().frame == KernelFrame::eulerian) search.emplace(force.current_search(c));
  Eigen::SparseMatrix<double> K(n, n);
  std::vector<Eigen::Triplet<double>> triplets;
  TangentScratch scratch;
  const std::size_t nq = force.model().quadrature.size();
  auto flush = [&] { // compress batches to bound the memory of the triplet list
    Eigen::SparseMatrix<double> part(n, n);
    part.setFromTriplets(triplets.begin(), triplets.end());
    K += part;
    triplets.clear();
  };
  for (std::size_t q = 0; q < nq; ++q) {
    const LocalTangent<dim> t =
        quadrature_tangent<dim>(force, q, c, search ? &*search : nullptr, scratch);
    for (std::size_t r = 0; r < t.receivers.size(); ++r)
      for (std::size_t s = 0; s < t.sources.size(); ++s) {
        const Mat<dim>& B = t.blocks[r * t.sources.size() + s];
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b)
            if (B(a, b) != 0.0)
              triplets.emplace_back(t.receivers[r] * dim + a, t.sources[s] * dim + b, B(a, b));
      }
    if (triplets.size() > 20000000) flush();
  }
  flush();
  K.makeCompressed();
  return K;
}

template Eigen::SparseMatrix<double> assemble_tangent<1>(const InternalForce<1>&,
                                                         const Configuration<1>&);
template Eigen::SparseMatrix<double> assemble_tangent<2>(const InternalForce<2>&,
                                                         const Configuration<2>&);
template Eigen::SparseMatrix<double> assemble_tangent<3>(const InternalForce<3>&,
                                                         const Configuration<3>&);
namespace {

// H_k(aB, b) = sum_D A_aBbD g_k,D, then the block (a, b) of (j, k) is V sum_B g_j,B H_k(aB, b).
template <int dim>
void point_blocks(const Tensor4<3>& A, const ReferenceStencil<dim>& st,
                  std::vector<Eigen::Matrix<double, dim * dim, dim>>& H) {
  const std::size_t nb = st.particle.size();
  H.resize(nb);
  for (std::size_t k = 0; k < nb; ++k)
    for (int a = 0; a < dim; ++a)
      for (int B = 0; B < dim; ++B)
        for (int b = 0; b < dim; ++b) {
          double s = 0.0;
          for (int D = 0; D < dim; ++D)
            s += A(a * 3 + B, b * 3 + D) * st.grad[k](D);
          H[k](a * dim + B, b) = s;
        }
}

template <int dim>
double block_entry(const ReferenceStencil<dim>& st,
                   const std::vector<Eigen::Matrix<double, dim * dim, dim>>& H, std::size_t j,
                   std::size_t k, int a, int b) {
  double s = 0.0;
  for (int B = 0; B < dim; ++B)
    s += st.grad[j](B) * H[k](a * dim + B, b);
  return s;
}

} // namespace

template <int dim>
LagrangianTangent<dim>::LagrangianTangent(const InternalForce<dim>& force, std::vector<int> slot)
    : force_(&force), slot_(std::move(slot)) {
  if (!has_closed_form_tangent<dim>(force))
    throw InvalidInput("the closed-form tangent needs the Lagrangian kernel, a hyperelastic "
                       "material and no pair penalty");
  const ParticleModel<dim>& m = force.model();
  const int n_all = static_cast<int>(m.num_particles()) * dim;
  if (slot_.empty()) {
    slot_.resize(n_all);
    for (int i = 0; i < n_all; ++i)
      slot_[i] = i;
  }
  if (int(slot_.size()) != n_all)
    throw InvalidInput("tangent slots: " + std::to_string(slot_.size()) + " for " +
                       std::to_string(n_all) + " unknowns");
  int n = 0;
  for (int s : slot_)
    n = std::max(n, s + 1);
  // the pattern: every (row, column) some quadrature point touches, values 1 as placeholders
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    const ReferenceStencil<dim>& st = force.stencil(q);
    for (int J : st.particle)
      for (int K : st.particle)
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b) {
            const int r = slot_[J * dim + a], c = slot_[K * dim + b];
            if (r >= 0 && c >= 0) t.emplace_back(r, c, 1.0);
          }
  }
  K_.resize(n, n);
  K_.setFromTriplets(t.begin(), t.end());
  K_.makeCompressed();
  // each entry's place in K_'s values (column-major: column c, rows sorted)
  auto place = [&](int r, int c) {
    const int* rows = K_.innerIndexPtr();
    const int lo = K_.outerIndexPtr()[c], hi = K_.outerIndexPtr()[c + 1];
    return int(std::lower_bound(rows + lo, rows + hi, r) - rows);
  };
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    first_.push_back(place_.size());
    const ReferenceStencil<dim>& st = force.stencil(q);
    for (int J : st.particle)
      for (int K : st.particle)
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b) {
            const int r = slot_[J * dim + a], c = slot_[K * dim + b];
            place_.push_back(r >= 0 && c >= 0 ? place(r, c) : -1);
          }
  }
}

template <int dim>
const Eigen::SparseMatrix<double>& LagrangianTangent<dim>::assemble(const Configuration<dim>& c) {
  const InternalForce<dim>& force = *force_;
  const ParticleModel<dim>& m = force.model();
  auto pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  QuadratureContribution<dim, double> qc;
  std::vector<Eigen::Matrix<double, dim * dim, dim>> H;
  double* value = K_.valuePtr();
  std::fill(value, value + K_.nonZeros(), 0.0);
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    force.template contribution<double>(q, pos, c, nullptr, qc); // F_q, and the det F check
    const ReferenceStencil<dim>& st = force.stencil(q);
    point_blocks<dim>(tangent_moduli(force.material(), embed_in_3d<dim, double>(qc.F), dim), st, H);
    const double V = m.quadrature[q].volume;
    const std::size_t nb = st.particle.size();
    std::vector<double> S; // the stabilisation's S_jk (empty when off)
    if (force.stabilisation().active()) S = force.stabilisation().point_block(q, st);
    std::size_t i = first_[q];
    for (std::size_t j = 0; j < nb; ++j)
      for (std::size_t k = 0; k < nb; ++k)
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b, ++i)
            if (place_[i] >= 0) {
              // mirror images (mirror_planes.hpp): x_j - X_j = S_j (x_J - X_J), f_J = S_j f_j
              const double sign = st.any_mirror ? MirrorPlanes<dim>::sign(st.mirror[j], a) *
                                                      MirrorPlanes<dim>::sign(st.mirror[k], b)
                                                : 1.0;
              value[place_[i]] += sign * (V * block_entry<dim>(st, H, j, k, a, b) +
                                          (a == b && !S.empty() ? S[j * nb + k] : 0.0));
            }
  }
  return K_;
}

template <int dim>
Eigen::SparseMatrix<double> assemble_lagrangian_tangent(const InternalForce<dim>& force,
                                                        const Configuration<dim>& c) {
  LagrangianTangent<dim> t(force);
  return t.assemble(c);
}

template class LagrangianTangent<1>;
template class LagrangianTangent<2>;
template class LagrangianTangent<3>;
template Eigen::SparseMatrix<double> assemble_lagrangian_tangent<1>(const InternalForce<1>&,
                                                                    const Configuration<1>&);
template Eigen::SparseMatrix<double> assemble_lagrangian_tangent<2>(const InternalForce<2>&,
                                                                    const Configuration<2>&);
template Eigen::SparseMatrix<double> assemble_lagrangian_tangent<3>(const InternalForce<3>&,
                                                                    const Configuration<3>&);

} // namespace mfstab
