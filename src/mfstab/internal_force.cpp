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
  pair_penalty.validate();
  if (pair_penalty.active() &&
      (frame != KernelFrame::lagrangian || gradient != GradientKind::corrected))
    throw InvalidInput("pair penalty " + to_string(pair_penalty.kind) + " with the " +
                       to_string(frame) + " kernel and " + to_string(gradient) +
                       " gradients: offered for the Lagrangian kernel with corrected gradients "
                       "only (F_i X_ij reproduces affine fields only there)");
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

template <int dim>
InternalForce<dim>::InternalForce(ParticleModel<dim> model, KernelSettings settings,
                                  Material material)
    : model_(std::move(model)), settings_(settings), material_(std::move(material)) {
  settings_.validate();
  if (!(model_.spacing > 0.0))
    throw InvalidInput("particle spacing h = " + num(model_.spacing) + " m: must be > 0");
  if (model_.X.empty()) throw InvalidInput("particle model has no particles");
  periodic_ = model_.box.any_periodic();
  if (!model_.cracks.empty() && (dim != 2 || settings_.frame != KernelFrame::lagrangian))
    throw InvalidInput(
        "cracks (visibility or diffraction rule) are supported for the 2D Lagrangian kernel only");
  if (model_.crack_rule == CrackRule::diffraction &&
      !(model_.diffraction_exponent >= 1.0 && model_.diffraction_exponent <= 10.0))
    throw InvalidInput("diffraction exponent lambda = " + num(model_.diffraction_exponent) +
                       ": allowed [1, 10]");
  check_mirror_planes();
  stencil_ = build_reference_stencils<dim>(model_, settings_.support_ratio, settings_.weight,
                                           settings_.gradient, plane_tolerance_);
  flatten_stencils();
  std::vector<double> volumes;
  for (const QuadraturePoint<dim>& qp : model_.quadrature)
    volumes.push_back(qp.volume);
  // G scales the term; not computed without it (a Cauchy-Born material's G is a lattice sum)
  const double G = settings_.stabilisation > 0.0 ? shear_modulus(material_) : 0.0;
  stabilisation_ =
      NonAffineStabilisation<dim>(settings_.stabilisation, G, support_radius(), volumes, stencil_);
  if (settings_.pair_penalty.active()) build_pair_penalty(volumes);
  // The solver's fast path, for models without periodic images: f_s = K_s u with u = x - X and
  // the constant K_s of stabilisation.hpp (the term is quadratic; an image's u would differ from
  // its particle's by (F_box - I) cell n). contribution<S>() keeps the point-wise term.
  if (stabilisation_.active() && !periodic_)
    stabilisation_.assemble_matrix(stencil_, model_.X.size());
}

template <int dim>
void InternalForce<dim>::build_pair_penalty(const std::vector<double>& volumes) {
  // pair_penalty.hpp: a pair term between particles, each a quadrature point (nodal integration)
  std::vector<int> particle;
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q) {
    if (model_.quadrature[q].is_stress_point())
      throw InvalidInput("pair penalty " + to_string(settings_.pair_penalty.kind) + " at " +
                         describe(q) +
                         ": offered with nodal integration only (a pair term between particles "
                         "that each carry F, as TLSPH); use --integration nodal");
    particle.push_back(model_.quadrature[q].particle);
  }
  const double G = shear_modulus(material_), lambda = lame_lambda(material_);
  const double E = G * (3.0 * lambda + 2.0 * G) / (lambda + G); // Young's modulus, Pa
  pair_penalty_ = PairPenalty<dim>(settings_.pair_penalty, E, G, settings_.weight, support_radius(),
                                   volumes, particle, model_.mass_volume, stencil_);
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

template Configuration<1> homogeneous_configuration(const ParticleModel<1>&, const Mat<1>&);
template Configuration<2> homogeneous_configuration(const ParticleModel<2>&, const Mat<2>&);
template Configuration<3> homogeneous_configuration(const ParticleModel<3>&, const Mat<3>&);
template class InternalForce<1>;
template class InternalForce<2>;
template class InternalForce<3>;

} // namespace mfstab
