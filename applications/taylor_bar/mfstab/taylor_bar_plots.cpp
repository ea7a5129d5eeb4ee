#include "mfstab/taylor_bar_plots.hpp"

#include "plots.hpp"

#include <sstream>

namespace mfstab::figures {

void plot_taylor_sections(const std::vector<std::string>& csvs,
                          const std::vector<std::string>& titles, bool mirror,
                          const std::string& output_stem) {
  std::ostringstream s;
  s << "set datafile separator ','\nset multiplot layout 1," << csvs.size()
    << " title 'Equivalent plastic strain on the mid-section'\n"
       "set size ratio -1\nset xlabel 'x (mm)'\nset ylabel 'z (mm)'\nset xrange [-9:9]\n"
       "set yrange [0:33]\nset cbrange [0:3]\nset palette rgbformulae 33,13,10\nunset key\n";
  for (std::size_t k = 0; k < csvs.size(); ++k) {
    s << "set title '" << titles[k] << "'\nplot '" << csvs[k]
      << "' skip 2 using ($3*1e3):($4*1e3):5 with points pt 7 ps 0.5 palette";
    if (mirror)
      s << ", '" << csvs[k]
        << "' skip 2 using (-$3*1e3):($4*1e3):5 with points pt 7 ps 0.5 palette";
    s << "\n";
  }
  s << "unset multiplot";
  render_figure(output_stem, s.str());
}

void plot_taylor_history(const std::string& csv, double energy_factor, const std::string& title,
                         const std::string& output_stem) {
  // time_series.csv: step,time_s,kinetic_J,stored_J,external_work_J,energy_balance_J,length_m,
  // face_radius_m,max_radius_m,max_eps_p,elastic_J,plastic_work_J,wall_J
  const std::string f = std::to_string(energy_factor);
  std::ostringstream s;
  s << "set datafile separator ','\nset multiplot layout 2,1 title \"" << title << "\"\n"
    << "set key outside right\nset grid\nset xlabel 't (us)'\nset ylabel 'mm'\n"
    << "plot '" << csv << "' skip 1 using ($2*1e6):($7*1e3) with lines lw 2 title 'length', '' "
    << "skip 1 using ($2*1e6):($8*1e3) with lines lw 2 title 'impact-face radius', 21.47 with "
       "lines dt 2 title 'DYNA3D length', 7.03 with lines dt 3 title 'DYNA3D radius'\n"
    << "set ylabel 'J (full bar)'\n"
    << "plot '" << csv << "' skip 1 using ($2*1e6):($3*" << f
    << ") with lines lw 2 title 'kinetic', '' skip 1 using ($2*1e6):($11*" << f
    << ") with lines lw 2 title 'elastic', '' skip 1 using ($2*1e6):($12*" << f
    << ") with lines lw 2 title 'plastic work', '' skip 1 using ($2*1e6):($13*" << f
    << ") with lines title 'wall', '' skip 1 using ($2*1e6):(($3+$4)*" << f
    << ") with lines dt 2 lw 2 title 'total'\nunset multiplot";
  render_figure(output_stem, s.str());
}

void plot_taylor_speed_accuracy(const std::string& csv, const std::string& output_stem) {
  // speed_accuracy.csv: tag,status,particles,quadrature_points,steps,wall_s,particle_steps_per_s,
  // length_error_vs_dyna3d,radius_error_vs_dyna3d (fractions); unfinished runs are left out
  std::ostringstream s;
  s << "set datafile separator ','\nset termoption noenhanced\nset logscale xy\nset grid\n"
    << "set key top right\n"
    << "set title 'Taylor bar: error against DYNA3D (21.47 mm, 7.03 mm) and CPU time'\n"
    << "set xlabel 'wall time of the run (s, 2 cores)'\nset ylabel '|error| (%)'\n"
    << "ok(c) = (strcol(2) eq 'finished') ? c : NaN\n"
    << "plot '" << csv << "' skip 1 using (ok($6)):(abs($8)*100) with points pt 7 ps 1.5 "
    << "title 'final length', '' skip 1 using (ok($6)):(abs($9)*100) with points pt 5 ps 1.5 "
    << "title 'impact-face radius', '' skip 1 using (ok($6)):(abs($9)*100):1 with labels offset "
    << "char 0,1 font ',9' notitle, 1.5 with lines dt 2 title 'length band 1.5 %', 3 with lines "
    << "dt 3 title 'radius band 3 %'";
  render_figure(output_stem, s.str());
}

} // namespace mfstab::figures
