// The twin check in steady J2 plastic flow (plastic_flow.hpp, plastic_twin.hpp): the history at
// t = 0 on the yield surface and equal to the radial path's, the solver's background plastic strain
// against the analysis' path, the measured growth against the prediction with the frozen
// consistent tangent at the window's mid-time (Eulerian kernel, stress points and nodal), the
// Lagrangian patch bounded as predicted, a long wave's frequency the consistent tangent's (not the
// elastic one's), and no point unloading in any step.
#include "mfstab/j2_point.hpp"
#include "mfstab/plastic_twin.hpp"
#include "mfstab/run.hpp"
#include "mfstab/twin_check.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

namespace {

Scene plastic_scene() {
  return Scene::from_file(std::string(MFSTAB_SOURCE_DIR) + "/solver/scenes/plastic_patch.toml");
}

RunResult run(const std::string& name, std::vector<std::string> sets) {
  sets.push_back("run.vtk=false");
  return test::run_fresh(plastic_scene(), name, sets, checked_solver_kinds());
}

Mat3 stretch(double l1, double l2) {
  Mat3 F = Mat3::Identity();
  F(0, 0) = l1, F(1, 1) = l2;
  return F;
}

// The measured rates of a run and the plastic-flow record.
void require_steady_flow(const RunResult& r) {
  const auto& flow = r.summary["measured"]["plastic_flow"];
  INFO("unloading point-steps " << flow["unloading_point_steps"] << " of " << flow["point_steps"]);
  REQUIRE(r.status == RunResult::Status::finished);
  CHECK(flow["point_steps"].get<double>() > 1000.0);
  CHECK(flow["unloading_point_steps"].get<double>() == 0.0);
  CHECK(r.summary["energy"]["relative_balance_error"].get<double>() < 1e-6); // the cell's work
}

void long_wave_frequency(const std::string& kernel, const std::string& integration) {
  Scene scene = plastic_scene();
  for (const std::string& a :
       {"discretisation.kernel=" + kernel, "discretisation.integration=" + integration,
        std::string("perturbation.mode=index"), std::string("perturbation.m1=1"),
        std::string("perturbation.m2=1"), std::string("perturbation.amplitude=1e-7")})
    scene.set(a);
  const PatchSettings<2> p = read_patch_settings<2>(scene);
  const PatchPrediction<2> loading = predict_plastic_patch(p, 0.0);
  const J2PointPair pair = j2_point_pair(p.plastic->material, p.plastic->F0, p.plastic->history0);
  const Mat<2> F0 = p.plastic->F0.topLeftCorner<2, 2>();
  const PatchPrediction<2> elastic =
      predict_patch<2>(p.spec, pair.unloading, F0, p.cells, seed_choice<2>(p));
  const double omega_load = std::sqrt(loading.seeded.mu.real() / loading.mass);
  const double omega_elastic = std::sqrt(elastic.seeded.mu.real() / elastic.mass);
  REQUIRE(omega_elastic > 3.0 * omega_load);

  nlohmann::json info;
  SceneSetup<2> st = setup_patch<2>(p, RunSettings{}, patch_seed<2>(loading), info);
  ParticleSystem<2>& sys = *st.system;
  const auto& X = sys.force().model().X;
  Eigen::VectorXd w(sys.size());
  for (std::size_t I = 0; I < X.size(); ++I)
    for (int a = 0; a < 2; ++a)
      w(2 * I + a) =
          (loading.seeded.g(a) * std::exp(std::complex<double>(0.0, loading.seeded.k.dot(X[I]))))
              .real();
  const Eigen::VectorXd x0 = sys.homogeneous_positions(), v0 = flow_velocities<2>(sys);
  const Leapfrog leapfrog(st.dt);
  LeapfrogState s = st.initial;
  leapfrog.start(sys, s);
  sys.accept_step();
  std::vector<double> zeros;
  double c_prev = w.dot(s.x - x0), t_prev = 0.0;
  double eps_min_growth = 1.0;
  std::vector<double> eps_prev(sys.force().model().quadrature.size(), p.plastic->history0.eps_p);
  while (zeros.size() < 5 && s.t < 20 * 2 * M_PI / omega_load) {
    leapfrog.advance(sys, s);
    sys.accept_step();
    for (std::size_t q = 0; q < eps_prev.size(); ++q) {
      const double e = sys.equivalent_plastic_strain(q);
      eps_min_growth = std::min(eps_min_growth, e - eps_prev[q]);
      eps_prev[q] = e;
    }
    const double c = w.dot(s.x - x0 - s.t * v0);
    if ((c > 0) != (c_prev > 0)) zeros.push_back(t_prev + (s.t - t_prev) * c_prev / (c_prev - c));
    c_prev = c, t_prev = s.t;
  }
  REQUIRE(zeros.size() == 5);
  const double omega = M_PI * 4.0 / (zeros[4] - zeros[0]);
  const PatchPrediction<2> mid = predict_plastic_patch(p, 0.5 * (zeros[0] + zeros[4]));
  const double omega_mid = std::sqrt(mid.seeded.mu.real() / mid.mass);
  INFO(kernel << ", " << integration << ": measured " << omega << " rad/s; consistent tangent "
              << omega_mid << " (mid), " << omega_load << " (t = 0); elastic " << omega_elastic);
  CHECK(eps_min_growth > 0.0); // every point loads in every step
  CHECK(std::abs(omega - omega_mid) / omega_mid < 0.05);
  CHECK(omega < 0.5 * omega_elastic);
}

} // namespace

