// The critical-step twin study (`mfstab dt-study`): blow_up_step.hpp's bisection at three states
// per scheme, with mfstab's defaults, on periodic patches:
//   Xiao-Yang leapfrog  DiscretisationSpec{} (Lagrangian kernel, stress points, quartic spline),
//                       the paper's hyperelastic material; F = diag(0.9, 1) (compression),
//                       I (zero prestress), diag(1.2, 1) (tension); min 8 cells;
//   PySPH EPEC          PySPH's ElasticSolidsScheme defaults with WendlandQuintic at hdx 1.5 and
//                       the viscosity on every pair (viscosity_switch always, the analysis'
//                       always-on); F = 0.99 I and diag(0.99, 1) (compression), I, and 1.01 I
//                       (tension: no dt is stable, the probe run instead); 8 cells.
// Each row: the prediction over the zone and over the patch, the bisected blow-up dt, its
// bracket, the relative difference bisected / predicted - 1 (to the patch's), all steps also in
// units of h / c_L (dx / c_L).
#pragma once

#include "mfstab/blow_up_step.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab {

struct BlowUpRow {
  std::string scheme;     // "xiao-yang", "pysph-elastic"
  std::string integrator; // "leapfrog", "epec"
  std::string state;      // "compression", "zero prestress", "tension"
  Mat<2> F = Mat<2>::Identity();
  BlowUpStep step;
};

/// The study's rows, in the order above.
std::vector<BlowUpRow> critical_step_study(const BlowUpSearch& search, int cells);

/// One row as the data file records it (seconds and units named in the keys).
nlohmann::json to_json(const BlowUpRow& row);

} // namespace mfstab
