// One frame of an audit: its quadrature points' states clustered and analysed by a StateAuditor
// of the run's dimension (taking F embedded in 3D), counted by verdict and reference volume, with
// one AuditSample per cluster; and the JSON records of a frame's statistics and of one point.
#pragma once

#include "mfstab/state_auditor.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mfstab {

/// The states of one frame of an audit, grouped by cluster: for the picture and the in-run audit.
struct AuditSample {
  double time = 0.0; // s
  long frame = 0;
  Mat3 F = Mat3::Identity(); // the cluster centre (embedded in 3D)
  AuditedState state;
  long points = 0;            // points of the frame in the cluster
  double volume_fraction = 0; // their share of the frame's reference volume
};

namespace detail {

/// A StateAuditor of the run's dimension, taking F embedded in 3D.
class AnyAuditor {
public:
  virtual ~AnyAuditor() = default;
  /// Clusters of F (embedded 3x3); the states and centres by cluster.
  virtual std::vector<int> audit(const std::vector<Mat3>& F) = 0;
  virtual const AuditedState& state(int c) const = 0;
  virtual Mat3 centre(int c) const = 0;
  virtual int clusters() const = 0;
  virtual long analysed() const = 0;
  virtual long from_cache() const = 0;
  virtual double seconds() const = 0;
  virtual bool load_cache(const std::string& path) = 0;
  virtual void save_cache(const std::string& path) const = 0;
};

/// Throws InvalidInput for a dimension outside 1 to 3.
std::shared_ptr<AnyAuditor> make_auditor(int dim, const DiscretisationSpec& spec, const Material& m,
                                         const AuditOptions& o);

/// Per-frame statistics of one audited frame.
struct FrameStats {
  long count[4] = {0, 0, 0, 0};
  double volume[4] = {0, 0, 0, 0};
  long method_only_unstable = 0, method_only_neutral = 0, material_unstable = 0;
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
                       const std::vector<double>& volume, long frame, double t);

/// A frame's statistics as audit.json records them (counts and volume fractions by verdict,
/// method-only and material instabilities, the largest growth and its e-foldings per step dt).
nlohmann::json stats_json(const FrameStats& st, double total_volume, long frame, double t,
                          long points, double dt);

/// One point of a frame (its cluster's state) as audit.json records it, at position x.
nlohmann::json where_json(const AuditSample& s, long point, const Eigen::Vector3d& x, int dim,
                          double dt);

} // namespace detail

} // namespace mfstab
