// The internal force of the stress-point meshfree method (paper eq. 6-8), written once for the
// dynamics solver and for the stability analysis, which linearises exactly this code.
//
// For each quadrature point q (a particle for nodal integration, eq. 7, or a particle or stress
// point, eq. 8) with reference volume V_q and displacements u_J = x_J - X_J:
//
//   Lagrangian kernel: kernel, neighbours and gradients g_J = grad_X w_J(X_q) fixed in the
//   reference frame (eq. 15, in displacement form):
//       F_q = I + sum_J (u_J - u_q) (x) g_J,        P_q = dpsi/dF (F_q),
//       f_J += V_q P_q g_J                                    (eq. 8; first Piola-Kirchhoff, N)
//
//   Eulerian kernel: kernel and neighbours in the current frame at x_q, gamma_J = grad_x w_J(x_q):
//       F_q^-1 = I - sum_J (u_J - u_q) (x) gamma_J,  sigma_q = P_q F_q^T / J_q,  v_q = J_q V_q,
//       f_J += v_q sigma_q gamma_J = V_q P_q F_q^T gamma_J     (Cauchy stress, current volume)
//
// u_q is the point's own displacement: that of its particle, or for a stress point the motion of
// eq. (2), x_s = sum_J w_J(X_s) x_J with reference Shepard functions (both kernels).
//
// Which F a point carries. With corrected gradients sum_J d_J (x) g_J = I, and the displacement
// form equals the position form F_q = sum_J x_J (x) g_J: under x = F X every point carries F.
// With uncorrected gradients (shepard, sph) the lattice moment M_q = sum_J (X_J - X_q) (x) g_J is
// not I, and a lattice stretched by F gives the Lagrangian points
//       F_q = I + (F - I) M_q                (M_q = c_q I on the symmetric lattices: c_q != 1),
// the total-Lagrangian SPH measure: F = I is stress-free for every option, whatever M_q. The
// Eulerian points carry F_q^-1 = I - (I - F^-1) m_q, m_q the current-frame moment. The price,
// as in the codes that use it: where M_q != I the measure is not objective, a rigid rotation Q of
// a lattice at F gives F_q = I + (Q F - I) M_q != Q F_q (the position form sum_J x_J (x) g_J is
// objective but stressed at rest). The analysis follows the code: rotated states of uncorrected
// kernels are analysed as such.
//
// SPH gradients (Lagrangian kernel only): sum_J g_J = G_q need not vanish. The code uses
// g^_J = g_J - phi_J G_q (phi_J = w_J(X_s) for a stress point, delta_JI for a particle), which
// sums to zero, in both F_q and f_J, so that f is the gradient of sum_q V_q psi(F_q) and momentum
// is conserved; at a particle this is the symmetric TLSPH force sum_J V_I V_J (P_I + P_J) grad W.
// The Eulerian kernel with SPH gradients is refused: it would need current particle volumes
// (summation density or a continuity equation), which this method does not carry.
//
// Stress points follow the particles by eq. (2) for both kernels. The Eulerian support radius is
// R0 = ratio * h in the current frame, either fixed or scaled by det(F_box)^(1/dim), F_box the
// deformation of the periodic cell.
//
// Forces in N per m^(3-dim) (Pa m^(dim-1)): in 2D, N per metre of thickness.
//
// Every function of a quadrature point is templated on the scalar type, so that the analysis can
// push automatic-differentiation numbers through the same lines that the solver runs with doubles:
// assemble() (the solver) and contribution<S>() (the analysis) call the same per-point functions
// (F_q and P_q, then the forces, from the same stencil arrays); assemble() only orders the work
// (threads, the points' forces added in point order). Its one fast path of its own, the assembled
// constant stabilisation matrix K_s (f_s = K_s u; precondition: no periodic images), is proven
// equal to the point-wise term that contribution<S>() differentiates, with every other option
// combination, by tests/core/test_force_paths.cpp. The pairwise hourglass penalties
// (pair_penalty.hpp) are point-wise in both paths.
//
// Files: this header (the interface); reference_stencil.hpp (the stencils, built once);
// lagrangian_point.hpp and eulerian_point.hpp (one quadrature point of each kernel);
// internal_force.cpp (construction); internal_force_assembly.cpp (assemble(), the solver's loop).
#pragma once

#include "mfstab/history_material.hpp"
#include "mfstab/kernel.hpp"
#include "mfstab/material.hpp"
#include "mfstab/neighbour_search.hpp"
#include "mfstab/pair_penalty.hpp"
#include "mfstab/particle_model.hpp"
#include "mfstab/reference_stencil.hpp"
#include "mfstab/stabilisation.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace mfstab {

