// mfstab's rate-form SPH analysis against every case PySPH itself was measured on
// (tests/pysph/results.json, made by tests/pysph/run_study.py with Debian's PySPH 1.0b1: 15 cases,
// tension and compression, eps 0 and 0.3, viscosity on and off, XSPH off, WendlandQuintic,
// hdx 1.5, the stock ghost groups; four zone-boundary modes each). Per mode:
//   - mfstab's Re(lambda) and |Im(lambda)| equal PySPH's linearised right-hand side's
//     ("linearised", eigenvalues of the Jacobian of PySPH's own evaluations) to 1e-6 (relative, or
//     absolute in c_L/dx below 1e-3), and the harness's closed form ("spec") to the same;
//   - mfstab's EPEC rate at the run's dt agrees with PySPH's integrated EPEC run ("integrated")
//     within 10 % where either grows or decays faster than the harness's threshold (1e-4 c_L/dx),
//     and both stay below the threshold otherwise (issue 25's acceptance).
// The switched viscosity is linearised on each mode's own approaching pairs (exact for these
// modes).
#include "pysph/ulsph_harness.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace mfstab;

namespace {

nlohmann::json results() {
  std::ifstream in(std::string(MFSTAB_SOURCE_DIR) + "/tests/pysph/results.json");
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

// |a - b| within rel |b| or, for |b| below floor, within the absolute abs.
bool close(double a, double b, double rel, double floor, double abs) {
  return std::abs(b) >= floor ? std::abs(a - b) <= rel * std::abs(b) : std::abs(a - b) <= abs;
}

} // namespace

TEST_CASE("ULSPH against PySPH's measured rates (results.json): every case, every mode",
          "[ulsph][pysph]") {
  const nlohmann::json r = results();
  const double threshold = r.at("growing_threshold").get<double>();
  int modes = 0, growing = 0;
  double worst_linearised = 0.0, worst_integrated = 0.0;
  for (const nlohmann::json& c : r.at("cases")) {
    const test::HarnessCase hc = test::harness_case(c.at("settings"));
    std::vector<std::string> names;
    for (const auto& [name, m] : c.at("modes").items())
      names.push_back(name);
    const nlohmann::json p = test::predict(hc, names);
    CHECK(p.at("dt_s").get<double>() == Approx(c.at("derived").at("dt").get<double>()));
    CHECK(p.at("rho").get<double>() == Approx(c.at("derived").at("rho").get<double>()));
    for (const std::string& name : names) {
      const nlohmann::json& m = c.at("modes").at(name);
      const nlohmann::json& q = p.at("modes").at(name);
      INFO(c.at("tag").get<std::string>()
           << " " << c.at("state").get<std::string>() << " eps "
           << hc.settings.artificial_stress_eps << " alpha " << hc.settings.alpha << " " << name);
      const double rate = q.at("rate").get<double>(), imag = q.at("imag").get<double>();
      const double lin = m.at("linearised").get<double>();
      CHECK(close(rate, lin, 1e-6, 1e-3, 1e-6));
      CHECK(close(rate, m.at("spec").get<double>(), 1e-6, 1e-3, 1e-6));
      CHECK(close(imag, std::abs(m.at("linearised_imag").get<double>()), 1e-6, 1e-3, 1e-6));
      if (std::abs(lin) >= 1e-3)
        worst_linearised = std::max(worst_linearised, std::abs(rate - lin) / std::abs(lin));
      const double run = m.at("integrated").get<double>();
      const double epec = q.at("epec_rate").get<double>();
      if (std::abs(run) > threshold || std::abs(epec) > threshold) {
        ++growing;
        CHECK(std::abs(epec - run) <= 0.10 * std::abs(run));
        worst_integrated = std::max(worst_integrated, std::abs(epec - run) / std::abs(run));
      } else {
        CHECK(std::abs(run) <= threshold);
        CHECK(std::abs(epec) <= threshold);
      }
      ++modes;
    }
  }
  CHECK(modes == 60);
  CHECK(growing >= 30);
  WARN("ULSPH vs PySPH: " << modes << " modes (" << growing << " growing or decaying); worst "
                          << "relative gap to PySPH's linearisation " << worst_linearised
                          << ", to its EPEC runs " << worst_integrated);
}
