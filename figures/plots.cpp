#include "plots.hpp"

#include <gnuplot-iostream.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace mfstab::figures {

namespace {

// Runs `body` once per terminal (PNG, SVG) into temporary files, then renames them into place, and
// saves the script (PNG variant) as <stem>.gp.
void render(const std::string& stem, const std::string& body) {
  const std::string pid = std::to_string(::getpid());
  const struct {
    const char* ext;
    const char* terminal;
  } outputs[] = {{".png", "pngcairo size 900,800 font 'Sans,12'"},
                 {".svg", "svg size 900,800 font 'Sans,12' background '#ffffff'"}};
  for (const auto& o : outputs) {
    const std::string tmp = stem + o.ext + ".tmp." + pid;
    std::ostringstream script;
    script << "set terminal " << o.terminal << "\nset output '" << tmp << "'\n"
           << body << "\nunset output\n";
    {
      Gnuplot gp("gnuplot -persist 2>&1");
      gp << script.str();
      gp << "exit\n";
    } // waits for gnuplot to finish
    std::ifstream check(tmp);
    if (!check.good()) throw std::runtime_error("gnuplot did not write '" + tmp + "'");
    if (std::rename(tmp.c_str(), (stem + o.ext).c_str()) != 0)
      throw std::runtime_error("cannot move '" + tmp + "' into place");
    if (std::string(o.ext) == ".png") {
      const std::string gp_tmp = stem + ".gp.tmp." + pid;
      std::ofstream(gp_tmp) << "# Redraw with: gnuplot " << stem << ".gp\nset terminal "
                            << o.terminal << "\nset output '" << stem << ".png'\n"
                            << body << "\n";
      std::rename(gp_tmp.c_str(), (stem + ".gp").c_str());
    }
  }
}

// CSV input and the title: the start of every script here.
std::string preamble(const std::string& title) {
  return "set datafile separator ','\nset title \"" + title + "\"\n";
}

} // namespace

namespace {

// The verdict image and the boundaries of a panel: a plot command still open for more curves.
std::string domain_plot(const DomainPanel& p, bool equal_aspect, const std::string& extra_setup) {
  std::ostringstream s;
  s << preamble(p.title) << "set xlabel '" << p.xlabel << "'\nset ylabel '" << p.ylabel << "'\n"
    << (equal_aspect ? "set size ratio -1\n" : "")
    << "set autoscale fix\n"
       "set palette defined (0 '#9ed39b', 1 '#cfe8a9', 2 '#f4f4f4', 3 '#b0b0b0')\n"
       "set cbrange [-0.5:3.5]\n"
       "set cbtics ('stable' 0, 'neutral' 1, 'unstable' 2, 'degenerate' 3)\n"
       "set key outside bottom center horizontal\n"
       "code(s) = s eq 'stable' ? 0 : s eq 'neutral' ? 1 : s eq 'unstable' ? 2 : 3\n"
    << extra_setup << "plot '" << p.map_csv
    << "' every ::1 using 1:2:(code(strcol(3))) with image notitle";
  // a boundary file without segments (a map entirely on one side) is not drawn
  if (!p.boundary_csv.empty())
    s << ", \\\n     '" << p.boundary_csv
      << "' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 3 lc rgb '#1b5e20' title "
         "'method boundary'";
  if (!p.exact_boundary_csv.empty())
    s << ", \\\n     '" << p.exact_boundary_csv
      << "' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2 dt 2 lc rgb '#000000' "
         "title 'exact (material) boundary'";
  return s.str();
}

} // namespace

void plot_stable_domain(const DomainPanel& p) {
  render(p.output_stem, domain_plot(p, p.equal_aspect, "") + "\n");
}

void plot_states_over_domain(const DomainPanel& p, const std::string& states_csv, double t_first,
                             double t_last, double x0, double x1, double y0, double y1) {
  const double span = t_last > t_first ? t_last - t_first : 1.0;
  std::ostringstream setup, s;
  setup.precision(12);
  setup << "set xrange [" << x0 << ":" << x1 << "]\nset yrange [" << y0 << ":" << y1 << "]\n"
        << "# time from blue (first frame) to red (last)\nf(t) = (t - " << t_first << ") / " << span
        << "\ncolour(t) = int(255 * f(t)) * 65536 + int(255 * (1 - f(t)))\n";
  s << domain_plot(p, true, setup.str()) << ", \\\n     '" << states_csv
    << "' every ::1 using 3:($7 == 0 ? $4 : 1/0):(colour($1)) with points pt 7 ps 0.8 lc rgb "
       "variable title 'run states (blue: early, red: late)', \\\n     '"
    << states_csv
    << "' every ::1 using 3:($7 == 1 ? $4 : 1/0):(colour($1)) with points pt 2 ps 1.6 lw 2 lc rgb "
       "variable title 'method-only unstable'\n";
  render(p.output_stem, s.str());
}

