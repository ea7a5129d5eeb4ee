// The subcommands of mfstab. Each registers its options and runs one library call.
#pragma once

#include "options.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace mfstab::cli {

std::string version_string();

class Commands {
public:
  Commands(CLI::App& app, int argc, char** argv);
  int run();

private:
  int argc_;
  char** argv_;
  CLI::App* map_;
  CLI::App* exact_;
  CLI::App* point_;
  CLI::App* figure1_;
  CLI::App* chain_;
  CLI::App* run_;
  CLI::App* modes_;
  CLI::App* merge_;
  CLI::App* charts_;
  bool quick_ = false;

  DiscretisationOptions disc_;
  MaterialOptions material_;
  AnalysisOptions analysis_;
  MapGridOptions map_grid_;
  std::string lambda1_ = "0.5:3:51"; // figure1: its lo:hi (n from --resolution)
  double l1_ = 1.0, l2_ = 1.0, stretch_ = 1.0;
  StateOptions state_; // point: any plane F
  int dimension_ = 2;  // map, point: 2 (plane strain) or 3
  std::string output_;
  std::string plot_;
  double boundary_tolerance_ = 1e-3;
  int threads_ = 0;
  bool no_boundary_ = false;
  int path_points_ = 60;
  std::string figure_dir_ = "figures";
  int resolution_ = 201, eulerian_resolution_ = 81;
  std::string scene_;
  std::vector<std::string> sets_;
  bool dry_run_ = false, no_resume_ = false;
  std::string mesh_, fix_ = "none", solver_ = "auto";
  int lattice_ = 0, modes_count_ = 10;
  CLI::Option* spacing_option_ = nullptr;
  std::string tile_;
  std::vector<std::string> tiles_;

  int run_map();
  int run_exact();
  int run_point();
  int run_point_3d();
  int run_figure1();
  int run_chain();
  int run_run();
  int run_modes();
  int run_merge();
};

} // namespace mfstab::cli
