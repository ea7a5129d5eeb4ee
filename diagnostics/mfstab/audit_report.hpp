// Writing an audit's files (audit_run): one picture per frame, audit_NNNNNN.vtu (per point: its
// cluster's verdict, growth rate, e-foldings per step, critical k, the material's verdict and
// method_only; the legend in field data), the series audit.pvd, audit_states.csv (one row per
// frame and cluster) and audit.json; all of them written into a partial folder beside the run's
// files and moved in together, or not at all (PartialFolder).
#pragma once

#include "mfstab/audit_frames.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mfstab {

/// The audit's picture of one frame: the points' cluster states (dt: the run's time step, s).
void write_audit_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                     const detail::AnyAuditor& auditor, const std::vector<int>& cluster, double dt);

/// audit_states.csv: time, frame, principal stretches (lambda1 the one along X1), verdicts,
/// method_only, growth rate and e-foldings per step, points, volume fraction, F (row-major, 3 x 3).
std::string states_csv(const std::vector<AuditSample>& samples, int dim, double dt);

/// The discretisation as audit.json records it, with the material's name.
nlohmann::json discretisation_json(const DiscretisationSpec& s, const Material& m);

/// A folder `<folder>/.audit-partial` that collects an audit's files; commit() moves them into
/// the run's folder (removing the frames of an earlier, longer audit) and removes it. Removed with
/// whatever it holds unless committed.
class PartialFolder {
public:
  explicit PartialFolder(const std::string& folder);
  ~PartialFolder();
  PartialFolder(const PartialFolder&) = delete;
  PartialFolder& operator=(const PartialFolder&) = delete;
  std::string path(const std::string& name) const { return (tmp_ / name).string(); }
  void commit();

private:
  std::filesystem::path folder_, tmp_;
  bool committed_ = false;
};

} // namespace mfstab
