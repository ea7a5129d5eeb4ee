// The audit's cost against the run's: a plate pull of about 10,000 quadrature points (60 x 50
// cells, triangles: 3111 particles and 6000 stress points), 2000 steps with 100 output frames (one
// every 20 steps), then its audit
// (clustering, analysis, reading and writing frames), fresh and again from the cache. Prints the
// absolute times and the ratios audit / run, wall and processor time (the target: under 10 %).
//   build/tests/bench/mfstab_bench_audit [output folder]
#include "mfstab/audit.hpp"
#include "mfstab/in_run_audit.hpp"
#include "mfstab/twin_check.hpp"

#include <cstdio>
#include <ctime>
#include <filesystem>

using namespace mfstab;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "out/bench_audit";
  std::filesystem::remove_all(dir);
  Scene scene = Scene::from_string(R"([scene]
kind = "plate"
dimension = 2
[discretisation]
arrangement = "triangles"
[material]
name = "neo-hookean"
mu = 1.0
lame_lambda = 0.2
[plate]
cells1 = 60
cells2 = 50
pull_velocity = 0.5
velocity_noise = 1.0e-6
[run]
end_time = 2.9e-2
output_every = 20
)",
                                   "<bench>");
  RunOptions o;
  o.output_dir = dir;
  const std::clock_t c0 = std::clock();
  const RunResult r = run_scene_with_audit(std::move(scene), o, checked_solver_kinds());
  const double run_cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double run_s = r.summary["timing"]["wall_s_this_session"].get<double>();
  const long steps = r.summary["steps"].get<long>();
  // wall times (what a user waits; the audit uses every core, the run one) and processor times
  // (summed over threads: the cost, and a figure that a loaded machine disturbs less)
  std::printf("run: %ld steps, wall %.3f s, processor %.3f s (%ld thread)\n", steps, run_s, run_cpu,
              r.summary["threads"].get<long>());
  for (int pass = 0; pass < 4; ++pass) {
    const std::clock_t a0 = std::clock();
    const RunAudit a = audit_run(dir, checked_solver_kinds(), AuditOptions{});
    const double cpu = double(std::clock() - a0) / CLOCKS_PER_SEC;
    const auto& t = a.report["timing"];
    const auto& c = a.report["clusters"];
    std::printf(
        "audit %s: %zu frames x %ld points, %ld distinct states (%ld analysed); read %.3f s, "
        "analysis %.3f s, write %.3f s, cache %.3f s; wall %.3f s = %.1f %% of the run's, "
        "processor %.3f s = %.1f %% of the run's\n",
        pass == 0 ? "fresh     " : "from cache", a.report["frames"].size(),
        a.report["points_per_frame"].get<long>(), c["distinct_states"].get<long>(),
        c["analysed"].get<long>(), t["read_s"].get<double>(), t["analysis_s"].get<double>(),
        t["write_s"].get<double>(), t["cache_s"].get<double>(), t["total_s"].get<double>(),
        100.0 * t["total_s"].get<double>() / run_s, cpu, 100.0 * cpu / run_cpu);
  }
  return 0;
}
