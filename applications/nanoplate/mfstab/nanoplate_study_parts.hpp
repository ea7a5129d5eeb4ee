// The pieces of the nanoplate study (nanoplate_study.hpp) that its writers share: the plate's
// settings, the comparison's options and results, and what the tables derived for the figures and
// the records. Internal to applications/nanoplate.
#pragma once

#include "mfstab/nanoplate_comparison.hpp"
#include "mfstab/nanoplate_study.hpp"

#include <string>
#include <vector>

namespace mfstab::nanoplate_study {

struct Outputs {
  NanoplateStudyOptions os;
  NanoplateSettings p;
  NanoplateComparisonOptions o;
  NanoplateComparison c;
  std::string numbers;  // the paper_numbers.json written
  nlohmann::json table; // its rows before this run
  bool paper_size = false;
  std::string label;          // the plate, in the figures' titles and the rows' quantities
  std::size_t steps = 0;      // load steps + 1 (the unloaded frame)
  std::size_t intact = 0;     // the last step before MM's crack advances
  double C = 0.0, rate = 0.0; // Figure 10's fit error = C N^rate (the first rule's models)
  std::vector<std::string> rule_names;
  std::vector<std::string> stress_csv; // per stress step
  std::vector<double> lo_hi;           // the colour range of each stress step (lo, hi)
  std::size_t points = 0;              // atoms in a stress CSV

  /// The plate's settings from the scene with the options' sizes, the comparison's options, and
  /// the paper numbers so far; every bad value refused before LAMMPS runs.
  void prepare();
  /// energy.csv, l2_error.csv, convergence.csv (and the fit), stress_yy_step<k>.csv.
  void write_tables();
  /// fig9_energy, fig10_points.csv and fig10_l2_error, fig11_stress_yy*.
  void draw_figures() const;
  /// nanoplate.json.
  void write_nanoplate_json() const;
  /// The study's rows in the paper numbers (this label's replaced, the others kept).
  void write_paper_numbers() const;
  /// What the study measured, in a few lines.
  std::string report() const;
};

} // namespace mfstab::nanoplate_study
