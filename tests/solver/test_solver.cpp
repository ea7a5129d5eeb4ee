// The dynamics solver against the dispersion analysis (the twin checks), the integrator's order,
// energy balance, time-step limit, faults, and interruption with bit-identical resumption.
#include "mfstab/leapfrog.hpp"
#include "mfstab/twin_check.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mfstab;

namespace {

using test::slurp;
using test::temp_dir;

Scene patch(const std::string& kernel, double l1, double l2, const std::string& extra = "") {
  return Scene::from_string("[scene]\nkind = \"periodic_patch\"\ndimension = 2\n"
                            "[discretisation]\nkernel = \"" +
                                kernel + "\"\n" + extra + "[state]\nlambda1 = " +
                                std::to_string(l1) + "\nlambda2 = " + std::to_string(l2) +
                                "\n"
                                "[run]\nvtk = false\noutput_every = 100\n",
                            "patch");
}

// A 1D neo-Hookean bar carrying a pulse, no VTK output; `extra` adds or overrides keys.
Scene bar(int cells, const std::string& extra) {
  return Scene::from_string(
      "[scene]\nkind = \"bar\"\ndimension = 1\n[material]\nname = \"neo-hookean\"\n"
      "[bar]\ncells = " +
          std::to_string(cells) + "\n[run]\nvtk = false\n" + extra,
      "bar");
}

RunResult run(Scene s, const std::string& name, std::vector<std::string> sets = {}) {
  for (const auto& a : sets)
    s.set(a);
  RunOptions o;
  o.output_dir = temp_dir(name);
  o.resume = false;
  return run_scene_with_twin_check(std::move(s), o);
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
  const RunResult r =
      run_scene_with_twin_check(patch("lagrangian", 1.2, 0.9, "arrangement = \"triangles\"\n"), o);
  const double power = r.summary["time_step"]["omega_max_power_iteration_rad_s"];
  const double disp = r.summary["time_step"]["omega_max_dispersion_rad_s"];
  INFO("power iteration " << power << " rad/s, dispersion " << disp << " rad/s");
  CHECK(power == Approx(disp).epsilon(0.01));
}

namespace {
// x'' = -omega^2 x: the leapfrog's phase error after a fixed time is O(dt^2).
struct Oscillator : SecondOrderSystem {
  double omega2 = 4.0;
  int size() const override { return 1; }
  void acceleration(double, const Eigen::VectorXd& x, Eigen::VectorXd& a) override {
    a = -omega2 * x;
  }
  void constrain_velocity(double, Eigen::VectorXd&) override {}
};
double oscillator_error(double dt) {
  Oscillator o;
  Leapfrog lf(dt);
  LeapfrogState s;
  s.x = Eigen::VectorXd::Constant(1, 1.0);
  s.v = Eigen::VectorXd::Zero(1);
  lf.start(o, s);
  const long n = std::lround(3.0 / dt);
  for (long i = 0; i < n; ++i)
    lf.advance(o, s);
  return std::abs(s.x(0) - std::cos(2.0 * s.t));
}
} // namespace

TEST_CASE("the leapfrog integrator is second order") {
  const double e1 = oscillator_error(0.01), e2 = oscillator_error(0.005),
               e3 = oscillator_error(0.0025);
  INFO("errors " << e1 << ", " << e2 << ", " << e3);
  CHECK(std::log2(e1 / e2) == Approx(2.0).margin(0.05));
  CHECK(std::log2(e2 / e3) == Approx(2.0).margin(0.05));
  CHECK_THROWS_WITH(Leapfrog(-1.0), Catch::Contains("dt = -1"));
}

TEST_CASE("energy balance holds to the integrator's order on a stable elastic bar") {
  auto go = [](double safety) {
    return run(bar(200, "output_every = 5\nend_time = 1.5e-3\n"), "bar_energy",
               {"pulse.width=6", "run.dt_safety=" + std::to_string(safety)});
  };
  const RunResult a = go(0.4), b = go(0.2), c = go(0.1);
  const double ea = a.summary["energy"]["relative_balance_error"],
               eb = b.summary["energy"]["relative_balance_error"],
               ec = c.summary["energy"]["relative_balance_error"];
  INFO("relative energy errors " << ea << ", " << eb << ", " << ec);
  CHECK(ea < 1e-2);
  CHECK(std::log2(ea / eb) == Approx(2.0).margin(0.3));
  CHECK(std::log2(eb / ec) == Approx(2.0).margin(0.3));
}

TEST_CASE(
    "a pulse travels at the continuum wave speed, with second-order convergence in its width") {
  auto go = [](double width) {
    return run(bar(500, "output_every = 50\nend_time = 3e-3\n"), "bar_speed",
               {"pulse.centre=0.15", "pulse.width=" + std::to_string(width)});
  };
  const RunResult a = go(8.0), b = go(16.0);
  const double ea = a.summary["relative_error"], eb = b.summary["relative_error"];
  INFO("speed errors: width 8 h " << ea << ", width 16 h " << eb << " (measured "
                                  << b.summary["measured_wave_speed_m_per_s"] << " m/s, continuum "
                                  << b.summary["continuum_wave_speed_m_per_s"] << " m/s)");
  CHECK(a.summary["fit_samples"].get<int>() > 10);
  CHECK(eb < 0.005);
  CHECK(std::log2(ea / eb) == Approx(2.0).margin(0.4));
}

TEST_CASE("a time step above the critical one is refused unless forced") {
  RunOptions o;
  o.dry_run = true;
  Scene s = patch("lagrangian", 1.2, 0.9);
  s.set("run.dt=1e-4");
  CHECK_THROWS_WITH(run_scene_with_twin_check(s, o),
                    Catch::Contains("exceeds the critical step") && Catch::Contains("force_dt"));
  s.set("run.force_dt=true");
  CHECK(run_scene_with_twin_check(s, o).status == RunResult::Status::dry_run);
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
  const RunResult a = run_scene_with_twin_check(scene(), whole);
  REQUIRE(a.status == RunResult::Status::finished);

  std::atomic<bool> stop{false};
  RunOptions part;
  part.output_dir = temp_dir("parts");
  part.stop = &stop;
  part.progress = [&](double f) {
    if (f > 0.4) stop = true;
  };
  const RunResult b1 = run_scene_with_twin_check(scene(), part);
  REQUIRE(b1.status == RunResult::Status::interrupted);
  CHECK(std::filesystem::exists(part.output_dir + "/checkpoint.bin"));
  stop = false;
  part.progress = nullptr;
  const RunResult b2 = run_scene_with_twin_check(scene(), part);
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

TEST_CASE("scene errors name the key and what is allowed") {
  Scene s = patch("lagrangian", 1.2, 0.9);
  s.set("run.periodz=3");
  RunOptions o;
  o.dry_run = true;
  CHECK_THROWS_WITH(run_scene_with_twin_check(s, o),
                    Catch::Contains("unknown key(s) run.periodz") &&
                        Catch::Contains("run.periods"));
  CHECK_THROWS_WITH(s.set("lambda1=2"), Catch::Contains("section.key"));
  CHECK_THROWS_WITH(Scene::from_string("[scene\nkind = 1"), Catch::Contains("<scene>:1"));
  Scene t = patch("lagrangian", -1.0, 0.9);
  CHECK_THROWS_WITH(run_scene_with_twin_check(t, o),
                    Catch::Contains("state.lambda1 = -1: must be positive"));
  Scene u = patch("quadratic", 1.0, 1.0);
  CHECK_THROWS_WITH(run_scene_with_twin_check(u, o),
                    Catch::Contains("allowed are lagrangian, eulerian"));
}

TEST_CASE("solver results are bit-identical for any thread count") {
  auto go = [](int threads) {
    Scene s = patch("eulerian", 1.1, 1.0);
    s.set("run.threads=" + std::to_string(threads));
    s.set("patch.cells=12");
    return run(std::move(s), "threads" + std::to_string(threads));
  };
  const RunResult a = go(1), b = go(2);
  CHECK(slurp(a.summary["output_dir"].get<std::string>() + "/time_series.csv") ==
        slurp(b.summary["output_dir"].get<std::string>() + "/time_series.csv"));
  CHECK(a.summary["measured"] == b.summary["measured"]);
  CHECK(a.summary["threads"] == 1); // run.threads reaches the force assembly
  CHECK(b.summary["threads"] == 2);
}
