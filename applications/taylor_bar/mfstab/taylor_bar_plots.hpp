// Figures of the Taylor bar (paper section 4.1): Figure 6, the time history and the speed-accuracy
// chart, each drawn by gnuplot (figures/plots.hpp, render_figure) from the data of the runs.
#pragma once

#include <string>
#include <vector>

namespace mfstab::figures {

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

/// The Taylor bar's speed against accuracy (speed_accuracy.csv of `mfstab taylor-bar`: tag, status,
/// particles, quadrature points, steps, wall s, particle-steps/s, length and radius errors against
/// DYNA3D): |error| in per cent against the run's wall time, log-log, one point per finished run,
/// labelled by its tag. Writes <stem>.png, <stem>.svg, <stem>.gp.
void plot_taylor_speed_accuracy(const std::string& csv, const std::string& output_stem);

} // namespace mfstab::figures
