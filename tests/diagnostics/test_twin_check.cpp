// The dynamics solver against the dispersion analysis on a periodic patch (the twin check,
// twin_check.hpp): the measured growth rate against the predicted one, stable and neutral states
// bounded, the analysis' largest frequency against the power iteration's, a growing instability
// stopped at its last good state, and interruption with bit-identical resumption.
#include "mfstab/run.hpp"
#include "mfstab/twin_check.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>

using namespace mfstab;

namespace {

using test::patch;
using test::slurp;
using test::temp_dir;

// The scene run into a fresh folder named `name`, with the overrides `sets`.
RunResult run(Scene s, const std::string& name, std::vector<std::string> sets = {}) {
  return test::run_fresh(std::move(s), name, sets, checked_solver_kinds());
}

double periods_run(const RunResult& r) {
  const double omega = 2.0 / r.summary["time_step"]["dt_critical_s"].get<double>();
  return r.summary["final_time_s"].get<double>() * omega / (2 * M_PI);
}

} // namespace

TEST_CASE(
    "twin check: measured growth rate equals the predicted Im(omega) within 5 %, both kernels") {
  struct Case {
    std::string kernel;
    double l1, l2;
  };
  for (const Case& c :
       {Case{"lagrangian", 2.2, 1.4}, Case{"eulerian", 1.1, 1.0}, Case{"eulerian", 1.0, 0.97}}) {
    const RunResult r = run(patch(c.kernel, c.l1, c.l2), "twin_" + c.kernel);
    const auto& s = r.summary;
    INFO(c.kernel << " (" << c.l1 << ", " << c.l2 << "): predicted "
                  << s["prediction"]["growth_rate_per_s"] << " 1/s, measured "
                  << s["measured"]["growth_rate_per_s"] << " 1/s over "
                  << s["measured"]["fit_samples"] << " samples");
    REQUIRE(r.status == RunResult::Status::finished);
    CHECK(s["prediction"]["verdict"] == "unstable");
    CHECK(s["measured"]["behaviour"] == "grew");
    CHECK(s["measured"]["relative_error_growth_rate"].get<double>() < 0.05);
    CHECK(s["twin_check"] == "agree");
  }
}

TEST_CASE(
    "twin check: a stable state stays bounded for 100 periods of its fastest mode, both kernels") {
  // Lagrangian: the triangulated arrangement has no zero-energy mode; Eulerian: a compressed state
  // the dispersion analysis calls stable.
  const RunResult a = run(patch("lagrangian", 1.2, 0.9, "arrangement = \"triangles\"\n"),
                          "stable_lag", {"perturbation.kind=noise"});
  const RunResult b = run(patch("eulerian", 0.8, 0.8), "stable_eul", {"perturbation.kind=noise"});
  for (const RunResult* r : {&a, &b}) {
    const auto& s = r->summary;
    INFO("peak / initial perturbation " << s["measured"]["peak_over_initial"] << " over "
                                        << periods_run(*r) << " periods");
    CHECK(s["prediction"]["verdict"] == "stable");
    CHECK(periods_run(*r) >= 100.0);
    CHECK(s["measured"]["behaviour"] == "bounded");
    CHECK(s["measured"]["peak_over_initial"].get<double>() < 10.0);
    CHECK(s["twin_check"] == "agree");
  }
  CHECK(a.summary["energy"]["relative_balance_error"].get<double>() < 1e-6); // conservative kernel
}

TEST_CASE("twin check: a neutral (zero-energy) mode does not grow, both kernels") {
  // nodal integration on the square lattice: the zero-energy mode is seeded (the softest mode)
  const RunResult a =
      run(patch("lagrangian", 1.2, 1.0, "integration = \"nodal\"\n"), "neutral_lag");
  const RunResult b = run(patch("eulerian", 1.0, 1.0, "integration = \"nodal\"\n"), "neutral_eul");
  for (const RunResult* r : {&a, &b}) {
    const auto& s = r->summary;
    INFO("seeded omega^2 " << s["prediction"]["seeded_omega2_rad2_s2"] << ", peak / initial "
                           << s["measured"]["peak_over_initial"]);
    CHECK(s["prediction"]["verdict"] == "neutral");
    CHECK(std::abs(s["prediction"]["seeded_omega2_rad2_s2"][0].get<double>()) < 1e-3);
    CHECK(s["measured"]["peak_over_initial"].get<double>() < 1.5);
    CHECK(s["measured"]["growth_rate_per_s"].get<double>() == 0.0);
  }
}

