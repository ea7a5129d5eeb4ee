// Figures of the cracked nanoplate (paper section 4.2, issue 12): strain energy against the
// applied displacement (Figure 9), the l2 displacement error against the number of particles
// (Figure 10), and sigma_yy at the atoms, molecular mechanics beside the meshfree model (Figure
// 11). Each writes <stem>.png, <stem>.svg and <stem>.gp from CSV data written beforehand.
#pragma once

#include <string>
#include <vector>

namespace mfstab::figures {

/// One meshfree curve of Figure 9: its csv column (1-based), title, colour (index) and whether
/// it is dashed (the second crack rule).
struct EnergyCurve {
  int column;
  std::string title;
  int colour;
  bool dashed;
};

/// Figure 9: csv columns top_displacement_sigma (2), MM strain energy (4), and the meshfree
/// `curves`.
void plot_nanoplate_energy(const std::string& csv, const std::vector<EnergyCurve>& curves,
                           const std::string& title, const std::string& output_stem);

/// Figure 10: csv columns particles (1), then the l2 error of each crack rule in `rules` (2, 3,
/// ...), log-log, with the first rule's fit error = C N^rate.
void plot_nanoplate_convergence(const std::string& csv, const std::vector<std::string>& rules,
                                double C, double rate, const std::string& title,
                                const std::string& output_stem);

/// Figure 11: csv columns x, y (sigma), MM sigma_yy, meshfree sigma_yy (epsilon/sigma^2); two
/// panels on the colour range [lo, hi]; `point_size` for gnuplot's ps.
void plot_nanoplate_stress(const std::string& csv, double lo, double hi, double point_size,
                           const std::string& left_title, const std::string& right_title,
                           const std::string& title, const std::string& output_stem);

} // namespace mfstab::figures