enum class KernelFrame { lagrangian, eulerian };
enum class EulerianSupport { fixed, scaled };
constexpr std::array<EnumName<KernelFrame>, 2> names_of(KernelFrame) {
  return {{{KernelFrame::lagrangian, "lagrangian"}, {KernelFrame::eulerian, "eulerian"}}};
}
constexpr std::array<EnumName<EulerianSupport>, 2> names_of(EulerianSupport) {
  return {{{EulerianSupport::fixed, "fixed"}, {EulerianSupport::scaled, "scaled"}}};
}

struct KernelSettings {
  KernelFrame frame = KernelFrame::lagrangian;
  WeightKind weight = WeightKind::quartic;
  double support_ratio = 2.0; // R0 / h
  GradientKind gradient = GradientKind::corrected;
  EulerianSupport eulerian_support = EulerianSupport::fixed;
  /// alpha of the non-affine stabilisation (stabilisation.hpp; Lagrangian kernel with corrected
  /// gradients only), 0 = off.
  double stabilisation = 0.0;
  /// Pairwise hourglass penalty (pair_penalty.hpp: nodal, Lagrangian, corrected only); off.
  PairPenaltySettings pair_penalty;
  /// Throws InvalidInput naming the offending value and the allowed range.
  void validate() const;
};

/// The Eulerian support radius in the current frame in units of h: the support ratio R0/h, times
/// det(F_box)^(1/dim) when the support is scaled (fixed: the ratio itself).
template <int dim>
double current_support_ratio(const KernelSettings& settings, const Mat<dim>& cell_deformation) {
  double ratio = settings.support_ratio;
  if (settings.eulerian_support == EulerianSupport::scaled)
    ratio *= std::pow(cell_deformation.determinant(), 1.0 / dim);
  return ratio;
}

/// The current state: particle positions and the deformation of the periodic cell.
template <int dim>
struct Configuration {
  std::vector<Vec<dim>> x;                          // current positions (m)
  Mat<dim> cell_deformation = Mat<dim>::Identity(); // current cell = F_box * reference cell
};

/// x_I = F X_I for every particle, and F_box = F.
template <int dim>
Configuration<dim> homogeneous_configuration(const ParticleModel<dim>& model, const Mat<dim>& F);

/// What one quadrature point contributes: its deformation, stress and the forces on its particles.
template <int dim, class S>
struct QuadratureContribution {
  Mat<dim, S> F;                  // deformation gradient at the point
  Mat<dim, S> P;                  // first Piola-Kirchhoff stress (in-plane block), Pa
  std::vector<int> particle;      // particles receiving force
  std::vector<Vec<dim, S>> force; // force on each of them (added to f_int)
};

/// Per-quadrature-point buffers for a parallel assembly, owned by the caller and reused.
template <int dim>
struct AssemblyWorkspace {
  std::vector<QuadratureContribution<dim, double>> contributions; // Eulerian kernel
  std::vector<Mat<dim>> F, P; // Lagrangian kernel: F_q, P_q between the two phases
};

template <int dim>
class InternalForce {
public:
  /// Precomputes the reference stencils; throws InvalidInput / DegenerateDiscretisation.
  InternalForce(ParticleModel<dim> model, KernelSettings settings, Material material);
  /// With a history-dependent material (history_material.hpp): P_q = stress_update(F_q, h_q), the
  /// point's history in and out of assemble(); `material` is then its elastic equivalent (what
  /// the time-step estimate and wave speeds read).
  InternalForce(ParticleModel<dim> model, KernelSettings settings, Material material,
                std::shared_ptr<const HistoryMaterial> history);

  const ParticleModel<dim>& model() const { return model_; }
  const KernelSettings& settings() const { return settings_; }
  const Material& material() const { return material_; }
  /// The history-dependent material, or null for a hyperelastic one.
  const HistoryMaterial* history_material() const { return history_.get(); }
  /// Numbers of history per quadrature point (0 for a hyperelastic material).
  int history_size() const { return history_ ? history_->history_size() : 0; }
  /// The virgin history of every quadrature point (empty for a hyperelastic material).
  std::vector<double> initial_history() const;
  const ReferenceStencil<dim>& stencil(std::size_t q) const { return stencil_[q]; }
  /// A particle within this distance of a mirror plane lies on it (m; 1e-6 h).
  double plane_tolerance() const { return plane_tolerance_; }
  /// Reference support radius R0 = ratio * h (m).
  double support_radius() const { return settings_.support_ratio * model_.spacing; }
  /// Eulerian support radius in the current frame for this cell deformation (m).
  double current_support_radius(const Mat<dim>& cell_deformation) const;
  /// The non-affine stabilisation (inactive for settings().stabilisation = 0).
  const NonAffineStabilisation<dim>& stabilisation() const { return stabilisation_; }
  const PairPenalty<dim>& pair_penalty() const { return pair_penalty_; }
  /// Its energy W_s at configuration c (J m^(dim-3); 0 when off), point by point (positions
  /// relative to each stencil, so no cancellation between large displacements).
  double stabilisation_energy(const Configuration<dim>& c) const;
  /// Its forces alone, f_K = dW_s/dx_K (part of assemble()'s f_int; zero when off), point by
  /// point (stabilisation.hpp's point(), whatever the model: the check of the assembled K_s).
  std::vector<Vec<dim>> stabilisation_force(const Configuration<dim>& c) const;

