#include "mfstab/internal_force.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

namespace mfstab {

void KernelSettings::validate() const {
  if (!(support_ratio > 1.0) || !(support_ratio <= 10.0))
    throw InvalidInput("support ratio R0/h = " + num(support_ratio) +
                       ": must lie in (1, 10] (R0 <= h leaves a particle without neighbours)");
  if (frame == KernelFrame::eulerian && gradient == GradientKind::sph)
    throw InvalidInput("gradient 'sph' with the Eulerian kernel: not offered (it needs current "
                       "particle volumes from a summation density or a continuity equation); use "
                       "the Lagrangian kernel (total-Lagrangian SPH) or the gradients corrected, "
                       "shepard");
  if (!(stabilisation >= 0.0) || !(stabilisation <= 10.0))
    throw InvalidInput("stabilisation alpha = " + num(stabilisation) +
                       ": must lie in [0, 10] (0 = off; the non-affine stiffness alpha G / R0^2)");
  if (stabilisation > 0.0 &&
      (frame != KernelFrame::lagrangian || gradient != GradientKind::corrected))
    throw InvalidInput("stabilisation alpha = " + num(stabilisation) + " with the " +
                       to_string(frame) + " kernel and " + to_string(gradient) +
                       " gradients: offered for the Lagrangian kernel with corrected gradients "
                       "only (its residual vanishes on affine fields only there); use 0");
}

template <int dim>
Configuration<dim> homogeneous_configuration(const ParticleModel<dim>& model, const Mat<dim>& F) {
  if (!(F.determinant() > 0.0))
    throw InvalidInput("deformation gradient with det F = " + num(F.determinant()) +
                       ": must be positive");
  Configuration<dim> c;
  c.cell_deformation = F;
  c.x.reserve(model.X.size());
  for (const Vec<dim>& X : model.X)
    c.x.push_back(F * X);
  return c;
}

namespace {

// Whether the segment p -> p + d crosses the crack segment a-b (proper intersection, 2D).
template <int dim>
bool crosses(const Vec<dim>& p, const Vec<dim>& d, const CrackSegment<dim>& c) {
  if constexpr (dim != 2) {
    return false;
  } else {
    auto cross = [](const Vec<2>& u, const Vec<2>& v) { return u(0) * v(1) - u(1) * v(0); };
    const Vec<2> e = c.b - c.a;
    const double den = cross(d, e);
    if (den == 0.0) return false; // parallel
    const Vec<2> w = c.a - p;
    const double t = cross(w, e) / den, u = cross(w, d) / den;
    return t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0;
  }
}

// The diffraction rule's distance from X to X_J = X + d around the nearer tip c of crack c (see
// CrackRule): r = (u / s0)^lambda s0 with u = s1 + s2, and its gradient with respect to X,
//   grad r = lambda (u/s0)^(lambda-1) grad s2 + (1 - lambda) (u/s0)^lambda grad s0,
//   grad s2 = (X - c) / s2,  grad s0 = -d / s0.
// r < 0 when the crack has no tip (both ends on the boundary).
template <int dim>
BentDistance<dim> diffracted_distance(const Vec<dim>& X, const Vec<dim>& d,
                                      const CrackSegment<dim>& c, double lambda) {
  BentDistance<dim> best;
  const double s0 = d.norm();
  for (int end = 0; end < 2; ++end) {
    if (!(end == 0 ? c.a_is_tip : c.b_is_tip)) continue;
    const Vec<dim>& tip = end == 0 ? c.a : c.b;
    const Vec<dim> to_tip = X - tip;
    const double s1 = (X + d - tip).norm(), s2 = to_tip.norm();
    if (!(s2 > 0.0)) continue; // the point sits on the tip: no direction around it
    const double u = s1 + s2, ratio = u / s0;
    const double r = std::pow(ratio, lambda) * s0;
    if (best.r >= 0.0 && r >= best.r) continue;
    best.r = r;
    best.grad = lambda * std::pow(ratio, lambda - 1.0) * to_tip / s2 -
                (1.0 - lambda) * std::pow(ratio, lambda) * d / s0;
  }
  return best;
}

// Uncorrected gradients: g^_J = g_J - phi_J G_q with G_q = sum_J g_J and phi_J the point's own
// interpolation (delta_JI at particle I, w_J(X_s) at a stress point), so that sum_J g^_J = 0
// (zero for Shepard gradients up to round-off, non-zero for SPH gradients off symmetric points);
// then C_q = I - sum_J offset_J (x) g^_J.
template <int dim>
void make_zero_sum(const QuadraturePoint<dim>& qp, ReferenceStencil<dim>& st) {
  Vec<dim> G = Vec<dim>::Zero();
  for (const Vec<dim>& g : st.grad)
    G += g;
  for (std::size_t k = 0; k < st.grad.size(); ++k) {
    double phi = st.w[k];
    if (!qp.is_stress_point())
      phi = (st.particle[k] == qp.particle && st.image[k].isZero() &&
             (!st.any_mirror || st.mirror[k] == 0))
                ? 1.0
                : 0.0;
    st.grad[k] -= phi * G;
  }
  Mat<dim> M = Mat<dim>::Zero();
  for (std::size_t k = 0; k < st.grad.size(); ++k)
    M += st.offset[k] * st.grad[k].transpose();
  st.deformation_offset = Mat<dim>::Identity() - M;
}

} // namespace

template <int dim>
InternalForce<dim>::InternalForce(ParticleModel<dim> model, KernelSettings settings,
                                  Material material)
    : model_(std::move(model)), settings_(settings), material_(std::move(material)) {
  settings_.validate();
  if (!(model_.spacing > 0.0))
    throw InvalidInput("particle spacing h = " + num(model_.spacing) + " m: must be > 0");
  if (model_.X.empty()) throw InvalidInput("particle model has no particles");
  cell_inverse_ = model_.box.cell.inverse();
  periodic_ = model_.box.any_periodic();
  if (!model_.cracks.empty() && (dim != 2 || settings_.frame != KernelFrame::lagrangian))
    throw InvalidInput(
        "cracks (visibility or diffraction rule) are supported for the 2D Lagrangian kernel only");
  if (model_.crack_rule == CrackRule::diffraction &&
      !(model_.diffraction_exponent >= 1.0 && model_.diffraction_exponent <= 10.0))
    throw InvalidInput("diffraction exponent lambda = " + num(model_.diffraction_exponent) +
                       ": allowed [1, 10]");
  const double R0 = support_radius();
  check_mirror_planes();
  // A bent path is never shorter than the straight one: the search within R0 finds them all.
  const NeighbourSearch<dim> search(model_.X, model_.box, R0);
  const MirrorPlanes<dim>& planes = model_.mirrors;
  stencil_.resize(model_.quadrature.size());
  std::vector<BentDistance<dim>> bent;
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q) {
    ReferenceStencil<dim>& st = stencil_[q];
    const Vec<dim>& Xq = model_.quadrature[q].X;
    bent.clear();
    bool any_bent = false;
    // the neighbours and, beside symmetry planes, their mirror images (mirror_planes.hpp; not
    // with cracks, checked above)
    auto add = [&](int j, const Vec<dim>& d, const Eigen::Matrix<int, dim, 1>& n, unsigned m) {
      BentDistance<dim> path;
      for (const CrackSegment<dim>& c : model_.cracks) {
        if (!crosses<dim>(Xq, d, c)) continue;
        if (model_.crack_rule == CrackRule::visibility) return; // not visible
        const BentDistance<dim> around =
            diffracted_distance<dim>(Xq, d, c, model_.diffraction_exponent);
        if (!(around.r >= 0.0 && around.r < R0)) return;      // no tip near, or bent out of reach
        if (path.r < 0.0 || around.r > path.r) path = around; // crossing two cracks: the longer
      }
      any_bent = any_bent || path.r >= 0.0;
      bent.push_back(path);
      st.particle.push_back(j);
      st.image.push_back(n);
      st.offset.push_back(d);
      if (planes.any()) st.mirror.push_back(static_cast<unsigned char>(m));
      st.any_mirror = st.any_mirror || m != 0;
    };
    planes.for_each_neighbour(search, Xq, model_.X, plane_tolerance_, add);
    std::vector<double> volumes; // the neighbours' V^0, needed by the SPH gradient only; a
    if (settings_.gradient == GradientKind::sph) // particle on k planes: 2^k V^0 in the whole body
      for (int j : st.particle)
        volumes.push_back(model_.mass_volume[j] *
                          planes.multiplicity(model_.X[j], plane_tolerance_));
    try {
      KernelAtPoint<dim, double> k =
          evaluate_kernel<dim, double>(st.offset, settings_.weight, R0, settings_.gradient,
                                       &volumes, any_bent ? &bent : nullptr);
      st.w = std::move(k.w);
      st.grad = std::move(k.grad);
      if (settings_.gradient != GradientKind::corrected) make_zero_sum(model_.quadrature[q], st);
    } catch (const DegenerateDiscretisation& e) {
      throw DegenerateDiscretisation(std::string(e.what()) + ", at " + describe(q) +
                                     " (support ratio R0/h = " + num(settings_.support_ratio) +
                                     ")");
    }
  }
  flatten_stencils();
  std::vector<double> volumes;
  for (const QuadraturePoint<dim>& qp : model_.quadrature)
    volumes.push_back(qp.volume);
  // G scales the term; not computed without it (a Cauchy-Born material's G is a lattice sum)
  const double G = settings_.stabilisation > 0.0 ? shear_modulus(material_) : 0.0;
  stabilisation_ = NonAffineStabilisation<dim>(settings_.stabilisation, G, R0, volumes, stencil_);
  if (stabilisation_.active() && !periodic_)
    stabilisation_.assemble_matrix(stencil_, model_.X.size()); // the solver's path
}

