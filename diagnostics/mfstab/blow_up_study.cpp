#include "mfstab/blow_up_study.hpp"

namespace mfstab {

namespace {

UlsphSettings pysph_study_settings() {
  UlsphSettings s; // PySPH's ElasticSolidsScheme defaults (ulsph_settings.hpp)
  s.kernel = WeightKind::wendland_c2, s.hdx = 1.5;
  s.viscosity_switch = ViscositySwitch::always;
  return s;
}

} // namespace

std::vector<BlowUpRow> critical_step_study(const BlowUpSearch& search, int cells) {
  std::vector<BlowUpRow> rows;
  const DiscretisationSpec spec;
  const Material material = PaperHyperelastic{};
  for (const auto& [state, F] : {std::pair{"compression", plane_stretch(0.9, 1.0)},
                                 std::pair{"zero prestress", plane_stretch(1.0, 1.0)},
                                 std::pair{"tension", plane_stretch(1.2, 1.0)}})
    rows.push_back({"xiao-yang", "leapfrog", state, F,
                    xiao_yang_blow_up_step(spec, material, F, cells, search)});
  const UlsphSettings s = pysph_study_settings();
  for (const auto& [state, F] : {std::pair{"compression", plane_stretch(0.99, 0.99)},
                                 std::pair{"compression", plane_stretch(0.99, 1.0)},
                                 std::pair{"zero prestress", plane_stretch(1.0, 1.0)},
                                 std::pair{"tension", plane_stretch(1.01, 1.01)}})
    rows.push_back({"pysph-elastic", "epec", state, F,
                    ulsph_blow_up_step(s, F, cells, RateIntegrator::epec, search)});
  return rows;
}

nlohmann::json to_json(const BlowUpRow& r) {
  const BlowUpStep& b = r.step;
  const double u = b.dt_unit;
  nlohmann::json j{{"scheme", r.scheme},
                   {"integrator", r.integrator},
                   {"state", r.state},
                   {"F11", r.F(0, 0)},
                   {"F22", r.F(1, 1)},
                   {"cells", b.cells},
                   {"dt_unit_s", u},
                   {"stable_step_predicted", b.predicted_patch > 0.0},
                   {"predicted_zone_dt_s", b.predicted_zone},
                   {"predicted_patch_dt_s", b.predicted_patch},
                   {"predicted_zone_dt_units", b.predicted_zone / u},
                   {"predicted_patch_dt_units", b.predicted_patch / u},
                   {"trials", b.trials},
                   {"seconds", b.seconds}};
  if (b.predicted_patch > 0.0) {
    j["bracketed"] = b.bracketed;
    j["bisected_dt_s"] = b.bisected;
    j["bisected_dt_units"] = b.bisected / u;
    j["bracket_dt_units"] = {b.lo / u, b.hi / u};
    j["relative_difference"] = b.relative_difference;
    j["relative_difference_zone"] = b.bisected / b.predicted_zone - 1.0;
  } else {
    j["growth_rate_per_s"] = b.growth_rate;
    j["probe_dt_s"] = b.probe_dt;
    j["probe_dt_units"] = b.probe_dt / u;
    j["probe_blew_up"] = b.probe_blew_up;
  }
  return j;
}

} // namespace mfstab
