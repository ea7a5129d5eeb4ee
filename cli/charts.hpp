// mfstab charts: speed against accuracy (see charts.cpp).
#pragma once

#include <string>

namespace mfstab::cli {

/// Writes figures/pareto_boundary.* and figures/pareto_solver.* (and their data under dir/data).
int run_charts(const std::string& dir, bool quick, int threads, int argc, char** argv);

} // namespace mfstab::cli
