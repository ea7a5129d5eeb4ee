#include "mfstab/audit.hpp"

#include "mfstab/audit_keys.hpp"
#include "mfstab/audit_report.hpp"
#include "mfstab/run.hpp"
#include "mfstab/stability_map.hpp"

namespace mfstab {

RunAudit preflight(Scene& scene, const SceneKinds& kinds, const AuditOptions& options) {
  options.validate();
  const AuditKeys keys = read_audit_keys(scene);
  const SceneStates st = scene_initial_states(scene, kinds);
  RunAudit out;
  out.dim = st.dim;
  out.spec = st.spec;
  out.material = st.material;
  auto auditor = detail::make_auditor(st.dim, st.spec, st.material, options);
  detail::FrameAudit initial =
      detail::audit_frame(*auditor, st.F, {}, st.volume, -1, 0.0, options.min_softness);
  for (AuditSample& a : initial.samples)
    out.samples.push_back(a);
  // the declared range: principal stretches in the lattice axes, or a list of F
  std::vector<Mat3> declared;
  if (!keys.lambda1.empty() || !keys.lambda2.empty() || !keys.lambda3.empty()) {
    const GridRange r1 =
        GridRange::parse(keys.lambda1.empty() ? "1:1:1" : keys.lambda1, "audit.lambda1");
    const GridRange r2 =
        GridRange::parse(keys.lambda2.empty() ? "1:1:1" : keys.lambda2, "audit.lambda2");
    const GridRange r3 =
        GridRange::parse(keys.lambda3.empty() ? "1:1:1" : keys.lambda3, "audit.lambda3");
    if (st.dim < 2 && r2.n * r3.n > 1)
      throw InvalidInput("audit.lambda2 / lambda3: a 1D scene has one stretch (audit.lambda1)");
    if (st.dim < 3 && r3.n > 1)
      throw InvalidInput("audit.lambda3 = '" + keys.lambda3 + "': a 2D scene is plane strain");
    if (double(r1.n) * r2.n * r3.n > 1e6)
      throw InvalidInput("audit.lambda1 x lambda2 x lambda3: " + num(double(r1.n) * r2.n * r3.n) +
                         " states, allowed up to 1e6");
    for (int c = 0; c < r3.n; ++c)
      for (int b = 0; b < r2.n; ++b)
        for (int a = 0; a < r1.n; ++a) {
          Mat3 F = Mat3::Identity();
          F(0, 0) = r1.value(a);
          if (st.dim > 1) F(1, 1) = r2.value(b);
          if (st.dim > 2) F(2, 2) = r3.value(c);
          declared.push_back(F);
        }
  }
  for (std::size_t i = 0; i < keys.states.size(); ++i) {
    const auto& row = keys.states[i];
    if (row.size() != std::size_t(st.dim * st.dim))
      throw InvalidInput("audit.states[" + std::to_string(i) + "] has " +
                         std::to_string(row.size()) + " entries, expected " +
                         std::to_string(st.dim * st.dim) + " (row-major F of a " +
                         std::to_string(st.dim) + "D scene)");
    Mat3 F = Mat3::Identity();
    for (int a = 0; a < st.dim; ++a)
      for (int b = 0; b < st.dim; ++b)
        F(a, b) = row[a * st.dim + b];
    declared.push_back(F);
  }
  detail::FrameAudit range;
  if (!declared.empty()) {
    range = detail::audit_frame(*auditor, declared, {}, std::vector<double>(declared.size(), 1.0),
                                -2, 0.0, options.min_softness);
    for (AuditSample& a : range.samples)
      out.samples.push_back(a);
  }
  nlohmann::json& r = out.report;
  r["discretisation"] = discretisation_json(st.spec, st.material);
  r["initial"] =
      detail::stats_json(initial.stats, initial.total_volume, -1, 0.0, long(st.F.size()), 0.0);
  if (!declared.empty())
    r["declared_range"] =
        detail::stats_json(range.stats, range.total_volume, -2, 0.0, long(declared.size()), 0.0);
  r["clusters"] = {{"tolerance_on_F", options.tolerance},
                   {"distinct_states", auditor->clusters()},
                   {"analysed", auditor->analysed()}};
  r["timing"] = {{"analysis_s", auditor->seconds()}};
  return out;
}

} // namespace mfstab
