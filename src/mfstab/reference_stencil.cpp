#include "mfstab/reference_stencil.hpp"

#include "mfstab/neighbour_search.hpp"

#include <cmath>

namespace mfstab {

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

// The neighbours of point q and, beside symmetry planes, their mirror images (not with cracks,
// refused by InternalForce), with the bent distances of the diffraction rule (r < 0: straight);
// whether any is bent.
template <int dim>
bool gather_neighbours(const ParticleModel<dim>& model, const NeighbourSearch<dim>& search,
                       std::size_t q, double R0, double plane_tolerance, ReferenceStencil<dim>& st,
                       std::vector<BentDistance<dim>>& bent) {
  const Vec<dim>& Xq = model.quadrature[q].X;
  const MirrorPlanes<dim>& planes = model.mirrors;
  bent.clear();
  bool any_bent = false;
  auto add = [&](int j, const Vec<dim>& d, const Eigen::Matrix<int, dim, 1>& n, unsigned m) {
    BentDistance<dim> path;
    for (const CrackSegment<dim>& c : model.cracks) {
      if (!crosses<dim>(Xq, d, c)) continue;
      if (model.crack_rule == CrackRule::visibility) return; // not visible
      const BentDistance<dim> around =
          diffracted_distance<dim>(Xq, d, c, model.diffraction_exponent);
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
  planes.for_each_neighbour(search, Xq, model.X, plane_tolerance, add);
  return any_bent;
}

} // namespace

template <int dim>
std::vector<ReferenceStencil<dim>>
build_reference_stencils(const ParticleModel<dim>& model, double support_ratio, WeightKind weight,
                         GradientKind gradient, double plane_tolerance) {
  const double R0 = support_ratio * model.spacing;
  // A bent path is never shorter than the straight one: the search within R0 finds them all.
  const NeighbourSearch<dim> search(model.X, model.box, R0);
  const MirrorPlanes<dim>& planes = model.mirrors;
  std::vector<ReferenceStencil<dim>> stencils(model.quadrature.size());
  std::vector<BentDistance<dim>> bent;
  for (std::size_t q = 0; q < model.quadrature.size(); ++q) {
    ReferenceStencil<dim>& st = stencils[q];
    const bool any_bent = gather_neighbours(model, search, q, R0, plane_tolerance, st, bent);
    std::vector<double> volumes;       // the neighbours' V^0, needed by the SPH gradient only; a
    if (gradient == GradientKind::sph) // particle on k planes: 2^k V^0 in the whole body
      for (int j : st.particle)
        volumes.push_back(model.mass_volume[j] * planes.multiplicity(model.X[j], plane_tolerance));
    try {
      KernelAtPoint<dim, double> k = evaluate_kernel<dim, double>(
          st.offset, weight, R0, gradient, &volumes, any_bent ? &bent : nullptr);
      st.w = std::move(k.w);
      st.grad = std::move(k.grad);
      if (gradient != GradientKind::corrected) make_zero_sum(model.quadrature[q], st);
    } catch (const DegenerateDiscretisation& e) {
      throw DegenerateDiscretisation(std::string(e.what()) + ", at " +
                                     describe_quadrature_point(model, q) +
                                     " (support ratio R0/h = " + num(support_ratio) + ")");
    }
  }
  return stencils;
}

template <int dim>
std::string describe_quadrature_point(const ParticleModel<dim>& model, std::size_t q) {
  const QuadraturePoint<dim>& qp = model.quadrature[q];
  return std::string(qp.is_stress_point() ? "stress point" : "particle quadrature point") + " " +
         std::to_string(q) +
         (qp.is_stress_point() ? "" : " (particle " + std::to_string(qp.particle) + ")") +
         " at X = " + format_point(qp.X);
}

template std::vector<ReferenceStencil<1>>
build_reference_stencils(const ParticleModel<1>&, double, WeightKind, GradientKind, double);
template std::vector<ReferenceStencil<2>>
build_reference_stencils(const ParticleModel<2>&, double, WeightKind, GradientKind, double);
template std::vector<ReferenceStencil<3>>
build_reference_stencils(const ParticleModel<3>&, double, WeightKind, GradientKind, double);
template std::string describe_quadrature_point(const ParticleModel<1>&, std::size_t);
template std::string describe_quadrature_point(const ParticleModel<2>&, std::size_t);
template std::string describe_quadrature_point(const ParticleModel<3>&, std::size_t);

} // namespace mfstab
