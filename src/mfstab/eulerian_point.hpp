// One quadrature point of the Eulerian kernel (internal_force.hpp; included from there): the
// kernel in the current frame at x_q (eq. 2 for a stress point) over its current neighbours and
// their mirror images, F_q^-1 (eq. 15 in the current frame), the stress and its forces with the
// Cauchy stress on the current volume (eq. 8). Templated on the scalar: the solver's assemble()
// calls contribution<double>() itself, the analysis contribution<AD>().
#pragma once

#include "mfstab/internal_force.hpp"

namespace mfstab {

template <int dim>
template <class S, class Positions>
void InternalForce<dim>::eulerian_contribution(std::size_t q, const Positions& pos,
                                               const Configuration<dim>& cfg,
                                               const NeighbourSearch<dim>& search,
                                               QuadratureContribution<dim, S>& out,
                                               const double* h_in, double* h_out) const {
  const Mat<dim>& Fbox = cfg.cell_deformation;
  const Mat<dim> cell_now = Fbox * model_.box.cell;
  const Vec<dim, S> xq = quadrature_position<S>(q, pos, cell_now);
  Vec<dim> xq_value;
  for (int a = 0; a < dim; ++a)
    xq_value(a) = value_of(xq(a));
  std::vector<int> nb;
  std::vector<Eigen::Matrix<int, dim, 1>> img;
  std::vector<unsigned char> mir; // mirror images in the current support (mirror_planes.hpp)
  const MirrorPlanes<dim>& planes = model_.mirrors;
  planes.for_each_neighbour(
      search, xq_value, model_.X, plane_tolerance_,
      [&](int j, const Vec<dim>&, const Eigen::Matrix<int, dim, 1>& n, unsigned m) {
        nb.push_back(j);
        img.push_back(n);
        mir.push_back(static_cast<unsigned char>(m));
      });
  std::vector<Vec<dim, S>> offsets(nb.size());
  for (std::size_t k = 0; k < nb.size(); ++k)
    offsets[k] =
        mir[k] != 0
            ? Vec<dim, S>(planes.reflect_point(Vec<dim, S>(pos(nb[k])), mir[k]) - xq)
            : Vec<dim, S>(pos(nb[k]) +
                          (cell_now * img[k].template cast<double>()).template cast<S>() - xq);
  KernelAtPoint<dim, S> kern;
  try {
    kern = evaluate_kernel<dim, S>(offsets, settings_.weight, current_support_radius(Fbox),
                                   settings_.gradient);
  } catch (const DegenerateDiscretisation& e) {
    throw DegenerateDiscretisation(std::string(e.what()) + ", at " + describe(q) +
                                   " (current x = " + format_point(xq_value) + ")");
  }
  const Mat<dim, S> Finv =
      eulerian_inverse_deformation_gradient<S>(q, nb, img, mir, offsets, kern.grad);
  if (!(value_of(Finv.determinant()) > 0.0))
    throw DegenerateDiscretisation("det F^-1 = " + num(value_of(Finv.determinant())) + " at " +
                                   describe(q) + ": must be positive");
  out.F = Finv.inverse();
  const Mat<3, S> P3 = point_stress<S>(embed_in_3d<dim, S>(out.F), h_in, h_out);
  out.P = P3.template topLeftCorner<dim, dim>();
  // eq. 8 with the Cauchy stress on the current volume: v sigma = J V (P F^T / J) = V P F^T
  const Mat<dim, S> G = (out.P * out.F.transpose()) * S(model_.quadrature[q].volume);
  out.particle = nb;
  out.force.resize(nb.size());
  quadrature_forces<S>(
      G, nb.size(), [&](std::size_t j) -> const Vec<dim, S>& { return kern.grad[j]; },
      [&](std::size_t j, const Vec<dim, S>& f) { // a mirror image's force acts on J as S_m f
        out.force[j] = mir[j] != 0 ? MirrorPlanes<dim>::reflect_vector(f, mir[j]) : f;
      });
}

template <int dim>
template <class S>
Mat<dim, S> InternalForce<dim>::eulerian_inverse_deformation_gradient(
    std::size_t q, const std::vector<int>& nb, const std::vector<Eigen::Matrix<int, dim, 1>>& img,
    const std::vector<unsigned char>& mir, const std::vector<Vec<dim, S>>& offsets,
    const std::vector<Vec<dim, S>>& gamma) const {
  // F^-1 = I - sum_J (u_J - u_q) (x) gamma_J = I + sum_J (dX_J - d_J) (x) gamma_J (eq. 15 in the
  // current frame), with dX_J = X_J + reference image - X_q and d_J = x_J - x_q; for corrected
  // gradients sum_J d_J (x) gamma_J = I, leaving F^-1 = sum_J dX_J (x) gamma_J.
  const QuadraturePoint<dim>& qp = model_.quadrature[q];
  const bool corrected = settings_.gradient == GradientKind::corrected;
  Mat<dim, S> Finv = Mat<dim, S>::Constant(S(0.0));
  if (!corrected) Finv = Mat<dim, S>::Identity();
  for (std::size_t k = 0; k < nb.size(); ++k) {
    const Vec<dim> XJ =
        mir[k] != 0 ? model_.mirrors.reflect_point(model_.X[nb[k]], mir[k])
                    : Vec<dim>(model_.X[nb[k]] + model_.box.cell * img[k].template cast<double>());
    const Vec<dim> dX = XJ - qp.X;
    if (corrected)
      Finv += dX.template cast<S>() * gamma[k].transpose();
    else
      Finv += (dX.template cast<S>() - offsets[k]) * gamma[k].transpose();
  }
  return Finv;
}

} // namespace mfstab
