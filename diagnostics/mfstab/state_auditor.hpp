// The stability audit's analysis of states: each state F through the run's own discretisation
// (kernel, gradient, quadrature, arrangement, weight, support, material): the plane-wave verdict
// over the whole Brillouin zone of the run's lattice (stability.hpp), and the material's own
// verdict (loss of strong ellipticity, exact_state). A state is a method-only instability when the
// discretisation is unstable there while the material is not: the failure the user can fix by
// choosing another discretisation.
//
// Clustering: the entries of F are rounded to multiples of `tolerance` and every point of a cluster
// takes the verdict of the cluster's centre (the rounded F), so each distinct state is analysed
// once, the result does not depend on the order of the points, and the centre is a cache key: a
// point's F differs from its centre by at most tolerance/2 in each entry. A cache on disk keyed by
// (discretisation, material, analysis options, tolerance) and the centre makes a repeated audit
// cost nothing (audit_cache.cpp).
//
//   StateAuditor<2> auditor(spec, material, {});
//   std::vector<int> c = auditor.audit(F);        // cluster of each point
//   bool bad = auditor.state(c[0]).method_only_unstable();
#pragma once

#include "mfstab/stability.hpp"

#include <array>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace mfstab {

struct AuditOptions {
  double tolerance = 1e-3; // clustering: F entries rounded to multiples of this
  StabilityOptions stability = default_stability();
  int threads = 0;                      // analysis and file threads (0: all hardware threads)
  bool cache = true;                    // read and write the run folder's audit_cache.bin
  std::function<void(double)> progress; // fraction of the frames done
  /// A soft mode: the method's softest mode below this fraction of the material's softest wave
  /// (AuditedState::soft_mode).
  double min_softness = 1e-3;
  /// Throws InvalidInput naming the value: tolerance in [1e-8, 0.1], threads >= 0, min_softness
  /// in [0, 1].
  void validate() const;
  /// 8 samples per half axis (the maps use 16): the audit meets many states, refinement finds the
  /// extreme between samples.
  static StabilityOptions default_stability() {
    StabilityOptions o;
    o.k_samples = 8;
    return o;
  }
};

/// One audited state (a cluster centre): the method's verdict and the material's.
struct AuditedState {
  Verdict verdict = Verdict::stable;
  Verdict material = Verdict::stable;
  double growth_rate = 0.0;       // Im(omega) of the discretisation, 1/s
  double min_normalised = 0.0;    // min Re(mu)/(mu0 V0 |k|^2)
  Vec3 k_critical = Vec3::Zero(); // rad/m (components beyond the dimension are 0)
  std::string reason;             // why degenerate
  /// The material's softest wave, min_N N.Q(N).N / mu0 (the acoustic tensor of the tangent; mu0
  /// the elastic shear modulus): the long-wave limit of min_normalised.
  double material_min_normalised = 0.0;
  int plastic = -1; // J2: 1 plastic loading, 0 inside the yield surface; -1 not J2
  Verdict unloading = Verdict::stable; // J2: the elastic-unloading verdict at the same state
  /// Unstable discretisation where the material is stable or neutral.
  bool method_only_unstable() const {
    return verdict == Verdict::unstable && in_stable_domain(material);
  }
  /// A zero-energy mode of the discretisation where the material is stable.
  bool method_only_neutral() const {
    return verdict == Verdict::neutral && material == Verdict::stable;
  }
  /// A spurious soft mode: the method stable or neutral where the material is stable, and its
  /// softest mode below min_softness times the material's softest wave,
  /// min_normalised < min_softness material_min_normalised (relative, because in plastic flow the
  /// material itself is soft: its min Q / mu0 is about H / (3 G) there).
  bool soft_mode(double min_softness) const {
    return in_stable_domain(verdict) && material == Verdict::stable &&
           min_normalised < min_softness * material_min_normalised;
  }
};

/// The integer codes of verdicts in the audit's VTU fields: 0 stable, 1 neutral, 2 unstable,
/// 3 degenerate.
int verdict_code(Verdict v);

/// What `--fail-on` gates on: method-only instabilities (unstable), and also method-only zero
/// modes (neutral).
enum class FailOn { never, unstable, neutral };
constexpr std::array<EnumName<FailOn>, 3> names_of(FailOn) {
  return {{{FailOn::never, "never"}, {FailOn::unstable, "unstable"}, {FailOn::neutral, "neutral"}}};
}
bool fails(const AuditedState& s, FailOn f);
/// The exit code of a gated failure (documented in the README): 4.
constexpr int audit_failure_exit_code = 4;

/// Clusters and analyses states of one discretisation (dim 1, 2 or 3); a disk cache keyed by the
/// discretisation and the cluster centre.
template <int dim>
class StateAuditor {
public:
  StateAuditor(const DiscretisationSpec& spec, const Material& material, AuditOptions options);
  /// The cluster of each F (an index for state()), analysing the clusters not met before. Throws
  /// InvalidInput naming the index of a non-finite F or one with det F <= 0.
  std::vector<int> audit(const std::vector<Mat<dim>>& F);
  const AuditedState& state(int cluster) const { return states_[cluster]; }
  /// The cluster's centre: F rounded to multiples of the tolerance.
  const Mat<dim>& centre(int cluster) const { return centres_[cluster]; }
  int clusters() const { return static_cast<int>(states_.size()); }
  long analysed() const { return analysed_; }     // states analysed by this auditor
  long from_cache() const { return from_cache_; } // clusters taken from the cache
  double analysis_seconds() const { return seconds_; }
  /// Identifies (discretisation, material, analysis options, tolerance).
  const std::string& key() const { return key_; }
  /// Reads a cache written by save_cache; one of another key is ignored (returns false). Throws
  /// InvalidInput naming the file when it is malformed.
  bool load_cache(const std::string& path);
  /// Writes every analysed state with the key, atomically.
  void save_cache(const std::string& path) const;

private:
  StateAnalyser<dim> analyser_;
  Material material_;
  double density_;
  AuditOptions options_;
  std::string key_;
  using Key = std::array<long, dim * dim>; // F rounded to multiples of the tolerance
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0;
      for (const long e : k) // boost's hash_combine
        h ^= std::hash<long>()(e) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      return h;
    }
  };
  std::unordered_map<Key, int, KeyHash> index_; // -> cluster, in order of first appearance
  std::map<Key, AuditedState> cached_;
  std::vector<Mat<dim>> centres_;
  std::vector<AuditedState> states_;
  long analysed_ = 0, from_cache_ = 0;
  double seconds_ = 0.0;
  AuditedState analyse(const Mat<dim>& F) const;
};

} // namespace mfstab
