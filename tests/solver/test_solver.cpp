// The dynamics solver on its own kinds (solver_scene_kinds.hpp): the integrator's order, energy
// balance, the pulse's speed, the time-step limit, scene errors and thread counts. The runs checked
// against the dispersion analysis (twin checks, faults, resumption): tests/diagnostics.
#include "mfstab/leapfrog.hpp"
#include "mfstab/run.hpp"
#include "mfstab/solver_scene_kinds.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

namespace {

using test::patch;
using test::slurp;
using test::temp_dir;

// A 1D neo-Hookean bar carrying a pulse, no VTK output; `extra` adds or overrides keys.
Scene bar(int cells, const std::string& extra) {
  return Scene::from_string(
      "[scene]\nkind = \"bar\"\ndimension = 1\n[material]\nname = \"neo-hookean\"\n"
      "[bar]\ncells = " +
          std::to_string(cells) + "\n[run]\nvtk = false\n" + extra,
      "bar");
}

// The scene run into a fresh folder named `name`, with the overrides `sets`.
RunResult run(Scene s, const std::string& name, std::vector<std::string> sets = {}) {
  return test::run_fresh(std::move(s), name, sets, solver_scene_kinds());
}

} // namespace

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
  CHECK_THROWS_WITH(run_scene(s, o, solver_scene_kinds()),
                    Catch::Contains("exceeds the critical step") && Catch::Contains("force_dt"));
  s.set("run.force_dt=true");
  CHECK(run_scene(s, o, solver_scene_kinds()).status == RunResult::Status::dry_run);
}

TEST_CASE("scene errors name the key and what is allowed") {
  Scene s = patch("lagrangian", 1.2, 0.9);
  s.set("run.periodz=3");
  RunOptions o;
  o.dry_run = true;
  CHECK_THROWS_WITH(run_scene(s, o, solver_scene_kinds()),
                    Catch::Contains("unknown key(s) run.periodz") &&
                        Catch::Contains("run.periods"));
  CHECK_THROWS_WITH(s.set("lambda1=2"), Catch::Contains("section.key"));
  CHECK_THROWS_WITH(Scene::from_string("[scene\nkind = 1"), Catch::Contains("<scene>:1"));
  Scene t = patch("lagrangian", -1.0, 0.9);
  CHECK_THROWS_WITH(run_scene(t, o, solver_scene_kinds()),
                    Catch::Contains("state.lambda1 = -1: must be positive"));
  Scene u = patch("quadratic", 1.0, 1.0);
  CHECK_THROWS_WITH(run_scene(u, o, solver_scene_kinds()),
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
