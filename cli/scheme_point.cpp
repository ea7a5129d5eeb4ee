#include "scheme_point.hpp"

#include "output.hpp"
#include "scheme_presets.hpp"

#include "mfstab/map_job.hpp"
#include "mfstab/ulsph_point.hpp"
#include "mfstab/ulsph_scheme.hpp"

#include "mfstab/timing.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

namespace mfstab::cli {

namespace {

// The point command's options of mfstab's own discretisation, which a scheme fixes itself.
const char* const own_options[] = {"--kernel",
                                   "--integration",
                                   "--arrangement",
                                   "--weight",
                                   "--support",
                                   "--gradient",
                                   "--eulerian-support",
                                   "--stabilisation",
                                   "--spacing",
                                   "--density",
                                   "--material",
                                   "--mu",
                                   "--lame-lambda",
                                   "--imag-tolerance",
                                   "--general-path",
                                   "--plot",
                                   "--points-per-leg",
                                   "--dimension",
                                   "--lambda3",
                                   "--fail-on",
                                   "--vtk"};

std::string percent(double fraction) {
  return fmt(100.0 * fraction) + " %";
}

std::string step_text(const TimeStepLimit<2>& t) {
  const std::string at = " at xi = (" + fmt(t.xi_critical(0)) + ", " + fmt(t.xi_critical(1)) + ")";
  if (t.unstable_for_every_dt && t.smallest_dt_tried == 0.0)
    return "none: a root grows (for EPEC: or oscillates undamped)" + at + ", so no dt is stable";
  if (t.unstable_for_every_dt)
    return "none: damped so weakly that rho(G) > 1 already at dt = " + fmt(t.smallest_dt_tried) +
           " s" + at;
  return fmt(t.critical_dt) + " s = " + fmt(t.critical_dt * t.max_abs_lambda) +
         " / max|lambda| (first exceeded" + at + ")";
}

nlohmann::json step_json(const TimeStepLimit<2>& t, double fraction) {
  nlohmann::json j{{"unstable_for_every_dt", t.unstable_for_every_dt},
                   {"critical_dt_s", t.critical_dt},
                   {"max_abs_lambda_per_s", t.max_abs_lambda},
                   {"xi_critical", {t.xi_critical(0), t.xi_critical(1)}}};
  if (fraction > 0.0) j["dt_over_critical"] = fraction;
  return j;
}

void print_report(const RateScheme& scheme, const UlsphPointRequest& r, const UlsphPointReport& p) {
  const UlsphSettings& s = r.settings;
  std::cout << "scheme " << scheme.name << ": " << scheme.summary << "\n"
            << "state F = [[" << fmt(r.F(0, 0)) << ", " << fmt(r.F(0, 1)) << "], ["
            << fmt(r.F(1, 0)) << ", " << fmt(r.F(1, 1)) << "]] on the dx = " << fmt(s.spacing)
            << " m square lattice (plane strain), rho = " << fmt(p.rho)
            << " kg/m^3, c_L = " << fmt(p.longitudinal_speed) << " m/s\n"
            << "viscosity linearised " << to_string(r.viscosity)
            << " (PySPH's is switched: see --help)\n"
            << "verdict: " << to_string(p.zone.verdict) << "\n"
            << "growth rate max Re(lambda) = " << fmt(p.zone.growth_rate) << " 1/s at xi = ("
            << fmt(p.zone.xi_critical(0)) << ", " << fmt(p.zone.xi_critical(1)) << ") pi/dx\n"
            << "zone-boundary modes, max Re(lambda) (1/s):\n";
  for (const UlsphModeRate& m : p.modes) {
    std::cout << "  " << m.name << ": "
              << (std::isnan(m.growth_rate)
                      ? std::string("no root polarised along it")
                      : fmt(m.growth_rate) + " (|Im| " + fmt(m.frequency) + " rad/s)");
    if (r.dt > 0.0 && !std::isnan(m.epec_growth_rate))
      std::cout << ", EPEC at dt: " << fmt(m.epec_growth_rate);
    std::cout << "\n";
  }
  std::cout << "critical dt, EPEC: " << step_text(p.epec) << "\n"
            << "critical dt, leapfrog (extrapolated velocity): " << step_text(p.leapfrog) << "\n";
  if (r.dt > 0.0) {
    std::cout << "PySPH's fixed dt = " << fmt(r.dt) << " s uses "
              << (p.dt_fraction_epec > 0 ? percent(p.dt_fraction_epec) : "(no stable step)")
              << " of the critical step of EPEC, "
              << (p.dt_fraction_leapfrog > 0 ? percent(p.dt_fraction_leapfrog) : "(no stable step)")
              << " of leapfrog's\n";
  }
}

nlohmann::json report_json(const RateScheme& scheme, const std::vector<std::string>& sets,
                           const UlsphPointRequest& r, const UlsphPointReport& p) {
  nlohmann::json j;
  j["what"] = "rate-form SPH scheme, one state";
  j["scheme"] = scheme.name;
  j["set"] = sets;
  j["viscosity_linearisation"] = to_string(r.viscosity);
  j["state"]["F"] = {{r.F(0, 0), r.F(0, 1)}, {r.F(1, 0), r.F(1, 1)}};
  j["rho_kg_per_m3"] = p.rho;
  j["verdict"] = to_string(p.zone.verdict);
  j["growth_rate_per_s"] = p.zone.growth_rate;
  j["xi_critical"] = {p.zone.xi_critical(0), p.zone.xi_critical(1)};
  for (const UlsphModeRate& m : p.modes)
    j["modes"][m.name] = {{"growth_rate_per_s", m.growth_rate},
                          {"frequency_rad_per_s", m.frequency},
                          {"epec_growth_rate_per_s", m.epec_growth_rate}};
  j["epec"] = step_json(p.epec, p.dt_fraction_epec);
  j["leapfrog"] = step_json(p.leapfrog, p.dt_fraction_leapfrog);
  if (r.dt > 0.0) j["dt_s"] = r.dt;
  j["k_samples"] = r.analysis.k_samples;
  j["lattice_cells"] = p.lattice_cells;
  return j;
}

} // namespace

void add_scheme_options(CLI::App& app, SchemePointOptions& o, bool with_dt) {
  app.add_option("--scheme", o.scheme,
                 "a production code's SPH scheme instead of mfstab's own discretisation: " +
                     all_scheme_names() + " (its parameters, formulas and differences below)");
  app.add_option("--set", o.sets, "NAME=VALUE in the scheme's own names (repeatable)");
  if (with_dt)
    app.add_option("--dt", o.dt,
                   "time step (s) to compare with the critical step: mfstab's leapfrog, or with "
                   "--scheme the scheme's EPEC and leapfrog (PySPH's fixed dt)");
  app.add_option("--viscosity", o.viscosity,
                 "--scheme: the switched viscosity linearised at half weight (half) or always on "
                 "(always-on)")
      ->capture_default_str();
  std::string footer;
  for (const RateScheme& s : rate_schemes())
    footer += "\n--scheme " + scheme_help(s);
  app.footer(footer + preset_footer());
}

void check_scheme_options(const CLI::App& app, const SchemePointOptions& o) {
  if (app.get_option_no_throw("--dt") != nullptr && app.count("--dt") > 0 &&
      !(o.dt > 0.0 && std::isfinite(o.dt)))
    throw InvalidInput("--dt = " + fmt(o.dt) + " s: allowed > 0");
  if (o.scheme.empty()) {
    for (const char* name : {"--set", "--viscosity"})
      if (app.get_option_no_throw(name) != nullptr && app.count(name) > 0)
        throw InvalidInput(std::string(name) + " belongs to --scheme: allowed only with --scheme");
    return;
  }
  require_known_scheme(o.scheme);
  if (find_total_lagrangian_scheme(o.scheme))
    for (const char* name : {"--dt", "--viscosity"})
      if (app.get_option_no_throw(name) != nullptr && app.count(name) > 0)
        throw InvalidInput(std::string(name) + " with --scheme " + o.scheme +
                           ": not offered for the total-Lagrangian schemes (no viscosity, no "
                           "critical step analysed for them)");
  for (const char* name : own_options)
    if (app.get_option_no_throw(name) != nullptr && app.count(name) > 0)
      throw InvalidInput(
          std::string(name) +
          " is not taken with --scheme (mfstab's own discretisation, its pictures): set the "
          "scheme's parameters by --set NAME=VALUE (see mfstab point --help)");
}

int run_scheme_map(const SchemePointOptions& o, const MapRequest& request, const std::string& csv,
                   Invocation invocation) {
  if (const TotalLagrangianScheme* tl = find_total_lagrangian_scheme(o.scheme))
    return run_preset_map(o, *tl, request, csv, invocation);
  const RateScheme& scheme = rate_scheme(o.scheme);
  const UlsphSettings settings = scheme_settings(scheme, o.sets);
  const ViscosityLinearisation viscosity = viscosity_linearisation_from_string(o.viscosity);
  RateStabilityOptions options;
  options.k_samples = o.k_samples;
  options.zero_tolerance = o.zero_tolerance;
  options.refine = o.refine;
  const StateFunction state = ulsph_state_function(settings, viscosity, options);
  const auto t0 = std::chrono::steady_clock::now();
  const StabilityMap map = compute_map(request, state);
  const double seconds = seconds_since(t0);
  nlohmann::json j = provenance(invocation.argc, invocation.argv);
  j["what"] = "stable-domain map of a rate-form SPH scheme";
  j["scheme"] = scheme.name;
  j["set"] = o.sets;
  j["viscosity_linearisation"] = to_string(viscosity);
  j["k_samples"] = options.k_samples;
  j["grid"] = to_json(request);
  j["seconds"] = seconds;
  j["exact_domain"] = "not computed: the rate form's hypoelastic material";
  write_map(csv, map, j);
  std::cout << "map (" << scheme.name << ", viscosity " << to_string(viscosity)
            << "): " << map.states.size() << " states in " << fmt(seconds)
            << " s: " << map.count(Verdict::stable) << " stable, " << map.count(Verdict::neutral)
            << " neutral, " << map.count(Verdict::unstable) << " unstable, "
            << map.count(Verdict::degenerate) << " degenerate; " << map.boundary.size()
            << " boundary segments\nwrote " << csv << ", " << boundary_path(csv) << ", " << csv
            << ".json\n";
  return 0;
}

int run_scheme_point(const SchemePointOptions& o, const Mat<2>& F, Invocation invocation) {
  if (const TotalLagrangianScheme* tl = find_total_lagrangian_scheme(o.scheme))
    return run_preset_point(o, *tl, F, invocation);
  const RateScheme& scheme = rate_scheme(o.scheme);
  UlsphPointRequest r;
  r.settings = scheme_settings(scheme, o.sets);
  r.F = F;
  r.viscosity = viscosity_linearisation_from_string(o.viscosity);
  r.analysis.k_samples = o.k_samples;
  r.analysis.zero_tolerance = o.zero_tolerance;
  r.analysis.refine = o.refine;
  r.dt = o.dt;
  const UlsphPointReport p = analyse_ulsph_point(r);
  print_report(scheme, r, p);
  if (o.output.empty()) return 0;
  nlohmann::json j = provenance(invocation.argc, invocation.argv);
  j.update(report_json(scheme, o.sets, r, p));
  write_file_atomically(o.output, j.dump(2) + "\n");
  std::cout << "wrote " << o.output << "\n";
  return 0;
}

} // namespace mfstab::cli
