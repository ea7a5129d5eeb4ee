// The paper's Taylor bar as a study (mfstab taylor-bar): the scene (solver/scenes/taylor_bar.toml)
// run at one or more resolutions, Figure 6 (equivalent plastic strain on the mid-section at 15,
// 30, 60 us) and the time history drawn, Table 1 beside ours written into <dir>/paper_numbers.json,
// every run's summary into runs.json, the runs' cost and error against DYNA3D into
// speed_accuracy.csv and its chart. With `methods` the same bar also with the Eulerian kernel and
// with nodal integration at the first resolution (the paper's methods, where they fail), in the
// same table. The rows of resolutions and models not run now are kept (paper_numbers.json in the
// order coarse, paper, fine; speed_accuracy.csv by tag).
//
//   TaylorBarStudyOptions o;  o.resolutions = {"coarse"};  o.dir = "figures/taylor_bar";
//   const TaylorBarStudy s = run_taylor_bar_study(o);
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mfstab {

struct TaylorBarStudyOptions {
  std::string scene = "solver/scenes/taylor_bar.toml";
  std::vector<std::string> resolutions{"coarse"}; // coarse, paper, fine
  std::string model = "quarter";                  // quarter, full, unfolded
  std::vector<std::string> sets;                  // scene overrides, section.key=value
  std::string dir = "figures/taylor_bar";         // figures, data and runs
  long threads = 2;                               // of the force assembly
  bool methods = false;                           // also the Eulerian kernel and nodal integration
  std::function<void(const std::string&)> log;    // a line per run started and finished
  /// Throws InvalidInput naming the option: --model, --resolution, --threads.
  void validate() const;
};

struct TaylorBarStudy {
  std::string dir;
  /// "wrote <dir>/paper_numbers.json and figures in <dir>".
  std::string report() const;
};

TaylorBarStudy run_taylor_bar_study(const TaylorBarStudyOptions& options);

} // namespace mfstab