  /// Neighbour search over the current positions (needed by the Eulerian kernel only).
  NeighbourSearch<dim> current_search(const Configuration<dim>& c) const;

  /// Current position of quadrature point q for positions `pos(J)` (eq. 2 for stress points).
  template <class S, class Positions>
  Vec<dim, S> quadrature_position(std::size_t q, const Positions& pos,
                                  const Mat<dim>& cell_now) const;

  /// The contribution of quadrature point q. `pos(J)` returns the current position of particle J as
  /// a Vec<dim, S>; `cfg` holds the same positions as doubles (for neighbour search and the cell);
  /// `search` is current_search(cfg) for the Eulerian kernel (ignored for the Lagrangian one).
  /// With a history material, h_in is the point's committed history and h_out receives its
  /// updated history (both needed, doubles only).
  template <class S, class Positions>
  QuadratureContribution<dim, S>
  contribution(std::size_t q, const Positions& pos, const Configuration<dim>& cfg,
               const NeighbourSearch<dim>* search, const double* h_in = nullptr,
               double* h_out = nullptr) const {
    QuadratureContribution<dim, S> out;
    contribution<S>(q, pos, cfg, search, out, h_in, h_out);
    return out;
  }
  /// The same, into `out`, reusing its storage (no allocation on the solver's hot path).
  template <class S, class Positions>
  void contribution(std::size_t q, const Positions& pos, const Configuration<dim>& cfg,
                    const NeighbourSearch<dim>* search, QuadratureContribution<dim, S>& out,
                    const double* h_in = nullptr, double* h_out = nullptr) const;

  /// All internal forces f_int (eq. 8), one per particle.
  std::vector<Vec<dim>> assemble(const Configuration<dim>& c) const;
  /// The same into `f` (resized); with F_q / P_q non-null also the deformation gradient and first
  /// Piola-Kirchhoff stress at every quadrature point. With a workspace and threads > 1 the
  /// quadrature points are evaluated in parallel (OpenMP) and then added in their serial order, so
  /// the forces are bit-identical for any thread count. With a history material, history_in
  /// (committed, history_size() per point) is read and history_out (resized) written.
  void assemble(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                std::vector<Mat<dim>>* F_q = nullptr, std::vector<Mat<dim>>* P_q = nullptr,
                AssemblyWorkspace<dim>* workspace = nullptr, int threads = 1,
                const std::vector<double>* history_in = nullptr,
                std::vector<double>* history_out = nullptr) const;

private:
  ParticleModel<dim> model_;
  KernelSettings settings_;
  Material material_;
  std::shared_ptr<const HistoryMaterial> history_;
  std::vector<ReferenceStencil<dim>> stencil_;
  NonAffineStabilisation<dim> stabilisation_;
  PairPenalty<dim> pair_penalty_;
  bool periodic_ = false;        // any periodic direction (else every neighbour image is zero)
  double plane_tolerance_ = 0.0; // a particle within this of a mirror plane lies on it (m)
  // The stencils' particles and gradients once more, end to end in point order (point q holds
  // entries flat_start_[q] to flat_start_[q + 1]): every Lagrangian point streams them.
  std::vector<std::size_t> flat_start_;
  std::vector<int> flat_particle_;
  std::vector<Vec<dim>> flat_grad_;
  // with mirror planes, per entry: its mirror mask (the image R_m x_J; 0 = the particle itself)
  std::vector<unsigned char> flat_mirror_;

