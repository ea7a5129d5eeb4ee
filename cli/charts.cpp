// mfstab charts: what each bit of accuracy costs.
//   (1) stable-domain boundary error against CPU time, for the Lagrangian and Eulerian kernels, as
//   the
//       stretch grid, the Brillouin-zone sampling and the bisection tolerance vary (tolerance 1 =
//       no bisection: crossings at the grid-edge midpoints, the uniform-grid alternative), against
//       a reference boundary computed at high resolution;
//   (2) solver accuracy against CPU time: the bar's wave speed against the continuum, as the pulse
//       width in particle spacings (the particle count), the quadrature and the support ratio vary.
// Each chart: a CSV of every configuration, a CSV of its Pareto front, a JSON sidecar, PNG and SVG.
#include "charts.hpp"
#include "progress.hpp"

#include "output.hpp"
#include "plots.hpp"

#include "mfstab/run.hpp"
#include "mfstab/solver_scene_kinds.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

struct Point {
  std::string group, label;
  double wall = 0, cpu = 0, error = 0, error_max = 0;
  std::string row; // the CSV row
};

// Rows not dominated in (cpu, error), by increasing cpu.
std::vector<const Point*> pareto(const std::vector<Point>& pts, const std::string& group) {
  std::vector<const Point*> g;
  for (const Point& p : pts)
    if (p.group == group) g.push_back(&p);
  std::sort(g.begin(), g.end(), [](const Point* a, const Point* b) { return a->cpu < b->cpu; });
  std::vector<const Point*> front;
  double best = INFINITY;
  for (const Point* p : g)
    if (p->error < best) best = p->error, front.push_back(p);
  return front;
}

struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_s() const { return seconds_since(wall); }
  double cpu_s() const { return double(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

void write_chart(const std::string& dir, const std::string& name, const std::string& header,
                 const std::vector<Point>& pts, const std::vector<std::string>& groups, int x_col,
                 int y_col, const std::string& title, const std::string& ylabel,
                 nlohmann::json sidecar, double target) {
  std::string all = header + "\n", front = header + "\n";
  for (const Point& p : pts)
    all += p.row + "\n";
  nlohmann::json cheapest;
  for (const std::string& g : groups) {
    for (const Point* p : pareto(pts, g))
      front += p->row + "\n";
    for (const Point* p : pareto(pts, g))
      if (p->error <= target) {
        cheapest[g] = {{"setting", p->label}, {"cpu_s", p->cpu}, {"error", p->error}};
        break;
      }
  }
  const std::string data = dir + "/data/" + name;
  write_file_atomically(data + ".csv", all);
  write_file_atomically(data + "_front.csv", front);
  sidecar["target_error"] = target;
  sidecar["cheapest_reaching_target"] = cheapest;
  write_file_atomically(data + ".json", sidecar.dump(2) + "\n");
  figures::plot_pareto(data + ".csv", x_col, y_col, 1, groups, data + "_front.csv", title,
                       "CPU time (s)", ylabel, dir + "/" + name);
  std::cout << name << ": " << pts.size() << " configurations; cheapest reaching " << fmt(target)
            << ": " << cheapest.dump() << "\n";
}

void boundary_chart(const std::string& dir, bool quick, int threads, nlohmann::json base) {
  const Material material = PaperHyperelastic{};
  const std::string header =
      "kernel,grid,k_samples,tolerance,wall_s,cpu_s,error_mean,error_max,states";
  std::vector<Point> pts;
  struct Case {
    std::string kernel;
    double lo, hi;
    int ref_grid, ref_k;
    double ref_tol;
    std::vector<int> grids, ks;
    std::vector<double> tols;
  };
  std::vector<Case> cases = {
      {"lagrangian",
       0.5,
       3.0,
       quick ? 161 : 321,
       32,
       1e-5,
       {11, 21, 41, 81, 161},
       {4, 8, 16, 32},
       {1.0, 0.02, 0.002, 0.0002}},
      {"eulerian", 0.6, 1.4, quick ? 41 : 81, 32, 1e-4, {9, 17, 33}, {8, 16}, {1.0, 0.01, 0.001}}};
  nlohmann::json refs;
  Progress bar("charts: boundary maps computed", 0); // a count, on a terminal only
  for (const Case& c : cases) {
    DiscretisationSpec spec;
    spec.kernel.frame = parse_enum<KernelFrame>(c.kernel, "kernel");
    auto make_request = [&](int n, double tol) {
      return square_request(c.lo, c.hi, n, tol, threads);
    };
    StabilityOptions ref_opt;
    ref_opt.k_samples = c.ref_k;
    const StateAnalyser<2> ref_an(spec, material, ref_opt);
    const Timer tr;
    const StabilityMap ref = compute_map(make_request(c.ref_grid, c.ref_tol),
                                         [&](const Mat<2>& F) { return ref_an.analyse(F); });
    refs[c.kernel] = {{"grid", c.ref_grid},
                      {"k_samples", c.ref_k},
                      {"tolerance", c.ref_tol},
                      {"segments", ref.boundary.size()},
                      {"wall_s", tr.wall_s()}};
    for (int k : c.ks) {
      StabilityOptions o;
      o.k_samples = k;
      const StateAnalyser<2> an(spec, material, o);
      for (int n : c.grids) {
        if (quick && n > 81) continue;
        for (double tol : c.tols) {
          const Timer t;
          const StabilityMap m =
              compute_map(make_request(n, tol), [&](const Mat<2>& F) { return an.analyse(F); });
          Point p;
          p.wall = t.wall_s();
          p.cpu = t.cpu_s();
          std::tie(p.error, p.error_max) = boundary_distance(m.boundary, ref.boundary);
          p.group = c.kernel;
          p.label = "grid " + std::to_string(n) + ", k " + std::to_string(k) + ", tol " + fmt(tol);
          p.row = c.kernel + "," + std::to_string(n) + "," + std::to_string(k) + "," + fmt(tol) +
                  "," + fmt(p.wall) + "," + fmt(p.cpu) + "," + fmt(p.error) + "," +
                  fmt(p.error_max) + "," + std::to_string(n * n);
          pts.push_back(p);
          bar.tick();
        }
      }
    }
  }
  bar.finish();
  base["what"] =
      "stable-domain boundary error (mean symmetric distance to the reference boundary, in lambda) "
      "against CPU time; tolerance 1 = no bisection";
  base["references"] = refs;
  base["windows"] = {{"lagrangian", {0.5, 3.0}}, {"eulerian", {0.6, 1.4}}};
  write_chart(dir, "pareto_boundary", header, pts, {"lagrangian", "eulerian"}, 6, 7,
              "stable-domain boundary: error against CPU time", "mean boundary distance (lambda)",
              base, 1e-3);
}

void solver_chart(const std::string& dir, bool quick, nlohmann::json base) {
  const std::string header =
      "case,width_h,integration,support,wall_s,cpu_s,relative_error,particles";
  std::vector<Point> pts;
  const std::vector<double> widths =
      quick ? std::vector<double>{6, 12} : std::vector<double>{6, 12, 24};
  for (const std::string integ : {"nodal", "stress-points"})
    for (double support : {1.6, 2.0, 3.0})
      for (double w : widths) {
        const int cells = static_cast<int>(30 * w);
        Scene s = Scene::from_string(
            "[scene]\nkind = \"bar\"\ndimension = 1\n[material]\nname = \"neo-hookean\"\n"
            "[run]\nvtk = false\noutput_every = 10\n",
            "bar");
        s.set("discretisation.integration=" + integ);
        s.set("discretisation.support=" + fmt(support));
        s.set("bar.cells=" + std::to_string(cells));
        s.set("pulse.width=" + fmt(w));
        s.set("pulse.centre=0.15");
        RunOptions o;
        o.output_dir = (std::filesystem::temp_directory_path() / "mfstab_chart_bar").string();
        o.resume = false;
        o.overwrite = true; // one scratch folder for every bar of the chart
        const Timer t;
        const RunResult r = run_scene(s, o, solver_scene_kinds());
        Point p;
        p.wall = t.wall_s();
        p.cpu = t.cpu_s();
        p.error = r.summary["relative_error"].get<double>();
        p.group = integ;
        p.label = integ + ", R0/h " + fmt(support) + ", pulse " + fmt(w) + " h";
        p.row = integ + "," + fmt(w) + "," + integ + "," + fmt(support) + "," + fmt(p.wall) + "," +
                fmt(p.cpu) + "," + fmt(p.error) + "," + std::to_string(cells + 1);
        pts.push_back(p);
      }
  base["what"] =
      "1D bar: relative error of the measured wave speed against the continuum, against CPU time, "
      "as the pulse width in spacings (30 widths of bar), quadrature and support ratio vary";
  write_chart(dir, "pareto_solver", header, pts, {"nodal", "stress-points"}, 5, 7,
              "solver: wave-speed error against CPU time", "relative wave-speed error", base, 5e-3);
}

} // namespace

int run_charts(const std::string& dir, bool quick, int threads, int argc, char** argv) {
  std::filesystem::create_directories(dir + "/data");
  nlohmann::json base = provenance(argc, argv);
  base["threads"] = threads;
  boundary_chart(dir, quick, threads, base);
  solver_chart(dir, quick, base);
  return 0;
}

} // namespace mfstab::cli