template <int dim>
void InternalForce<dim>::check_mirror_planes() {
  plane_tolerance_ = 1e-6 * model_.spacing;
  const MirrorPlanes<dim>& planes = model_.mirrors;
  if (!planes.any()) return;
  if (periodic_)
    throw InvalidInput("mirror (symmetry) planes with periodic directions: not offered; use one "
                       "or the other");
  if (!model_.cracks.empty())
    throw InvalidInput("mirror (symmetry) planes with cracks: not offered (a crack's rule would "
                       "need its mirrored segments)");
  for (int a = 0; a < dim; ++a) {
    if (!planes.mirrored[a]) continue;
    double lo = INFINITY, hi = -INFINITY; // the modelled part lies on one side of the plane
    for (const Vec<dim>& X : model_.X)
      lo = std::min(lo, X(a) - planes.position(a)), hi = std::max(hi, X(a) - planes.position(a));
    const std::string plane =
        "mirror plane X_" + std::to_string(a) + " = " + num(planes.position(a)) + " m";
    if (!std::isfinite(planes.position(a))) throw InvalidInput(plane + ": must be finite");
    if (lo < -plane_tolerance_ && hi > plane_tolerance_)
      throw InvalidInput(plane + " cuts the model (particles from " + num(lo) + " to " + num(hi) +
                         " m off it): the particles must lie on one side of each symmetry plane");
    const double gap = std::min(std::abs(lo), std::abs(hi));
    if (gap > support_radius())
      throw InvalidInput(plane + " lies " + num(gap) +
                         " m from the nearest particle, beyond the "
                         "support radius R0 = " +
                         num(support_radius()) +
                         " m: no kernel would see its images (a plane through the model's face "
                         "is meant)");
  }
}

