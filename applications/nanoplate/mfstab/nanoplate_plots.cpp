#include "mfstab/nanoplate_plots.hpp"

#include "plots.hpp"

#include <sstream>

namespace mfstab::figures {

namespace {
const char* colours[] = {"#d95f02", "#7570b3", "#e7298a", "#66a61e", "#a6761d", "#555555"};
}

void plot_nanoplate_energy(const std::string& csv, const std::vector<EnergyCurve>& curves,
                           const std::string& title, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset title \"" << title
    << "\"\nset xlabel 'applied displacement (sigma)'\nset ylabel 'strain energy (epsilon)'\n"
       "set grid\nset key top left\nplot '"
    << csv
    << "' skip 1 using 2:4 with linespoints pt 7 ps 1.2 lw 2 lc rgb '#1b5e20' "
       "title 'molecular mechanics (LAMMPS)'";
  for (const EnergyCurve& c : curves)
    s << ", '' skip 1 using 2:" << c.column << " with linespoints pt " << 4 + 2 * c.colour
      << " lw 1.5 dt " << (c.dashed ? 2 : 1) << " lc rgb '" << colours[c.colour % 6] << "' title '"
      << c.title << "'";
  s << "\n";
  render_figure(stem, s.str());
}

void plot_nanoplate_convergence(const std::string& csv, const std::vector<std::string>& rules,
                                double C, double rate, const std::string& title,
                                const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset title \"" << title
    << "\"\nset xlabel 'particles N'\nset ylabel 'l2 error (eq. 20)'\nset logscale xy\n"
       "set grid\nset key top right\nplot ";
  for (std::size_t k = 0; k < rules.size(); ++k)
    s << (k == 0 ? "'" + csv + "'" : std::string("''")) << " skip 1 using 1:" << 2 + k
      << " with linespoints pt " << 7 + 2 * k << " ps 1.3 lw 2 lc rgb '" << colours[k % 6]
      << "' title 'meshfree against MM, " << rules[k] << "', ";
  s << C << " * x**(" << rate << ") with lines dt 2 lc rgb '#333333' title sprintf('fit ("
    << (rules.empty() ? "" : rules[0]) << "): %.3g N^{%.3f}', " << C << ", " << rate << ")\n";
  render_figure(stem, s.str());
}

void plot_nanoplate_stress(const std::string& csv, double lo, double hi, double ps,
                           const std::string& left, const std::string& right,
                           const std::string& title, const std::string& stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset multiplot layout 1,2 title \"" << title
    << "\"\nset size ratio -1\nset xlabel 'x (sigma)'\nset ylabel 'y (sigma)'\n"
    << "set cbrange [" << lo << ":" << hi << "]\nset palette rgbformulae 33,13,10\nunset key\n"
    << "set title \"" << left << "\"\nplot '" << csv << "' skip 1 using 1:2:3 with points pt 5 ps "
    << ps << " palette\nset title \"" << right << "\"\nplot '" << csv
    << "' skip 1 using 1:2:4 with points pt 5 ps " << ps << " palette\nunset multiplot\n";
  render_figure(stem, s.str());
}

} // namespace mfstab::figures