TEST_CASE("power iteration finds the largest frequency the dispersion analysis predicts") {
  RunOptions o;
  o.dry_run = true;
  const RunResult r = run_scene(patch("lagrangian", 1.2, 0.9, "arrangement = \"triangles\"\n"), o,
                                checked_solver_kinds());
  const double power = r.summary["time_step"]["omega_max_power_iteration_rad_s"];
  const double disp = r.summary["time_step"]["omega_max_dispersion_rad_s"];
  INFO("power iteration " << power << " rad/s, dispersion " << disp << " rad/s");
  CHECK(power == Approx(disp).epsilon(0.01));
}

TEST_CASE("a growing instability stops with the failing point, step and time, after the last good "
          "state") {
  const RunResult r = run(
      patch("lagrangian", 2.2, 1.4), "fault",
      {"run.stop_amplitude=1e9", "run.end_time=0.01", "run.vtk=true", "run.output_every=100000"});
  INFO(r.message);
  CHECK(r.status == RunResult::Status::fault);
  CHECK_THAT(r.message, Catch::Contains("fault at step") && Catch::Contains("t = ") &&
                            (Catch::Contains("det F") || Catch::Contains("non-finite") ||
                             Catch::Contains("moment")));
  const std::string dir = r.summary["output_dir"];
  CHECK(std::filesystem::exists(dir + "/summary.json"));
  CHECK(std::filesystem::exists(dir + "/particles_000001.vtu")); // the last good state
}

TEST_CASE("an interrupted run resumes to bit-identical results") {
  auto scene = [] {
    Scene s = patch("lagrangian", 1.2, 0.9, "arrangement = \"triangles\"\n");
    s.set("perturbation.kind=noise");
    s.set("run.vtk=true");
    s.set("run.output_every=40");
    s.set("run.checkpoint_every=100");
    s.set("run.periods=30");
    return s;
  };
  RunOptions whole;
  whole.output_dir = temp_dir("whole");
  const RunResult a = run_scene(scene(), whole, checked_solver_kinds());
  REQUIRE(a.status == RunResult::Status::finished);

  std::atomic<bool> stop{false};
  RunOptions part;
  part.output_dir = temp_dir("parts");
  part.stop = &stop;
  part.progress = [&](double f) {
    if (f > 0.4) stop = true;
  };
  const RunResult b1 = run_scene(scene(), part, checked_solver_kinds());
  REQUIRE(b1.status == RunResult::Status::interrupted);
  CHECK(std::filesystem::exists(part.output_dir + "/checkpoint.bin"));
  stop = false;
  part.progress = nullptr;
  const RunResult b2 = run_scene(scene(), part, checked_solver_kinds());
  REQUIRE(b2.status == RunResult::Status::finished);
  CHECK_FALSE(std::filesystem::exists(part.output_dir + "/checkpoint.bin"));
  CHECK(slurp(whole.output_dir + "/time_series.csv") ==
        slurp(part.output_dir + "/time_series.csv"));
  CHECK(slurp(whole.output_dir + "/particles.pvd") == slurp(part.output_dir + "/particles.pvd"));
  const long last = a.summary["steps"].get<long>() / 40;
  char name[64];
  std::snprintf(name, sizeof name, "/particles_%06ld.vtu", last);
  CHECK(slurp(whole.output_dir + name) == slurp(part.output_dir + name));
  CHECK(a.summary["measured"] == b2.summary["measured"]);
  CHECK(a.summary["energy"] == b2.summary["energy"]);
}