template <int dim>
Vec<dim> InternalForce<dim>::entry_point(const ReferenceStencil<dim>& st, std::size_t k,
                                         const std::vector<Vec<dim>>& x,
                                         const Mat<dim>& cell_now) const {
  const Vec<dim>& xJ = x[st.particle[k]];
  if (st.any_mirror && st.mirror[k] != 0) return model_.mirrors.reflect_point(xJ, st.mirror[k]);
  return xJ + cell_now * st.image[k].template cast<double>();
}

template <int dim>
void InternalForce<dim>::flatten_stencils() {
  flat_start_.assign(1, 0);
  flat_particle_.clear();
  flat_grad_.clear();
  flat_mirror_.clear();
  for (const ReferenceStencil<dim>& st : stencil_) {
    flat_particle_.insert(flat_particle_.end(), st.particle.begin(), st.particle.end());
    flat_grad_.insert(flat_grad_.end(), st.grad.begin(), st.grad.end());
    flat_mirror_.insert(flat_mirror_.end(), st.mirror.begin(), st.mirror.end()); // or none
    flat_start_.push_back(flat_particle_.size());
  }
}

template <int dim>
InternalForce<dim>::InternalForce(ParticleModel<dim> model, KernelSettings settings,
                                  Material material, std::shared_ptr<const HistoryMaterial> history)
    : InternalForce(std::move(model), settings, std::move(material)) {
  history_ = std::move(history);
}

