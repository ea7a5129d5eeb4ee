// Verdict on one homogeneously deformed state, from the eigenvalues of D(k) over the Brillouin
// zone.
//
// Sampling: k_a = (pi/h) i/n on the reference lattice's zone (-pi/h, pi/h]^dim, corners and edges
// included; only the half k_dim >= 0 is scanned, because K is real and so D(-k) = conj D(k) has the
// same eigenvalues (and only k1 >= 0, in 3D k1, k2 >= 0, when the arrangement is mirror-symmetric in
// those axes and F is diagonal). Refinement:
// a compass search from the best sample (steps halved from the grid spacing down to 1e-2 of it) on
// the quantity that decides the verdict, whenever the sampled minimum of Re(mu)/s is below
// refine_margin or the state is unstable.
//
// Tolerances are physical: eigenvalues mu of D(k) are measured against the material's small-strain
// shear stiffness at that wave number, s(k) = mu0 V0 |k|^2 (mu0 = small-strain shear modulus), so a
// stiff compressed state is not mistaken for a soft one. With r = Re(mu)/s and i = |Im(mu)|/s:
//   unstable   some sampled or refined k has r < -zero_tolerance or i > imag_tolerance;
//              growth rate Im(omega) = sqrt((|mu| - Re mu) / (2 rho0 V0)), reported at its maximum;
//   neutral    otherwise, if min r < zero_tolerance at some k != 0 (a zero-energy mode);
//   stable     otherwise;
//   degenerate the discretisation itself breaks (singular moment matrix, empty kernel, det F <= 0).
#pragma once

#include "mfstab/dispersion.hpp"
#include "mfstab/material_stability.hpp"

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace mfstab {

enum class Verdict { stable, neutral, unstable, degenerate };
constexpr std::array<EnumName<Verdict>, 4> names_of(Verdict) {
  return {{{Verdict::stable, "stable"},
           {Verdict::neutral, "neutral"},
           {Verdict::unstable, "unstable"},
           {Verdict::degenerate, "degenerate"}}};
}

/// Whether a verdict lies inside the stable domain: no exponentially growing mode (stable or
/// neutral). This is the paper's criterion (unstable iff some omega has a negative imaginary part).
inline bool in_stable_domain(Verdict v) {
  return v == Verdict::stable || v == Verdict::neutral;
}

/// The plane-strain state of the maps: F = diag(lambda1, lambda2) (lambda3 = 1 implied).
inline Mat<2> plane_stretch(double lambda1, double lambda2) {
  Mat<2> F = Mat<2>::Zero();
  F(0, 0) = lambda1;
  F(1, 1) = lambda2;
  return F;
}

/// A general plane state: the stretch diag(lambda1, lambda2) with a simple shear gamma superposed
/// (F12 = gamma), all expressed in axes rotated by theta (radians, anticlockwise) from the lattice:
///   F = R(theta) [[lambda1, gamma], [0, lambda2]] R(theta)^T   (lambda3 = 1, plane strain).
/// theta = gamma = 0 is plane_stretch. Throws InvalidInput for non-finite values or det F <= 0.
Mat<2> plane_state(double lambda1, double lambda2, double gamma, double theta);

struct StabilityOptions {
  int k_samples = 16;           // samples per half axis of the zone (n above)
  double zero_tolerance = 1e-6; // on Re(mu)/s(k)
  double imag_tolerance = 1e-6; // on |Im(mu)|/s(k)
  bool refine = true;
  /// Refine only when the sampled minimum of Re(mu)/s lies below this margin (or the state is
  /// unstable): far from a threshold the verdict cannot change between samples.
  double refine_margin = 0.25;
  bool fast_path = true; // Lagrangian closed form and closed-form small eigenvalues
  /// Scan only k1 >= 0 when the arrangement is mirror-symmetric (X1 -> -X1) and F is diagonal:
  /// then D(-k1, k2) = R D(k1, k2) R with R = diag(-1, 1), the same eigenvalues.
  bool use_symmetry = true;
  void validate() const;
};

template <int dim>
struct StateResult {
  Verdict verdict = Verdict::stable;
  double min_omega2 = 0.0;                // min over k of Re(mu)/(rho0 V0), rad^2/s^2
  double min_normalised = 0.0;            // min over k of Re(mu)/s(k)
  double growth_rate = 0.0;               // max Im(omega) over k, 1/s (0 unless unstable)
  double max_omega = 0.0;                 // max |omega| over the sampled zone, rad/s
  Vec<dim> k_critical = Vec<dim>::Zero(); // rad/m: fastest-growing k (unstable) or minimiser of r
  ComplexVec<dim> polarisation = ComplexVec<dim>::Zero();
  std::string reason; // why degenerate
};

/// Analyses states of one discretisation; holds what does not depend on the state.
template <int dim>
class StateAnalyser {
public:
  StateAnalyser(DiscretisationSpec spec, Material material, StabilityOptions options = {});
  StateResult<dim> analyse(const Mat<dim>& F) const;
  /// The same discretisation with another material at F: many materials of one analyser (the
  /// J2 states of an audit, each its own frozen history). On the closed form with the same shear
  /// modulus (which scales the stabilisation and the normalisation) it reuses the moments; else it
  /// builds an analyser for `material` (the same result, slower).
  StateResult<dim> analyse(const Mat<dim>& F, const Material& material) const;
  /// D(k) at state F along the path: used by `mfstab point`.
  ComplexMat<dim> matrix(const Mat<dim>& F, const Vec<dim>& k) const;
  /// The sampled wave vectors (rad/m).
  const std::vector<Vec<dim>>& samples() const { return k_; }
  double mass() const { return mass_; }
  /// Whether the Lagrangian closed form (LagrangianSymbol) is used: options.fast_path and the
  /// Lagrangian kernel. Every other case takes the general path (AD of the force routine).
  bool closed_form() const;
  const DiscretisationSpec& spec() const { return spec_; }

private:
  DiscretisationSpec spec_;
  Material material_;
  StabilityOptions options_;
  double mass_, mu0_, V0_;
  std::vector<Vec<dim>> k_;
  bool mirror_ = false;              // symmetric under X_a -> -X_a for every axis a < dim - 1
  std::vector<std::size_t> quarter_; // samples with k_a >= 0 for those axes
  std::optional<LagrangianSymbol<dim>> symbol_;
  std::vector<std::vector<ComplexMat<dim>>> moment_; // B_g(k) of the symbol at the samples
  /// The general path's periodic patches by cell count, built once and shared by the threads of
  /// a map (an InternalForce is immutable once built).
  struct PatchCache {
    std::mutex mutex;
    std::map<int, std::shared_ptr<const InternalForce<dim>>> patches;
  };
  std::shared_ptr<PatchCache> patches_ = std::make_shared<PatchCache>();
  std::shared_ptr<const InternalForce<dim>> patch(const Mat<dim>& F) const;
  std::vector<StiffnessBlock<dim>> blocks(const Mat<dim>& F) const;
};

/// Material (PDE) verdict at F: stable iff min_N Q(N) > zero_tolerance * mu0. min_omega2 holds
/// min_N Q / rho0 (m^2/s^2: omega^2 per kappa^2), growth_rate sqrt(-min Q / rho0) (m/s: Im omega
/// per kappa), k_critical the unit direction N.
template <int dim>
StateResult<dim> exact_state(const Material& material, double density, const Mat<dim>& F,
                             double zero_tolerance = 1e-6);

} // namespace mfstab