void plot_boundary_overlay(const OverlayPanel& p) {
  std::ostringstream s;
  s << preamble(p.title) << "set xlabel '" << p.xlabel << "'\nset ylabel '" << p.ylabel << "'\n"
    << (p.equal_aspect ? "set size ratio -1\n" : "")
    << "set autoscale fix\nunset colorbox\n"
       "set palette defined (0 '#dcefd9', 1 '#ffffff')\nset cbrange [0:1]\n"
       "set key outside bottom center horizontal\n"
       "inside(s) = (s eq 'stable' || s eq 'neutral') ? 0 : 1\n"
       "plot '"
    << p.exact_csv
    << "' every ::1 using 1:2:(inside(strcol(3))) with image title 'exact stable domain (shaded)'";
  const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"};
  for (std::size_t i = 0; i < p.boundaries.size(); ++i) {
    const auto& [label, csv] = p.boundaries[i];
    const char* c = colours[i % 6];
    if (csv.empty()) // no boundary: the legend entry only
      s << ", \\\n     NaN with lines lw 3 lc rgb '" << c << "' title '" << label
        << " (no boundary)' noenhanced";
    else
      s << ", \\\n     '" << csv << "' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw "
        << 3 + 2 * (p.boundaries.size() - 1 - i) << " lc rgb '" << c << "' title '" << label
        << "' noenhanced";
  }
  // the exact boundary on top, thin and dashed, so that a method boundary on it stays visible
  if (!p.exact_boundary_csv.empty())
    s << ", \\\n     '" << p.exact_boundary_csv
      << "' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 1.5 dt 2 lc rgb '#000000' "
         "title 'exact (material) boundary'";
  s << "\n";
  render(p.output_stem, s.str());
}

void plot_audit_history(const std::string& csv, const std::string& title,
                        const std::string& output_stem) {
  std::ostringstream s;
  s << preamble(title)
    << "set xlabel 'time (s)'\nset ylabel 'largest growth rate Im(omega) (1/s)'\n"
       "set logscale y\nset y2label 'volume fraction'\nset y2range [0:1]\nset y2tics\n"
       "set ytics nomirror\nset grid\nset key outside bottom center horizontal\nplot '"
    << csv
    << "' every ::1 using 1:($2 > 0 ? $2 : 1/0) with linespoints lw 2 pt 7 title 'largest growth "
       "rate', '"
    << csv << "' every ::1 using 1:3 axes x1y2 with lines lw 2 dt 2 title 'unstable fraction', '"
    << csv
    << "' every ::1 using 1:4 axes x1y2 with lines lw 2 title 'method-only unstable fraction'\n";
  render(output_stem, s.str());
}

void plot_advice(const std::string& csv, int cost_column, int coverage_column,
                 const std::string& front_csv, double rec_cost, double rec_coverage,
                 const std::string& title, const std::string& output_stem) {
  std::ostringstream s;
  s.precision(12);
  const std::string x = std::to_string(cost_column), y = std::to_string(coverage_column);
  // column 3: kernel; the last column (16): 1 for spurious soft modes
  auto series = [&](const std::string& kernel, int soft, const char* style,
                    const std::string& name) {
    return "'" + csv + "' every ::1 using " + x + ":(strcol(3) eq '" + kernel +
           "' && $16 == " + std::to_string(soft) + " ? $" + y + " : 1/0) with points " + style +
           " title '" + name + "'";
  };
  s << preamble(title)
    << "set xlabel 'cost per particle-step (s)'\nset ylabel 'stable coverage of the range'\n"
       "set logscale x\nset format x '10^{%T}'\nset yrange [-0.05:1.05]\nset grid\n"
       "set key outside bottom center horizontal\nplot "
    << series("lagrangian", 0, "pt 7 ps 0.9 lc rgb '#1b9e77'", "Lagrangian") << ", \\\n     "
    << series("lagrangian", 1, "pt 6 ps 0.9 lc rgb '#1b9e77'", "Lagrangian, spurious soft modes")
    << ", \\\n     " << series("eulerian", 0, "pt 5 ps 0.8 lc rgb '#d95f02'", "Eulerian")
    << ", \\\n     "
    << series("eulerian", 1, "pt 4 ps 0.8 lc rgb '#d95f02'", "Eulerian, spurious soft modes")
    << ", \\\n     '" << front_csv
    << "' every ::1 using 1:2 with steps lw 2 lc rgb '#444444' title 'Pareto front', \\\n     "
       "'-' using 1:2 with points pt 6 ps 3 lw 3 lc rgb '#7570b3' title 'recommended'\n"
    << rec_cost << "," << rec_coverage << "\ne\n";
  render(output_stem, s.str());
}