template <int dim>
std::vector<double> InternalForce<dim>::initial_history() const {
  if (!history_) return {};
  const int n = history_size();
  std::vector<double> h(model_.quadrature.size() * std::size_t(n));
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q)
    history_->initial_history(h.data() + q * n);
  return h;
}

template <int dim>
double InternalForce<dim>::current_support_radius(const Mat<dim>& cell_deformation) const {
  return current_support_ratio<dim>(settings_, cell_deformation) * model_.spacing;
}

template <int dim>
NeighbourSearch<dim> InternalForce<dim>::current_search(const Configuration<dim>& c) const {
  PeriodicBox<dim> box = model_.box;
  box.cell = c.cell_deformation * model_.box.cell;
  return NeighbourSearch<dim>(c.x, box, current_support_radius(c.cell_deformation));
}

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
  std::optional<NeighbourSearch<dim>> search;
  if (settings_.frame == KernelFrame::eulerian) search.emplace(current_search(c));
  const NeighbourSearch<dim>* s = search ? &*search : nullptr;
  auto pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const long nq = static_cast<long>(model_.quadrature.size());
  const std::size_t nh = std::size_t(history_size());
  if (nh > 0) {
    if (history_in == nullptr || history_out == nullptr ||
        history_in->size() != std::size_t(nq) * nh)
      throw InvalidInput("material '" + history_->name() + "' has history: assemble needs " +
                         std::to_string(std::size_t(nq) * nh) +
                         " numbers of committed history and a buffer");
    history_out->resize(std::size_t(nq) * nh);
  }
  auto h_in = [&](long q) { return nh ? history_in->data() + q * nh : nullptr; };
  auto h_out = [&](long q) { return nh ? history_out->data() + q * nh : nullptr; };
  f.assign(model_.X.size(), Vec<dim>::Zero());
  if (F_q) F_q->resize(nq);
  if (P_q) P_q->resize(nq);
  auto add = [&](long q, const QuadratureContribution<dim, double>& qc) {
    for (std::size_t k = 0; k < qc.particle.size(); ++k)
      f[qc.particle[k]] += qc.force[k];
    if (F_q) (*F_q)[q] = qc.F;
    if (P_q) (*P_q)[q] = qc.P;
  };
  if (settings_.frame == KernelFrame::lagrangian) {
    // F_q and P_q of a point, then f_J += G_q g_J with G_q = V_q P_q (eq. 8, the arithmetic of
    // quadrature_forces) from the flat stencil arrays. With a workspace and threads > 1: first
    // F_q, P_q of every point in parallel, then the forces in the serial order of the points; the
    // same arithmetic in the same order for any thread count, so bit-identical forces, and
    // nothing per neighbour is stored between the phases.
    std::vector<Mat<dim>> own_F, own_P;
    std::vector<Mat<dim>>& Fs = F_q ? *F_q : workspace ? workspace->F : own_F;
    std::vector<Mat<dim>>& Ps = P_q ? *P_q : workspace ? workspace->P : own_P;
    Fs.resize(nq);
    Ps.resize(nq);
    const Mat<dim> cell_now = c.cell_deformation * model_.box.cell;
    auto scatter = [&](long q) { // f_J += G_q g_J, G_q = V_q P_q (eq. 8)
      const Mat<dim> G = Ps[q] * model_.quadrature[q].volume;
      const ReferenceStencil<dim>& st = stencil_[q];
      if (!st.any_mirror)
        for (std::size_t k = flat_start_[q]; k < flat_start_[q + 1]; ++k)
          f[flat_particle_[k]] += G * flat_grad_[k];
      else // a mirror image's force acts on its particle as S_m f
        for (std::size_t k = flat_start_[q]; k < flat_start_[q + 1]; ++k)
          f[flat_particle_[k]] +=
              MirrorPlanes<dim>::reflect_vector(Vec<dim>(G * flat_grad_[k]), flat_mirror_[k]);
      if (stabilisation_.active() && !stabilisation_.has_matrix())
        stabilise<double>(q, pos, c.x, cell_now, Fs[q], [&](std::size_t k, const Vec<dim>& fk) {
          f[st.particle[k]] += to_particle<double>(st, k, fk);
        });
    };
    // without periodic images: the stabilisation as one sparse product f += K_s u, by rows
    auto stabilise_rows = [&](int parts) {
      if (!stabilisation_.has_matrix()) return;
      const long n = long(f.size());
#pragma omp parallel for schedule(static) num_threads(parts)
      for (long p = 0; p < parts; ++p)
        stabilisation_.add_matrix_forces(c.x, model_.X, f, n * p / parts, n * (p + 1) / parts);
    };
    if (workspace == nullptr || threads <= 1) { // one pass: the point's stencil is still cached
      for (long q = 0; q < nq; ++q) {
        lagrangian_stress<double>(q, pos, c.x, cell_now, Fs[q], Ps[q], h_in(q), h_out(q));
        scatter(q);
      }
      stabilise_rows(1);
      return;
    }
    long failed_at = nq;
    std::exception_ptr failure;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long q = 0; q < nq; ++q) {
      try {
        lagrangian_stress<double>(q, pos, c.x, cell_now, Fs[q], Ps[q], h_in(q), h_out(q));
      } catch (...) {
#pragma omp critical(mfstab_assemble_failure)
        if (q < failed_at) failed_at = q, failure = std::current_exception(); // the first point
      }
    }
    if (failure) std::rethrow_exception(failure);
    for (long q = 0; q < nq; ++q)
      scatter(q);
    stabilise_rows(threads);
    return;
  }
  if (workspace == nullptr || threads <= 1) {
    QuadratureContribution<dim, double> qc;
    for (long q = 0; q < nq; ++q) {
      contribution<double>(q, pos, c, s, qc, h_in(q), h_out(q));
      add(q, qc);
    }
    return;
  }
  // Phase 1 in parallel, each point into its own buffer; phase 2 adds them in serial order.
  auto& buffers = workspace->contributions;
  buffers.resize(nq);
  long failed_at = nq;
  std::exception_ptr failure;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long q = 0; q < nq; ++q) {
    try {
      contribution<double>(q, pos, c, s, buffers[q], h_in(q), h_out(q));
    } catch (...) {
#pragma omp critical(mfstab_assemble_failure)
      if (q < failed_at) failed_at = q, failure = std::current_exception(); // the first point fails
    }
  }
  if (failure) std::rethrow_exception(failure);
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

template <int dim>
std::string InternalForce<dim>::describe(std::size_t q) const {
  const QuadraturePoint<dim>& qp = model_.quadrature[q];
  return std::string(qp.is_stress_point() ? "stress point" : "particle quadrature point") + " " +
         std::to_string(q) +
         (qp.is_stress_point() ? "" : " (particle " + std::to_string(qp.particle) + ")") +
         " at X = " + format_point(qp.X);
}

template Configuration<1> homogeneous_configuration(const ParticleModel<1>&, const Mat<1>&);
template Configuration<2> homogeneous_configuration(const ParticleModel<2>&, const Mat<2>&);
template Configuration<3> homogeneous_configuration(const ParticleModel<3>&, const Mat<3>&);
template class InternalForce<1>;
template class InternalForce<2>;
template class InternalForce<3>;

} // namespace mfstab