  std::string describe(std::size_t q) const { return describe_quadrature_point(model_, q); }
  void flatten_stencils(); // flat_* from stencil_
  /// plane_tolerance_ for the model's mirror planes; InvalidInput for a model on both sides of a
  /// plane, or with periodic directions or cracks.
  void check_mirror_planes();
  void build_pair_penalty(const std::vector<double>& volumes); // InvalidInput at a stress point
  /// InvalidInput unless c holds one position per particle.
  void require_positions(const Configuration<dim>& c) const;
  /// W_s at c point by point; sink(q, k, f_k) receives the force on point q's k-th neighbour.
  template <class Sink>
  double stabilisation_pass(const Configuration<dim>& c, const Sink& sink) const;

  // The solver's loops (internal_force_assembly.cpp): f += every point's forces in point order,
  // on `threads` threads; h_in / h_out the history of point 0 (history_size() per point) or null.
  void assemble_lagrangian(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                           std::vector<Mat<dim>>& F_q, std::vector<Mat<dim>>& P_q, int threads,
                           const double* h_in, double* h_out) const;
  void assemble_eulerian(const Configuration<dim>& c, std::vector<Vec<dim>>& f,
                         std::vector<Mat<dim>>* F_q, std::vector<Mat<dim>>* P_q,
                         AssemblyWorkspace<dim>* workspace, int threads, const double* h_in,
                         double* h_out) const;

  // One point of the Lagrangian kernel (lagrangian_point.hpp).
  template <class S, class Positions>
  void lagrangian_contribution(std::size_t q, const Positions& pos, const Configuration<dim>& cfg,
                               QuadratureContribution<dim, S>& out, const double* h_in,
                               double* h_out) const;
  /// F_q (eq. 15, det F > 0 checked) and P_q of point q (the stress half of the contribution).
  template <class S, class Positions>
  void lagrangian_stress(std::size_t q, const Positions& pos, const std::vector<Vec<dim>>& x,
                         const Mat<dim>& cell_now, Mat<dim, S>& F, Mat<dim, S>& P,
                         const double* h_in, double* h_out) const;
  /// eq. 15, Lagrangian kernel: F_q of point q for positions pos(J) (x: the same as doubles).
  template <class S, class Positions>
  Mat<dim, S> lagrangian_deformation_gradient(std::size_t q, const Positions& pos,
                                              const std::vector<Vec<dim>>& x,
                                              const Mat<dim>& cell_now) const;
  /// eq. 8 for point q with G = V_q P_q: sink(j, J, f_j) for its stencil entry j on particle J,
  /// f_j = G g_j as it acts on J (S_m G g_j for a mirror image).
  template <class S, class Sink>
  void lagrangian_forces(std::size_t q, const Mat<dim, S>& G, const Sink& sink) const;
  /// The stabilisation of Lagrangian point q at F_q (stabilisation.hpp): its forces through
  /// sink(k, f_k) for stencil entry k (on the entry, before any mirror sign), its energy returned.
  template <class S, class Positions, class Sink>
  S stabilise(std::size_t q, const Positions& pos, const std::vector<Vec<dim>>& x,
              const Mat<dim>& cell_now, const Mat<dim, S>& F, const Sink& sink) const;
  /// The pair penalty of point q at F_q (pair_penalty.hpp), its forces as stabilise()'s.
  template <class S, class Positions, class Sink>
  void penalise_pairs(std::size_t q, const Positions& pos, const std::vector<Vec<dim>>& x,
                      const Mat<dim>& cell_now, const Mat<dim, S>& F, const Sink& sink) const;
  /// The current position of entry j of point q's stencil minus the fixed point c (m): its
  /// particle's position at its periodic image, or reflected to its mirror image.
  template <class S, class Positions>
  Vec<dim, S> entry_offset(std::size_t q, std::size_t j, const Positions& pos,
                           const Mat<dim>& cell_now, const Vec<dim>& c) const;
  /// The position of entry k as doubles (the fixed point of the sums).
  Vec<dim> entry_point(const ReferenceStencil<dim>& st, std::size_t k,
                       const std::vector<Vec<dim>>& x, const Mat<dim>& cell_now) const;
  /// A force on entry k as it acts on its particle: S_m f for a mirror image, else f.
  template <class S>
  static Vec<dim, S> to_particle(const ReferenceStencil<dim>& st, std::size_t k,
                                 const Vec<dim, S>& f) {
    if (!st.any_mirror || st.mirror[k] == 0) return f;
    return MirrorPlanes<dim>::reflect_vector(f, st.mirror[k]);
  }

