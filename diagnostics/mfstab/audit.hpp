// The stability audit: the run's own states through the run's own discretisation.
//
// Every quadrature point of a run carries its deformation gradient F_q in every output frame. The
// audit analyses the homogeneous state F_q of each point with the discretisation the run used
// (kernel, gradient, quadrature, arrangement, weight, support, material): the plane-wave verdict
// over the whole Brillouin zone of the run's lattice (stability.hpp), and the material's own
// verdict (loss of strong ellipticity, exact_state). A point is a method-only instability when the
// discretisation is unstable there while the material is not: the failure the user can fix by
// choosing another discretisation.
//
// Clustering: the entries of F are rounded to multiples of `tolerance` and every point of a cluster
// takes the verdict of the cluster's centre (the rounded F), so each distinct state is analysed
// once, the result does not depend on the order of the points, and the centre is a cache key: a
// point's F differs from its centre by at most tolerance/2 in each entry. A cache on disk keyed by
// (discretisation, material, analysis options, tolerance) and the centre makes a repeated audit
// cost nothing.
//
// The local state is that of an infinite lattice of the run's arrangement at F_q: near a boundary,
// a crack or a strong gradient it is a model of the point, not the point itself (as in the paper's
// own analysis). A mesh scene is analysed on the lattice of its arrangement.
//
//   StateAuditor<2> auditor(spec, material, {});
//   std::vector<int> c = auditor.audit(F);        // cluster of each point
//   bool bad = auditor.state(c[0]).method_only_unstable();
#pragma once

#include "mfstab/scene.hpp"
#include "mfstab/stability.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <map>
#include <memory>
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
  /// Throws InvalidInput naming the value: tolerance in [1e-8, 0.1], threads >= 0.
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
  /// Unstable discretisation where the material is stable or neutral.
  bool method_only_unstable() const {
    return verdict == Verdict::unstable && in_stable_domain(material);
  }
  /// A zero-energy mode of the discretisation where the material is stable.
  bool method_only_neutral() const {
    return verdict == Verdict::neutral && material == Verdict::stable;
  }
};

/// The integer codes of verdicts in the audit's VTU fields: 0 stable, 1 neutral, 2 unstable,
/// 3 degenerate.
int verdict_code(Verdict v);

/// What `--fail-on` gates on: method-only instabilities (unstable), and also method-only zero
/// modes (neutral).
enum class FailOn { never, unstable, neutral };
FailOn fail_on_from_string(const std::string& name);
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

namespace detail {
class AnyAuditor; // a StateAuditor of the run's dimension, taking F embedded in 3D
}

/// The states of one frame of an audit, grouped by cluster: for the picture and the in-run audit.
struct AuditSample {
  double time = 0.0; // s
  long frame = 0;
  Mat3 F = Mat3::Identity(); // the cluster centre (embedded in 3D)
  AuditedState state;
  long points = 0;            // points of the frame in the cluster
  double volume_fraction = 0; // their share of the frame's reference volume
};

/// What audit_run returns: audit.json's contents and the samples.
struct RunAudit {
  nlohmann::json report;
  std::vector<AuditSample> samples;
  int dim = 2;
  DiscretisationSpec spec;
  Material material;
  bool failed(FailOn f) const; // some point of some frame fails the gate
  FailOn gate = FailOn::never;
};

/// Audits the run in `folder` (finished, faulted or interrupted): reads summary.json, rebuilds the
/// discretisation from the scene values it records, checks that the scene file (with the recorded
/// overrides) still gives those values, reads every frame carrying F (stress_points.pvd with
/// stress-point integration, particles.pvd with nodal integration), and writes into `folder`:
/// audit_NNNNNN.vtu + audit.pvd (per-point verdict, growth_rate, e_foldings_per_step,
/// critical_k, material_verdict, method_only, the legend in field data), audit.json and
/// audit_states.csv (one row per frame and cluster). All files appear together or none. Throws
/// InvalidInput naming the file and the value for a folder that is not a run, a changed or
/// missing scene, frames of different point counts, or det F <= 0.
RunAudit audit_run(const std::string& folder, const AuditOptions& options);

/// The preflight: the initial state of every quadrature point of a scene, and the states the
/// scene's [audit] section declares (lambda1, lambda2 [, lambda3] as lo:hi:n ranges of the
/// principal stretches in the lattice axes; or states = [[F11, F12, ...], ...], row-major, dim x
/// dim each). Reads the [audit] keys from `scene` (so that the run accepts them). Returns one
/// sample per distinct state (frame -1: initial, -2: declared) and the report.
RunAudit preflight(Scene& scene, const AuditOptions& options);

/// The in-run audit of `[audit] every = N` (N >= 1, 0: off): a frame hook for RunOptions that
/// audits every N-th output frame and records the first method-only instability; `finish` adds
/// "audit" to the summary. Reads the key from `scene`.
class InRunAudit {
public:
  InRunAudit(Scene& scene, const AuditOptions& options,
             std::function<void(const std::string&)> log);
  bool active() const { return every_ > 0; }
  void frame(long frame, double t, const std::vector<Mat3>& F, const std::vector<double>& volume);
  void finish(nlohmann::json& summary) const;

private:
  long every_ = 0;
  int dim_ = 2;
  std::function<void(const std::string&)> log_;
  std::shared_ptr<detail::AnyAuditor> auditor_;
  nlohmann::json first_, frames_ = nlohmann::json::array();
  double seconds_ = 0.0;
  long method_only_frames_ = 0;
};

} // namespace mfstab
