// assemble(): the solver's loop over the quadrature points (eq. 7, 8), and the stabilisation's
// energy and forces point by point. Every point is evaluated by the functions contribution<S>()
// runs (lagrangian_point.hpp, eulerian_point.hpp); this file only orders the work: two phases on
// several threads, the points' forces added in their serial order (bit-identical forces for any
// thread count), and the stabilisation of a model without periodic images as f_s = K_s u.
#include "mfstab/internal_force.hpp"

#include <exception>

namespace mfstab {

namespace {

// fn(q) for every point q < n on `threads` threads (OpenMP); the exception of the first point
// that fails, in point order, is rethrown, as a serial loop would have thrown it.
template <class Fn>
void for_each_point_in_parallel(long n, int threads, const Fn& fn) {
  long failed_at = n;
  std::exception_ptr failure;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long q = 0; q < n; ++q) {
    try {
      fn(q);
    } catch (...) {
#pragma omp critical(mfstab_assemble_failure)
      if (q < failed_at) failed_at = q, failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

} // namespace

template <int dim>
std::vector<Vec<dim>> InternalForce<dim>::assemble(const Configuration<dim>& c) const {
  std::vector<Vec<dim>> f;
  assemble(c, f);
  return f;
}

template <int dim>
void InternalForce<dim>::assemble(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                                  std::vector<Mat<dim>>* F_q, std::vector<Mat<dim>>* P_q,
                                  AssemblyWorkspace<dim>* workspace, int threads,
                                  const std::vector<double>* history_in,
                                  std::vector<double>* history_out) const {
  require_positions(c);
  const std::size_t nq = model_.quadrature.size(), nh = std::size_t(history_size());
  if (nh > 0) {
    if (history_in == nullptr || history_out == nullptr || history_in->size() != nq * nh)
      throw InvalidInput("material '" + history_->name() + "' has history: assemble needs " +
                         std::to_string(nq * nh) + " numbers of committed history and a buffer");
    history_out->resize(nq * nh);
  }
  const double* h_in = nh ? history_in->data() : nullptr;
  double* h_out = nh ? history_out->data() : nullptr;
  f.assign(model_.X.size(), Vec<dim>::Zero());
  if (F_q) F_q->resize(nq);
  if (P_q) P_q->resize(nq);
  const int parts = workspace == nullptr ? 1 : std::max(threads, 1);
  if (settings_.frame == KernelFrame::eulerian) {
    assemble_eulerian(c, f, F_q, P_q, workspace, parts, h_in, h_out);
    return;
  }
  std::vector<Mat<dim>> own_F, own_P; // F_q, P_q between the phases
  std::vector<Mat<dim>>& Fs = F_q ? *F_q : workspace ? workspace->F : own_F;
  std::vector<Mat<dim>>& Ps = P_q ? *P_q : workspace ? workspace->P : own_P;
  Fs.resize(nq);
  Ps.resize(nq);
  assemble_lagrangian(c, f, Fs, Ps, parts, h_in, h_out);
}

template <int dim>
void InternalForce<dim>::assemble_lagrangian(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                                             std::vector<Mat<dim>>& Fs, std::vector<Mat<dim>>& Ps,
                                             int threads, const double* h_in, double* h_out) const {
  // Per point: F_q, P_q (lagrangian_stress), then f_J += G_q g_J with G_q = V_q P_q (eq. 8,
  // lagrangian_forces), the lines and arithmetic of contribution<S>(). On threads > 1: first
  // F_q, P_q of every point in parallel, then the forces in the serial order of the points; the
  // same arithmetic in the same order for any thread count, and nothing per neighbour is stored
  // between the phases.
  const long nq = static_cast<long>(model_.quadrature.size());
  const std::size_t nh = std::size_t(history_size());
  auto pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const Mat<dim> cell_now = c.cell_deformation * model_.box.cell;
  auto stress = [&](long q) {
    lagrangian_stress<double>(q, pos, c.x, cell_now, Fs[q], Ps[q], h_in ? h_in + q * nh : nullptr,
                              h_out ? h_out + q * nh : nullptr);
  };
  auto scatter = [&](long q) {
    const Mat<dim> G = Ps[q] * model_.quadrature[q].volume;
    lagrangian_forces<double>(q, G, [&](std::size_t, int J, const Vec<dim>& fJ) { f[J] += fJ; });
    if (stabilisation_.active() && !stabilisation_.has_matrix()) { // periodic: point by point
      const ReferenceStencil<dim>& st = stencil_[q];
      stabilise<double>(q, pos, c.x, cell_now, Fs[q], [&](std::size_t k, const Vec<dim>& fk) {
        f[st.particle[k]] += to_particle<double>(st, k, fk);
      });
    }
    if (pair_penalty_.active()) { // pair_penalty.hpp: point by point, at F_q of the first phase
      const ReferenceStencil<dim>& st = stencil_[q];
      penalise_pairs<double>(q, pos, c.x, cell_now, Fs[q], [&](std::size_t k, const Vec<dim>& fk) {
        f[st.particle[k]] += to_particle<double>(st, k, fk);
      });
    }
  };
  if (threads <= 1) { // one pass: the point's stencil is still cached
    for (long q = 0; q < nq; ++q) {
      stress(q);
      scatter(q);
    }
  } else {
    for_each_point_in_parallel(nq, threads, stress);
    for (long q = 0; q < nq; ++q)
      scatter(q);
  }
  if (!stabilisation_.has_matrix()) return;
  // without periodic images: the stabilisation as one sparse product f += K_s u, by rows (each
  // row in its stored order: the same bits for any split)
  const long n = long(f.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long p = 0; p < threads; ++p)
    stabilisation_.add_matrix_forces(c.x, model_.X, f, n * p / threads, n * (p + 1) / threads);
}

template <int dim>
void InternalForce<dim>::assemble_eulerian(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                                           std::vector<Mat<dim>>* F_q, std::vector<Mat<dim>>* P_q,
                                           AssemblyWorkspace<dim>* workspace, int threads,
                                           const double* h_in, double* h_out) const {
  // contribution<double>() of every point (on threads > 1 into its own buffer, in parallel),
  // then its forces added in the serial order of the points
  const NeighbourSearch<dim> search = current_search(c);
  auto pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const long nq = static_cast<long>(model_.quadrature.size());
  const std::size_t nh = std::size_t(history_size());
  auto evaluate = [&](long q, QuadratureContribution<dim, double>& qc) {
    contribution<double>(q, pos, c, &search, qc, h_in ? h_in + q * nh : nullptr,
                         h_out ? h_out + q * nh : nullptr);
  };
  auto add = [&](long q, const QuadratureContribution<dim, double>& qc) {
    for (std::size_t k = 0; k < qc.particle.size(); ++k)
      f[qc.particle[k]] += qc.force[k];
    if (F_q) (*F_q)[q] = qc.F;
    if (P_q) (*P_q)[q] = qc.P;
  };
  if (threads <= 1) {
    QuadratureContribution<dim, double> qc;
    for (long q = 0; q < nq; ++q) {
      evaluate(q, qc);
      add(q, qc);
    }
    return;
  }
  auto& buffers = workspace->contributions;
  buffers.resize(nq);
  for_each_point_in_parallel(nq, threads, [&](long q) { evaluate(q, buffers[q]); });
  for (long q = 0; q < nq; ++q)
    add(q, buffers[q]);
}

template <int dim>
void InternalForce<dim>::require_positions(const Configuration<dim>& c) const {
  if (c.x.size() != model_.X.size())
    throw InvalidInput("configuration has " + std::to_string(c.x.size()) +
                       " positions but the model has " + std::to_string(model_.X.size()) +
                       " particles");
}

template <int dim>
template <class Sink>
double InternalForce<dim>::stabilisation_pass(const Configuration<dim>& c, const Sink& sink) const {
  require_positions(c);
  auto pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const Mat<dim> cell_now = c.cell_deformation * model_.box.cell;
  double W = 0.0;
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q) {
    const Mat<dim> F = lagrangian_deformation_gradient<double>(q, pos, c.x, cell_now);
    W += stabilise<double>(q, pos, c.x, cell_now, F,
                           [&](std::size_t k, const Vec<dim>& fk) { sink(q, k, fk); });
  }
  return W;
}

template <int dim>
double InternalForce<dim>::stabilisation_energy(const Configuration<dim>& c) const {
  if (!stabilisation_.active()) return 0.0;
  return stabilisation_pass(c, [](std::size_t, std::size_t, const Vec<dim>&) {});
}

template <int dim>
std::vector<Vec<dim>> InternalForce<dim>::stabilisation_force(const Configuration<dim>& c) const {
  std::vector<Vec<dim>> f(model_.X.size(), Vec<dim>::Zero());
  if (!stabilisation_.active()) return f;
  stabilisation_pass(c, [&](std::size_t q, std::size_t k, const Vec<dim>& fk) {
    f[stencil_[q].particle[k]] += to_particle<double>(stencil_[q], k, fk);
  });
  return f;
}

// The members defined here, for the three dimensions (the rest in internal_force.cpp).
#define MFSTAB_ASSEMBLY_MEMBERS(dim)                                                               \
  template std::vector<Vec<dim>> InternalForce<dim>::assemble(const Configuration<dim>&) const;    \
  template void InternalForce<dim>::assemble(                                                      \
      const Configuration<dim>&, std::vector<Vec<dim>>&, std::vector<Mat<dim>>*,                   \
      std::vector<Mat<dim>>*, AssemblyWorkspace<dim>*, int, const std::vector<double>*,            \
      std::vector<double>*) const;                                                                 \
  template void InternalForce<dim>::assemble_lagrangian(                                           \
      const Configuration<dim>&, std::vector<Vec<dim>>&, std::vector<Mat<dim>>&,                   \
      std::vector<Mat<dim>>&, int, const double*, double*) const;                                  \
  template void InternalForce<dim>::assemble_eulerian(                                             \
      const Configuration<dim>&, std::vector<Vec<dim>>&, std::vector<Mat<dim>>*,                   \
      std::vector<Mat<dim>>*, AssemblyWorkspace<dim>*, int, const double*, double*) const;         \
  template void InternalForce<dim>::require_positions(const Configuration<dim>&) const;            \
  template double InternalForce<dim>::stabilisation_energy(const Configuration<dim>&) const;       \
  template std::vector<Vec<dim>> InternalForce<dim>::stabilisation_force(                          \
      const Configuration<dim>&) const;
MFSTAB_ASSEMBLY_MEMBERS(1)
MFSTAB_ASSEMBLY_MEMBERS(2)
MFSTAB_ASSEMBLY_MEMBERS(3)
#undef MFSTAB_ASSEMBLY_MEMBERS

} // namespace mfstab
