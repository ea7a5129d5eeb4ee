// One frame of an audit: its quadrature points' states clustered and analysed by a StateAuditor
// of the run's dimension (taking F embedded in 3D), counted by verdict and reference volume, with
// one AuditSample per cluster; and the JSON records of a frame's statistics and of one point.
#pragma once

#include "mfstab/j2_state_auditor.hpp"
#include "mfstab/state_auditor.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfstab {

/// The states of one frame of an audit, grouped by cluster: for the picture and the in-run audit.
struct AuditSample {
  double time = 0.0; // s
  long frame = 0;
  Mat3 F = Mat3::Identity();      // the cluster centre (embedded in 3D; J2: its representative's)
  std::optional<J2State> history; // J2: the representative's committed history
  AuditedState state;
  long points = 0;            // points of the frame in the cluster
  double volume_fraction = 0; // their share of the frame's reference volume
};

namespace detail {

/// A StateAuditor (or, for a J2 run, a J2StateAuditor) of the run's dimension, taking F embedded in
/// 3D.
class AnyAuditor {
public:
  virtual ~AnyAuditor() = default;
  /// Clusters of F (embedded 3x3) with each point's history (a J2 run; empty otherwise); the
  /// states and centres (J2: the representatives' F) by cluster.
  virtual std::vector<int> audit(const std::vector<Mat3>& F,
                                 const std::vector<J2State>& history) = 0;
  /// A J2 run's cluster representatives (empty for an elastic run).
  virtual std::vector<J2AuditedPoint> j2_points() const { return {}; }
  /// A J2 cluster's representative history.
  virtual std::optional<J2State> history(int) const { return std::nullopt; }
  virtual const AuditedState& state(int c) const = 0;
  virtual Mat3 centre(int c) const = 0;
  virtual int clusters() const = 0;
  virtual long analysed() const = 0;
  virtual long from_cache() const = 0;
  virtual double seconds() const = 0;
  virtual bool load_cache(const std::string& path) = 0;
  virtual void save_cache(const std::string& path) const = 0;
};

/// Throws InvalidInput for a dimension outside 1 to 3 (2, 3 with j2). With j2 the points' own J2
/// states (J2StateAuditor), else the material m at every point.
std::shared_ptr<AnyAuditor> make_auditor(int dim, const DiscretisationSpec& spec, const Material& m,
                                         const AuditOptions& o,
                                         const std::optional<J2Plasticity>& j2 = std::nullopt);

/// Per-frame statistics of one audited frame.
struct FrameStats {
  long count[4] = {0, 0, 0, 0};
  double volume[4] = {0, 0, 0, 0};
  long method_only_unstable = 0, method_only_neutral = 0, material_unstable = 0;
  long soft_modes = 0, plastic_loading = 0; // AuditedState::soft_mode; J2 points loading
  long plastic_method_only = 0, plastic_soft_modes = 0; // among the plastically loading points
  double max_growth = 0.0;
};

/// One frame through the auditor: per-point clusters, statistics, and one sample per cluster.
struct FrameAudit {
  std::vector<int> cluster;
  FrameStats stats;
  std::vector<AuditSample> samples;
  double total_volume = 0.0;
};

FrameAudit audit_frame(AnyAuditor& auditor, const std::vector<Mat3>& F,
                       const std::vector<J2State>& history, const std::vector<double>& volume,
                       long frame, double t, double min_softness);

/// A frame's statistics as audit.json records them (counts and volume fractions by verdict,
/// method-only and material instabilities, the largest growth and its e-foldings per step dt).
nlohmann::json stats_json(const FrameStats& st, double total_volume, long frame, double t,
                          long points, double dt);

/// One point of a frame (its cluster's state) as audit.json records it, at position x.
nlohmann::json where_json(const AuditSample& s, long point, const Eigen::Vector3d& x, int dim,
                          double dt);

} // namespace detail

} // namespace mfstab
