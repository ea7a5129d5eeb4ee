// Figures through gnuplot (gnuplot-iostream). Plotting lives here and in the applications' studies
// (applications/*/mfstab/*_plots.hpp, which draw with render_figure), never in the numerical
// libraries. Every figure is written with the gnuplot script that draws it, so it can be redrawn
// from its data.
#pragma once

#include <string>
#include <utility>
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

/// Several maps' boundaries over one exact material domain (mfstab compare).
struct OverlayPanel {
  std::string title;
  std::string exact_csv;          // the exact map's states (mfstab map format): its domain shaded
  std::string exact_boundary_csv; // drawn dashed; empty: none
  /// (legend label, boundary CSV); an empty file name draws only the legend entry
  std::vector<std::pair<std::string, std::string>> boundaries;
  std::string output_stem;
  std::string xlabel = "lambda_1", ylabel = "lambda_2";
  bool equal_aspect = true;
};
void plot_boundary_overlay(const OverlayPanel& panel);

/// A run's audited states (mfstab audit's audit_states.csv: time, frame, lambda1, lambda2, ...)
/// as points over a stable-domain panel, coloured from blue (first frame) to red (last); states
/// where the method alone is unstable are drawn as crosses; the window is the map's (states
/// outside it are not drawn). Writes <stem>.png, .svg and .gp.
void plot_states_over_domain(const DomainPanel& panel, const std::string& states_csv,
                             double t_first, double t_last, double x0, double x1, double y0,
                             double y1);

/// The audit's history (columns time_s, max_growth_rate_1_s, unstable_fraction,
/// method_only_fraction of a CSV): the largest growth rate and the unstable volume fractions
/// against time. Writes <stem>.png, .svg and .gp.
void plot_audit_history(const std::string& csv, const std::string& title,
                        const std::string& output_stem);

/// The advisor's candidates (mfstab advise's advice.csv: columns cost_s_per_particle_step (x, log)
/// and coverage (y), kernel in column 3) with the Pareto front (front_csv: cost, coverage) and the
/// recommended candidate (rec_cost, rec_coverage) marked. Writes <stem>.png, .svg and .gp.
void plot_advice(const std::string& csv, int cost_column, int coverage_column,
                 const std::string& front_csv, double rec_cost, double rec_coverage,
                 const std::string& title, const std::string& output_stem);

/// One boundary curve of a comparison figure.
struct BoundaryCurve {
  std::string csv;   // boundary segments (mfstab map boundary format)
  std::string title; // legend
  std::string colour = "#000000";
  int dash = 1; // gnuplot dash type
};

/// Several stable-domain boundaries over one map's verdicts (the background): e.g. the lattice's
/// phonons, the Cauchy-Born continuum and meshfree kernels. Writes <stem>.png, <stem>.svg, .gp.
void plot_domain_comparison(const std::string& title, const std::string& background_csv,
                            const std::vector<BoundaryCurve>& curves,
                            const std::string& output_stem);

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

/// Draws a gnuplot script body (everything after `set terminal`/`set output`) into <stem>.png and
/// <stem>.svg, and saves it as <stem>.gp: for figure code outside this file.
void render_figure(const std::string& output_stem, const std::string& body);

} // namespace mfstab::figures
