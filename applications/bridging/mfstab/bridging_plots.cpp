#include "mfstab/bridging_plots.hpp"

#include "plots.hpp"

#include <sstream>

namespace mfstab::figures {

namespace {
const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                         "#66a61e", "#a6761d", "#555555"};
}

void plot_chain_wave(const std::string& csv, const std::string& title, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset title \"" << title
    << "\"\nset xlabel 'X (r0)'\nset ylabel 'u (sigma)'\nset grid\nset key top right\n"
       "plot '"
    << csv << "' every ::1 using 1:2 with lines lw 1.5 lc rgb '#1b5e20' title 'atoms, t = 0'\n";
  render_figure(stem, s.str());
}

void plot_chain_snapshots(const std::vector<SnapshotPanel>& panels, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset multiplot layout " << panels.size() << ",1\n";
  for (const SnapshotPanel& p : panels) {
    s << "set title \"" << p.title
      << "\"\nset xlabel 'X (r0)'\nset ylabel 'u (sigma)'\nset grid\nset key top left\n"
         "set object 1 rect from "
      << p.overlap_start << ", graph 0 to " << p.molecular_end
      << ", graph 1 fc rgb '#e0e0e0' fs solid 0.6 behind\n"
         "plot '"
      << p.reference_csv
      << "' every ::1 using 1:2 with lines lw 1 lc rgb '#888888' title 'full MD (2001 atoms)', '"
      << p.coupled_csv
      << "' every ::1 using 1:(strcol(3) eq 'atoms' ? $2 : 1/0) with lines lw 1.5 lc rgb "
         "'#d95f02' title 'coupled: atoms', '"
      << p.coupled_csv
      << "' every ::1 using 1:(strcol(3) eq 'continuum' ? $2 : 1/0) with linespoints pt 7 ps 0.5 "
         "lw 1.5 lc rgb '#1b9e77' title 'coupled: continuum'\nunset object 1\n";
  }
  s << "unset multiplot\n";
  render_figure(stem, s.str());
}

void plot_chain_energy(const std::vector<EnergyPanel>& panels, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset multiplot layout " << panels.size() << ",1\n";
  for (const EnergyPanel& p : panels) {
    s << "set title \"" << p.title
      << "\"\nset xlabel 't (tau)'\nset ylabel 'E / E0'\nset grid\nset key outside right\n"
         "set yrange [-0.05:1.1]\nplot '"
      << p.csv << "' every ::1 using 1:2 with lines lw 2 lc rgb '" << colours[1]
      << "' title 'molecular region', '" << p.csv
      << "' every ::1 using 1:3 with lines lw 2 lc rgb '" << colours[2]
      << "' title 'overlap / band', '" << p.csv << "' every ::1 using 1:4 with lines lw 2 lc rgb '"
      << colours[0] << "' title 'continuum', '" << p.csv
      << "' every ::1 using 1:(1-$5) with lines lw 2 dt 2 lc rgb '#000000' title 'absorbed'\n";
  }
  s << "unset multiplot\n";
  render_figure(stem, s.str());
}

void plot_reflection_spectrum(const std::string& csv, const std::vector<std::string>& series,
                              double cutoff, const std::string& title, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset title \"" << title
    << "\"\nset xlabel 'k r0'\nset ylabel 'reflected energy fraction R(k)'\nset logscale y\n"
       "set yrange [1e-6:2]\nset format y '10^{%L}'\nset grid\n"
       "set key outside bottom center horizontal maxrows 4\n"
       "set arrow 1 from "
    << cutoff << ", graph 0 to " << cutoff
    << ", graph 1 nohead dt 2 lw 2 lc rgb '#000000'\nset label 1 'continuum cut-off k = pi/h' at "
    << cutoff << ", graph 0.05 offset 0.5,0\nplot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    s << (i ? ", \\\n     " : "") << "'" << csv << "' every ::1 using 1:(($" << i + 2 << ") > 0 ? $"
      << i + 2 << " : 1e-6) with linespoints pt 7 ps 0.7 lw 2 lc rgb '" << colours[i % 7]
      << "' title '" << series[i] << "'";
  s << "\n";
  render_figure(stem, s.str());
}

} // namespace mfstab::figures
