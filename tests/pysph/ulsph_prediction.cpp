// mfstab's prediction for one setting of tests/pysph/periodic_patch.py: the roots of the rate-form
// SPH's Bloch Jacobian (analysis/mfstab/ulsph_analysis.hpp) at each zone-boundary mode, as JSON on
// stdout, in units of c_L/dx (c_L = sqrt((K + 4G/3) / rho_ref), dx the harness's --dx).
//
// Takes the harness's option names (--dx --lattice --E --nu --rho0 --stretch --stretch-y --kernel
// --hdx --eps --n-exp --deltap --alpha --beta --no-viscosity --xsph-eps --dt --dt-factor --mode;
// those that do not change the prediction, --n --steps --seed ..., are accepted and ignored) and
// --viscosity-linearisation pattern|half|always-on (default pattern: the switched viscosity on the
// mode's own approaching pairs, exact for these modes). Per mode (ulsph_harness.hpp): "rate",
// "imag", "epec_rate" (the growth PySPH's EPEC run shows at the same dt), "roots". Exit 2 on bad
// input.
#include "ulsph_harness.hpp"

#include <algorithm>
#include <iostream>
#include <map>

namespace {

using namespace mfstab;

double number(const std::string& name, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InvalidInput(name + " " + text + ": not a finite number");
  return v;
}

nlohmann::json run(const std::vector<std::string>& args) {
  static const std::map<std::string, std::string> numeric{{"--dx", "dx"},
                                                          {"--E", "youngs_modulus"},
                                                          {"--nu", "poisson_ratio"},
                                                          {"--rho0", "rho0"},
                                                          {"--stretch", "stretch_x"},
                                                          {"--stretch-y", "stretch_y"},
                                                          {"--hdx", "hdx"},
                                                          {"--eps", "eps"},
                                                          {"--n-exp", "n_exp"},
                                                          {"--deltap", "deltap"},
                                                          {"--alpha", "alpha"},
                                                          {"--beta", "beta"},
                                                          {"--xsph-eps", "xsph_eps"},
                                                          {"--dt", "dt"},
                                                          {"--dt-factor", "dt_factor"}};
  static const std::vector<std::string> ignored{"--n",      "--steps",         "--amplitude",
                                                "--seed",   "--fd-step",       "--cache-dir",
                                                "--output", "--max-amplitude", "--ghost-groups"};
  nlohmann::json settings = nlohmann::json::object();
  std::vector<std::string> modes;
  std::string how = "pattern";
  bool no_viscosity = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--no-viscosity") {
      no_viscosity = true;
      continue;
    }
    if (i + 1 >= args.size()) throw InvalidInput(a + ": needs a value");
    const std::string& v = args[++i];
    if (const auto it = numeric.find(a); it != numeric.end())
      settings[it->second] = number(a, v);
    else if (a == "--kernel" || a == "--lattice")
      settings[a.substr(2)] = v;
    else if (a == "--mode")
      modes.push_back(v);
    else if (a == "--viscosity-linearisation")
      how = v;
    else if (std::find(ignored.begin(), ignored.end(), a) == ignored.end())
      throw InvalidInput("unknown option " + a);
  }
  if (no_viscosity) settings["alpha"] = settings["beta"] = 0.0;
  if (modes.empty()) modes = {"pi0-long", "pi0-trans", "pipi-x", "pipi-y"};
  nlohmann::json out =
      test::predict(test::harness_case(settings), modes, viscosity_linearisation_from_string(how));
  out["tool"] = "tests/pysph/ulsph_prediction";
  out["settings"] = settings;
  return out;
}

} // namespace

int main(int argc, char** argv) {
  try {
    std::cout << run(std::vector<std::string>(argv + 1, argv + argc)).dump(1) << "\n";
    return 0;
  } catch (const mfstab::InvalidInput& e) {
    std::cerr << "ulsph_prediction: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ulsph_prediction: " << e.what() << "\n";
    return 1;
  }
}