TEST_CASE("plastic flow: the state at t = 0 is on the yield surface, the radial path's history") {
  const J2Plasticity cu{117e9, 0.35, 400e6, 100e6};
  const Mat3 F0 = stretch(1.01, 0.995);
  const PlasticFlow f = plastic_flow(cu, F0, std::nullopt, 10.0);
  // the radial path in log strain, F(s) = exp(s ln F0), from the virgin state: the return is
  // exact on it (linear hardening, fixed flow direction), so any step count gives the same
  J2State radial;
  for (int n = 1; n <= 7; ++n)
    radial =
        j2_update(cu, stretch(std::pow(1.01, n / 7.0), std::pow(0.995, n / 7.0)), radial).state;
  CHECK(f.history0.eps_p == Approx(radial.eps_p).epsilon(1e-10));
  CHECK((f.history0.plastic_metric_inverse - radial.plastic_metric_inverse).norm() < 1e-12);
  const J2PointPair at_start = j2_point_pair(cu, F0, f.history0);
  CHECK(std::abs(at_start.yield_function) < 1e-10);
  // a larger hardening: still on the yield surface, with less plastic strain
  const PlasticFlow harder = plastic_flow(cu, F0, 0.02, 10.0);
  CHECK(std::abs(j2_point_pair(cu, F0, harder.history0).yield_function) < 1e-10);
  CHECK(harder.plastic_log_strain < f.plastic_log_strain);
  // the equivalent strain rate of dF/dt F^-1 at t = 0, sqrt(2/3) |dev D|
  const Mat3 D = f.rate * F0.inverse();
  const Mat3 devD = D - D.trace() / 3.0 * Mat3::Identity();
  CHECK(std::sqrt(2.0 / 3.0) * devD.norm() == Approx(10.0).epsilon(1e-12));
  CHECK_THROWS_AS(plastic_flow(cu, F0, -0.1, 10.0), InvalidInput);
  CHECK_THROWS_AS(plastic_flow(cu, F0, 0.001, 10.0), InvalidInput); // below the radial 0.0057
  CHECK_THROWS_AS(plastic_flow(cu, stretch(1.001, 1.0), std::nullopt, 10.0), InvalidInput);
  CHECK_THROWS_AS(plastic_flow(cu, F0, std::nullopt, 0.0), InvalidInput);
}

TEST_CASE("plastic twin: the Eulerian patch's growth within 5 % of the mid-window prediction, "
          "stress points and nodal") {
  for (const std::string integration : {"stress-points", "nodal"}) {
    const RunResult r =
        run("plastic_eul_" + integration, {"discretisation.integration=" + integration});
    const auto& s = r.summary;
    const double measured = s["measured"]["growth_rate_per_s"].get<double>();
    const double mid = s["prediction"]["growth_rate_per_s"].get<double>();
    const double start = s["prediction"]["growth_rate_at_start_per_s"].get<double>();
    INFO(integration << ": measured " << measured << " 1/s, predicted " << mid
                     << " 1/s at the window's mid-time, " << start << " 1/s at t = 0");
    require_steady_flow(r);
    CHECK(s["prediction"]["verdict"] == "unstable");
    CHECK(s["prediction"]["yield_position_at_mid"] == "on the yield surface");
    CHECK(s["measured"]["relative_error_growth_rate"].get<double>() < 0.05);
    CHECK(s["twin_check"] == "agree");
    // the state drifts (the cell stretches): the rate at the window's mid-time is the one measured
    CHECK(std::abs(measured - mid) < std::abs(measured - start));
    // the solver's background plastic strain at the end against the analysis' path there
    PatchSettings<2> p = read_patch_settings<2>(plastic_scene());
    const double t_end = s["final_time_s"].get<double>();
    const double eps_end = p.plastic->history(t_end).eps_p;
    CHECK(s["measured"]["plastic_flow"]["plastic_strain_end"].get<double>() ==
          Approx(eps_end).epsilon(1e-4));
  }
}

TEST_CASE("plastic twin: the Lagrangian patch in plastic flow stays bounded as predicted, "
          "stress points and nodal") {
  // the consistent tangent keeps the material elliptic (H > 0); the square lattice's zero-energy
  // modes make the verdict neutral: a noise seed must neither grow nor decay away
  for (const std::string integration : {"stress-points", "nodal"}) {
    const RunResult r =
        run("plastic_lag_" + integration,
            {"discretisation.kernel=lagrangian", "discretisation.integration=" + integration,
             "perturbation.kind=noise"});
    const auto& s = r.summary;
    INFO(integration << ": predicted " << s["prediction"]["verdict"] << ", peak / initial "
                     << s["measured"]["peak_over_initial"]);
    require_steady_flow(r);
    CHECK(s["prediction"]["verdict"] == "neutral");
    CHECK(s["measured"]["behaviour"] == "bounded");
    CHECK(s["measured"]["peak_over_initial"].get<double>() < 10.0);
    CHECK(s["twin_check"] == "agree");
  }
}

TEST_CASE("plastic twin: a long wave in plastic flow oscillates at the consistent tangent's "
          "frequency, not the elastic one's, both kernels, stress points and nodal") {
  // k = 2 pi (1, 1) / (8 h): its soft branch strains along the flow direction, where plastic
  // loading softens the tangent (copper: omega 3.6e5 against 1.9e6 rad/s elastically). Seeded at
  // rest as a standing wave, its modal coordinate c(t) = sum_I w_I . (x_I - F(t) X_I) with
  // w_I = Re(g exp(i k.X_I)) goes as cos(omega t): omega from its zero crossings.
  for (const std::string kernel : {"lagrangian", "eulerian"})
    for (const std::string integration : {"stress-points", "nodal"})
      long_wave_frequency(kernel, integration);
}