  // One point of the Eulerian kernel (eulerian_point.hpp).
  template <class S, class Positions>
  void eulerian_contribution(std::size_t q, const Positions& pos, const Configuration<dim>& cfg,
                             const NeighbourSearch<dim>& search,
                             QuadratureContribution<dim, S>& out, const double* h_in,
                             double* h_out) const;
  /// eq. 15 in the current frame, Eulerian kernel: F_q^-1 from the current neighbours nb (images
  /// img, mirror masks mir, offsets d_J = x_J - x_q) and their gradients gamma_J.
  template <class S>
  Mat<dim, S> eulerian_inverse_deformation_gradient(
      std::size_t q, const std::vector<int>& nb, const std::vector<Eigen::Matrix<int, dim, 1>>& img,
      const std::vector<unsigned char>& mir, const std::vector<Vec<dim, S>>& offsets,
      const std::vector<Vec<dim, S>>& gamma) const;
  // Both kernels.
  /// P (3D) at F: the hyperelastic material, or the history material's stress update.
  template <class S>
  Mat<3, S> point_stress(const Mat<3, S>& F3, const double* h_in, double* h_out) const;
  /// eq. 8 for one quadrature point: f_j = G g_j for its n gradients grad(j) (Lagrangian
  /// G = V_q P_q, Eulerian G = V_q P_q F_q^T), each handed to sink(j, f_j).
  template <class S, class Gradients, class Sink>
  static void quadrature_forces(const Mat<dim, S>& G, std::size_t n, const Gradients& grad,
                                const Sink& sink);
};

// ---- the templated parts of both kernels ----

template <int dim>
template <class S, class Positions>
Vec<dim, S> InternalForce<dim>::quadrature_position(std::size_t q, const Positions& pos,
                                                    const Mat<dim>& cell_now) const {
  const QuadraturePoint<dim>& qp = model_.quadrature[q];
  if (!qp.is_stress_point()) return pos(qp.particle);
  // x_s = X_s + sum_J w_J(X_s) (x_J + cell image - X_J - reference image)   (eq. 2, displacement
  // form)
  const ReferenceStencil<dim>& st = stencil_[q];
  Vec<dim, S> x = qp.X.template cast<S>();
  const Mat<dim> cell_ref = model_.box.cell;
  for (std::size_t k = 0; k < st.particle.size(); ++k) {
    const int J = st.particle[k];
    if (st.any_mirror && st.mirror[k] != 0) { // x^m - X^m = S_m (x_J - X_J)
      const Vec<dim, S> u = Vec<dim, S>(pos(J)) - model_.X[J].template cast<S>();
      x += MirrorPlanes<dim>::reflect_vector(u, st.mirror[k]) * S(st.w[k]);
      continue;
    }
    const Vec<dim> shift =
        (cell_now - cell_ref) * st.image[k].template cast<double>() - model_.X[J];
    x += (pos(J) + shift.template cast<S>()) * S(st.w[k]);
  }
  return x;
}

template <int dim>
template <class S, class Positions>
void InternalForce<dim>::contribution(std::size_t q, const Positions& pos,
                                      const Configuration<dim>& cfg,
                                      const NeighbourSearch<dim>* search,
                                      QuadratureContribution<dim, S>& out, const double* h_in,
                                      double* h_out) const {
  if (settings_.frame == KernelFrame::lagrangian) {
    lagrangian_contribution<S>(q, pos, cfg, out, h_in, h_out);
  } else {
    if (search == nullptr)
      throw InvalidInput("the Eulerian kernel needs the current neighbour search (current_search)");
    eulerian_contribution<S>(q, pos, cfg, *search, out, h_in, h_out);
  }
}

template <int dim>
template <class S>
Mat<3, S> InternalForce<dim>::point_stress(const Mat<3, S>& F3, const double* h_in,
                                           double* h_out) const {
  if (!history_) return first_piola(material_, F3);
  if constexpr (std::is_same_v<S, double>) {
    if (h_in == nullptr || h_out == nullptr)
      throw InvalidInput("material '" + history_->name() +
                         "' has history: the quadrature points' history must be passed");
    return history_->stress_update(F3, h_in, h_out);
  } else {
    throw InvalidInput("material '" + history_->name() +
                       "' has history and is not differentiated: the stability analysis takes "
                       "the hyperelastic materials");
  }
}

template <int dim>
template <class S, class Gradients, class Sink>
void InternalForce<dim>::quadrature_forces(const Mat<dim, S>& G, std::size_t n,
                                           const Gradients& grad, const Sink& sink) {
  // eq. 8 for one quadrature point: f_j = G g_j, N per m^(3-dim)
  for (std::size_t j = 0; j < n; ++j)
    sink(j, Vec<dim, S>(G * grad(j).template cast<S>()));
}

extern template class InternalForce<1>;
extern template class InternalForce<2>;
extern template class InternalForce<3>;

} // namespace mfstab

#include "mfstab/eulerian_point.hpp"
#include "mfstab/lagrangian_point.hpp"
