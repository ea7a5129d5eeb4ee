// The stability audit: clustering (points within the tolerance share one analysed state, equal to
// the analysis of the centre), the cache (a second audit analyses nothing and agrees), method-only
// against material instabilities, and on a small plate pull: the audit of the failing run (Eulerian
// kernel under tension, a compressible material) flags points before the run faults, the in-run
// audit flags the same first frame, and the same run with the Lagrangian kernel stays stable.
#include "mfstab/audit.hpp"
#include "mfstab/in_run_audit.hpp"
#include "mfstab/twin_check.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

using namespace mfstab;

namespace {

DiscretisationSpec triangles(KernelFrame frame) {
  DiscretisationSpec s;
  s.arrangement = Arrangement::triangles;
  s.kernel.frame = frame;
  return s;
}

Mat<2> stretch(double l1, double l2, double shear = 0.0) {
  Mat<2> F;
  F << l1, shear, 0.0, l2;
  return F;
}

const char* plate_scene = R"([scene]
kind = "plate"
dimension = 2
[discretisation]
kernel = "KERNEL"
arrangement = "triangles"
[material]
name = "neo-hookean"
mu = 1.0
lame_lambda = 0.2
density = 1000.0
[plate]
cells1 = 20
cells2 = 10
pull_velocity = 0.5
ramp_time = 2.0e-4
velocity_noise = 1.0e-6
[run]
end_time = 4.0e-3
output_every = 40
EVERY)";

RunResult run_plate(const std::string& kernel, const std::string& dir, bool in_run_audit) {
  std::string text = std::regex_replace(plate_scene, std::regex("KERNEL"), kernel);
  text = std::regex_replace(text, std::regex("EVERY"), in_run_audit ? "[audit]\nevery = 1\n" : "");
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.output_dir = dir;
  return run_scene_with_audit(Scene::from_string(text, "<plate>"), o, checked_solver_kinds());
}

} // namespace

TEST_CASE("Audit: points within the tolerance share the analysis of their centre", "[audit]") {
  const DiscretisationSpec spec = triangles(KernelFrame::eulerian);
  const Material m = NeoHookean{1e6, 0.2e6};
  AuditOptions o;
  o.tolerance = 1e-3;
  StateAuditor<2> auditor(spec, m, o);
  const std::vector<Mat<2>> F{stretch(1.0501, 0.9999), stretch(1.0499, 1.0002, 0.0003),
                              stretch(1.0, 1.0), stretch(1.3, 0.9, 0.05)};
  const std::vector<int> c = auditor.audit(F);
  CHECK(c[0] == c[1]); // both round to diag(1.05, 1)
  CHECK(c[0] != c[2]);
  CHECK(auditor.clusters() == 3);
  CHECK(auditor.analysed() == 3);
  CHECK((auditor.centre(c[0]) - stretch(1.05, 1.0)).norm() < 1e-12);
  // each cluster's verdict is the analysis of its centre, by an independent analyser
  const StateAnalyser<2> direct(spec, m, o.stability);
  for (int k : {c[0], c[2], c[3]}) {
    const StateResult<2> r = direct.analyse(auditor.centre(k));
    CHECK(auditor.state(k).verdict == r.verdict);
    CHECK(auditor.state(k).growth_rate == Approx(r.growth_rate).margin(1e-9));
    CHECK(auditor.state(k).material == exact_state<2>(m, spec.density, auditor.centre(k)).verdict);
  }
  // the Eulerian kernel in tension: unstable where the material is stable
  CHECK(auditor.state(c[0]).verdict == Verdict::unstable);
  CHECK(auditor.state(c[0]).method_only_unstable());
  CHECK(fails(auditor.state(c[0]), FailOn::unstable));
  CHECK_FALSE(fails(auditor.state(c[2]), FailOn::neutral)); // F = I is stable
  // a second batch re-uses the clusters
  auditor.audit({stretch(1.0502, 1.0001)});
  CHECK(auditor.analysed() == 3);
  CHECK_THROWS_AS(auditor.audit({stretch(-1.0, 1.0)}), InvalidInput);
}