void plot_domain_comparison(const std::string& title, const std::string& background_csv,
                            const std::vector<BoundaryCurve>& curves,
                            const std::string& output_stem) {
  std::ostringstream s;
  s << preamble(title)
    << "set xlabel 'lambda_1'\nset ylabel 'lambda_2'\nset size ratio -1\nset autoscale fix\n"
       "set palette defined (0 '#9ed39b', 1 '#cfe8a9', 2 '#f4f4f4', 3 '#b0b0b0')\n"
       "set cbrange [-0.5:3.5]\n"
       "set cbtics ('stable' 0, 'neutral' 1, 'unstable' 2, 'degenerate' 3)\n"
       "set key outside bottom center vertical maxrows 3\n"
       "code(s) = s eq 'stable' ? 0 : s eq 'neutral' ? 1 : s eq 'unstable' ? 2 : 3\n"
       "plot '"
    << background_csv << "' every ::1 using 1:2:(code(strcol(3))) with image notitle";
  for (const BoundaryCurve& c : curves)
    if (!c.csv.empty())
      s << ", \\\n     '" << c.csv
        << "' every ::1 using 1:2:($3-$1):($4-$2) with vectors nohead lw 2.5 dt " << c.dash
        << " lc rgb '" << c.colour << "' title '" << c.title << "'";
  s << "\n";
  render(output_stem, s.str());
}

void plot_dispersion_branches(const std::string& csv, const std::string& title,
                              const std::vector<std::pair<double, std::string>>& ticks,
                              const std::string& output_stem) {
  std::ostringstream s;
  s << preamble(title)
    << "set xlabel 'path through the Brillouin zone'\n"
       "set ylabel 'Re(omega^2) (rad^2/s^2)'\nset y2label 'growth rate Im(omega) (1/s)'\n"
       "set y2tics\nset ytics nomirror\nset grid xtics\nset key top left\n"
       "set xtics (";
  for (std::size_t i = 0; i < ticks.size(); ++i)
    s << (i ? ", " : "") << "'" << ticks[i].second << "' " << ticks[i].first;
  s << ")\n"
       "plot '"
    << csv
    << "' every ::1 using 1:4 with lines lw 2 title 'branch 1', \\\n"
       "     '"
    << csv
    << "' every ::1 using 1:5 with lines lw 2 title 'branch 2', \\\n"
       "     '"
    << csv << "' every ::1 using 1:8 axes x1y2 with lines lw 2 dt 2 title 'growth rate'\n";
  render(output_stem, s.str());
}

void plot_pareto(const std::string& csv, int x_column, int y_column, int group_column,
                 const std::vector<std::string>& groups, const std::string& front_csv,
                 const std::string& title, const std::string& xlabel, const std::string& ylabel,
                 const std::string& output_stem) {
  std::ostringstream s;
  s << preamble(title) << "set xlabel '" << xlabel << "'\nset ylabel '" << ylabel
    << "'\n"
       "set logscale xy\nset grid\nset key outside bottom center horizontal\nplot ";
  const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const char* c = colours[g % 5];
    s << (g ? ", \\\n     " : "") << "'" << csv << "' every ::1 using " << x_column << ":(strcol("
      << group_column << ") eq '" << groups[g] << "' ? $" << y_column
      << " : 1/0) with points pt 7 ps 0.8 lc rgb '" << c << "' title '" << groups[g] << "', '"
      << front_csv << "' every ::1 using " << x_column << ":(strcol(" << group_column << ") eq '"
      << groups[g] << "' ? $" << y_column << " : 1/0) with lines lw 2 lc rgb '" << c << "' title '"
      << groups[g] << " Pareto front'";
  }
  s << "\n";
  render(output_stem, s.str());
}

void render_figure(const std::string& output_stem, const std::string& body) {
  render(output_stem, body);
}

} // namespace mfstab::figures
