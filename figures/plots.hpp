// Figures through gnuplot (gnuplot-iostream). Plotting lives here, never in the numerical
// libraries. Every figure is written with the gnuplot script that draws it, so it can be redrawn
// from its data.
#pragma once

#include <string>
#include <vector>

namespace mfstab::figures {

struct DomainPanel {
  std::string title;
  std::string map_csv;            // states of the method (mfstab map format)
  std::string boundary_csv;       // its boundary segments
  std::string exact_boundary_csv; // the exact material's boundary, drawn over it
  std::string output_stem;        // writes <stem>.png, <stem>.svg and <stem>.gp
  std::string xlabel = "lambda_1", ylabel = "lambda_2";
  bool equal_aspect = true; // both axes are stretches
};

/// A stable-domain panel: verdicts as a coloured image, method and exact boundaries as curves.
void plot_stable_domain(const DomainPanel& panel);

/// Dispersion branches along a path through the zone (mfstab point CSV): Re(omega^2) of each branch
/// and the growth rate, against the path coordinate; writes <stem>.png, <stem>.svg, <stem>.gp.
void plot_dispersion_branches(const std::string& csv, const std::string& title,
                              const std::vector<std::pair<double, std::string>>& ticks,
                              const std::string& output_stem);

/// A speed-accuracy chart: columns `x_column` (CPU seconds) against `y_column` (error) of a CSV,
/// log-log, one point series per value of `group_column` (a text column) and its Pareto front.
/// Writes <stem>.png, <stem>.svg and <stem>.gp.
void plot_pareto(const std::string& csv, int x_column, int y_column, int group_column,
                 const std::vector<std::string>& groups, const std::string& front_csv,
                 const std::string& title, const std::string& xlabel, const std::string& ylabel,
                 const std::string& output_stem);

/// The Taylor bar's Figure 6: the equivalent plastic strain on the mid-section at several times,
/// one panel each, from mid_section_*.csv (columns X, Z, x, z, eps_p in m); `mirror` draws the
/// quarter model's section on both sides of the axis. Writes <stem>.png, <stem>.svg, <stem>.gp.
void plot_taylor_sections(const std::vector<std::string>& csvs,
                          const std::vector<std::string>& titles, bool mirror,
                          const std::string& output_stem);

/// The Taylor bar's time history (its run's time_series.csv): length and impact-face radius, and
/// the energies (kinetic, elastic, plastic work, wall, their sum), against time.
void plot_taylor_history(const std::string& csv, double energy_factor, const std::string& title,
                         const std::string& output_stem);

} // namespace mfstab::figures