TEST_CASE("Audit: a material instability is not the method's", "[audit]") {
  // the paper's material loses strong ellipticity under large equibiaxial tension (Figure 1's
  // exact domain); the discretisation is unstable there too, but that is not method-only
  const DiscretisationSpec spec = triangles(KernelFrame::lagrangian);
  const Material m = PaperHyperelastic{};
  StateAuditor<2> auditor(spec, m, {});
  int found = 0;
  for (double l = 1.0; l <= 3.0 && !found; l += 0.1) {
    const std::vector<int> c = auditor.audit({stretch(l, l)});
    const AuditedState& s = auditor.state(c[0]);
    if (!in_stable_domain(s.material)) {
      ++found;
      CHECK(s.verdict == Verdict::unstable);
      CHECK_FALSE(s.method_only_unstable());
      CHECK_FALSE(fails(s, FailOn::neutral));
    }
  }
  CHECK(found == 1);
}

TEST_CASE("Audit: the cache returns what was analysed; another key is ignored", "[audit]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mfstab_test_audit_cache.bin").string();
  const DiscretisationSpec spec = triangles(KernelFrame::eulerian);
  const Material m = PaperHyperelastic{};
  const std::vector<Mat<2>> F{stretch(1.1, 1.0), stretch(0.95, 1.02, 0.01), stretch(1.0, 1.0)};
  StateAuditor<2> first(spec, m, {});
  const std::vector<int> c1 = first.audit(F);
  first.save_cache(path);
  StateAuditor<2> second(spec, m, {});
  REQUIRE(second.load_cache(path));
  const std::vector<int> c2 = second.audit(F);
  CHECK(second.analysed() == 0);
  CHECK(second.from_cache() == 3);
  for (std::size_t p = 0; p < F.size(); ++p) {
    CHECK(second.state(c2[p]).verdict == first.state(c1[p]).verdict);
    CHECK(second.state(c2[p]).growth_rate == first.state(c1[p]).growth_rate);
  }
  AuditOptions other;
  other.tolerance = 2e-3;
  StateAuditor<2> third(spec, m, other);
  CHECK_FALSE(third.load_cache(path));
  // a truncated cache is refused by name; an earlier version's JSON cache is ignored
  first.save_cache(path);
  const std::string bytes = test::slurp(path);
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 9);
  CHECK_THROWS_WITH(second.load_cache(path), Catch::Contains(path) && Catch::Contains("truncated"));
  std::ofstream(path) << "not a cache";
  CHECK_THROWS_AS(second.load_cache(path), InvalidInput);
  std::ofstream(path) << "{\"key\": 3}";
  CHECK_FALSE(second.load_cache(path));
  std::filesystem::remove(path);
}

TEST_CASE("Audit of a plate pull: the failing run is flagged before it faults", "[audit]") {
  const std::string base = (std::filesystem::temp_directory_path() / "mfstab_test_audit").string();
  const RunResult bad = run_plate("eulerian", base + "/eulerian", true);
  REQUIRE(bad.status == RunResult::Status::fault); // the Eulerian plate blows up
  const double t_fault = bad.summary["final_time_s"].get<double>();
  const RunAudit a = audit_run(base + "/eulerian", checked_solver_kinds(), AuditOptions{});
  const auto& first = a.report["first_method_only_instability"];
  REQUIRE_FALSE(first.is_null());
  const double t_flag = first["time_s"].get<double>();
  CHECK(t_flag < 0.5 * t_fault);
  CHECK(first["material_verdict"] == "stable");
  // frame 0 (at rest) is stable everywhere
  CHECK(a.report["frames"][0]["count"]["stable"] == a.report["points_per_frame"]);
  // the in-run audit saw the same first frame
  CHECK(bad.summary["audit"]["first_method_only_instability"]["frame"] == first["frame"]);
  // a second audit comes from the cache and agrees
  const RunAudit again = audit_run(base + "/eulerian", checked_solver_kinds(), AuditOptions{});
  CHECK(again.report["clusters"]["analysed"] == 0);
  CHECK(again.report["first_method_only_instability"] == first);
  CHECK(std::filesystem::exists(base + "/eulerian/audit_000001.vtu"));
  CHECK(a.failed(FailOn::unstable));

  const RunResult good = run_plate("lagrangian", base + "/lagrangian", false);
  REQUIRE(good.status == RunResult::Status::finished);
  const RunAudit b = audit_run(base + "/lagrangian", checked_solver_kinds(), AuditOptions{});
  CHECK(b.report["first_left_stable_domain"].is_null());
  CHECK_FALSE(b.failed(FailOn::unstable));
  std::filesystem::remove_all(base);
}
