// Speed of the dispersion module (a benchmark, not a test: it prints, it asserts nothing).
// Run: ./build/tests/bench/mfstab_bench_dispersion [threads]
// Prints absolute times and ratios between configurations measured in the same run.
#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/stability_map.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace mfstab;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

DiscretisationSpec spec(KernelFrame frame, Integration integ) {
  DiscretisationSpec s;
  s.kernel.frame = frame;
  s.integration = integ;
  return s;
}

double per_state(const StateAnalyser<2>& an, int repeats) {
  Mat<2> F = Mat<2>::Zero();
  const double t0 = now();
  for (int r = 0; r < repeats; ++r) {
    F(0, 0) = 0.8 + 0.4 * r / repeats;
    F(1, 1) = 1.1;
    volatile double sink = an.analyse(F).min_normalised;
    (void)sink;
  }
  return (now() - t0) / repeats;
}

} // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 0;
  const Material mat = PaperHyperelastic{};
  MapRequest req;
  req.lambda1 = {0.5, 3.0, 201};
  req.lambda2 = {0.5, 3.0, 201};
  req.threads = threads;

  const StateAnalyser<2> lag(spec(KernelFrame::lagrangian, Integration::stress_points), mat);
  double t0 = now();
  const StabilityMap ml = compute_map(req, [&](const Mat<2>& F) { return lag.analyse(F); });
  const double t_lag = now() - t0;
  t0 = now();
  const StabilityMap me =
      compute_map(req, [&](const Mat<2>& F) { return exact_state<2>(mat, 1000.0, F); });
  const double t_exact = now() - t0;
  std::printf("201 x 201 maps with boundary (threads %d):\n", threads);
  std::printf("  Lagrangian stress points : %8.3f s  (%6.2f us/state)\n", t_lag,
              1e6 * t_lag / 40401);
  std::printf("  exact material           : %8.3f s  (%6.2f us/state)\n", t_exact,
              1e6 * t_exact / 40401);
  std::printf("  both panels              : %8.3f s  (target < 1 s)\n", t_lag + t_exact);
  std::printf("  misclassified area       : %g\n", misclassified_area(ml, me));

  std::printf("one state, full-zone analysis (single thread):\n");
  const double lag_fast = per_state(lag, 2000);
  StabilityOptions no_symmetry;
  no_symmetry.use_symmetry = false;
  const StateAnalyser<2> lag_half(spec(KernelFrame::lagrangian, Integration::stress_points), mat,
                                  no_symmetry);
  const double lag_half_t = per_state(lag_half, 2000);
  StabilityOptions general;
  general.fast_path = false;
  const StateAnalyser<2> lag_gen(spec(KernelFrame::lagrangian, Integration::stress_points), mat,
                                 general);
  const double lag_general = per_state(lag_gen, 50);
  const StateAnalyser<2> eul(spec(KernelFrame::eulerian, Integration::stress_points), mat);
  const double eul_sp = per_state(eul, 200);
  const StateAnalyser<2> eul_nodal(spec(KernelFrame::eulerian, Integration::nodal), mat);
  const double eul_nd = per_state(eul_nodal, 200);
  std::printf("  Lagrangian, closed form      : %9.1f us (quarter zone by mirror symmetry)\n",
              1e6 * lag_fast);
  std::printf("  Lagrangian, half zone        : %9.1f us (%.2fx the quarter zone)\n",
              1e6 * lag_half_t, lag_half_t / lag_fast);
  std::printf("  Lagrangian, AD + LAPACK      : %9.1f us  (%.0fx the closed form)\n",
              1e6 * lag_general, lag_general / lag_fast);
  std::printf("  Eulerian stress points (AD)  : %9.1f us  (target < 2000 us)\n", 1e6 * eul_sp);
  std::printf("  Eulerian nodal (AD)          : %9.1f us  (%.2fx stress points)\n", 1e6 * eul_nd,
              eul_nd / eul_sp);
  // Per wave vector: D(k) and its eigenvalues.
  {
    const Mat<2> F = plane_stretch(1.1, 0.9);
    const DiscretisationSpec sl = spec(KernelFrame::lagrangian, Integration::stress_points);
    const LagrangianSymbol<2> sym(sl);
    const std::vector<Tensor4<3>> A = sym.tangents(mat, F);
    const DiscretisationSpec se = spec(KernelFrame::eulerian, Integration::stress_points);
    const auto blocks = stiffness_blocks<2>(se, mat, F);
    const int n = 20000;
    double sink = 0.0, t0 = now();
    for (int i = 0; i < n; ++i)
      sink += small_eigenvalues<2>(sym.matrix(A, Vec<2>(100.0 + i, 700.0)), true)[0].real();
    const double t_lag = (now() - t0) / n;
    t0 = now();
    for (int i = 0; i < n; ++i)
      sink += small_eigenvalues<2>(dispersion_matrix<2>(blocks, Vec<2>(100.0 + i, 700.0)), false)[0]
                  .real();
    const double t_eul = (now() - t0) / n;
    std::printf("per wave vector (D(k) and its eigenvalues):\n  Lagrangian closed form (beta on "
                "the fly): %6.2f us\n"
                "  Eulerian, %zu blocks: %6.2f us%s\n",
                1e6 * t_lag, blocks.size(), 1e6 * t_eul, sink == 1.2345 ? " " : "");
  }
  // No more model than the question needs: the unit cell (Bloch analysis) against the finite
  // periodic patch whose dense spectrum holds the same eigenvalues at its commensurate k.
  std::printf(
      "unit cell against a finite periodic patch (Lagrangian, stress points, one state):\n");
  for (int cells : {8, 16}) {
    DiscretisationSpec s = spec(KernelFrame::lagrangian, Integration::stress_points);
    const InternalForce<2> force(periodic_patch<2>(s, cells), s.kernel, mat);
    ModesOptions o;
    o.modes = 10;
    o.solver = ModesOptions::Solver::dense;
    const double t0 = now();
    const ModesResult<2> r = lowest_modes<2>(
        force, homogeneous_configuration(force.model(), plane_stretch(1.1, 0.9)), s.density, {}, o);
    const double patch = now() - t0;
    std::printf("  %2d x %2d patch, dense LAPACK : %9.1f ms (%.0fx the unit cell's %0.1f us; %s)\n",
                cells, cells, 1e3 * patch, patch / lag_fast, 1e6 * lag_fast,
                to_string(r.verdict).c_str());
  }
  // 3D states (the analyser built once, as in a map; its construction timed apart).
  std::printf("3D, one state (single thread; construction of the analyser apart):\n");
  for (int ks : {8, 16}) {
    for (Arrangement arr : {Arrangement::centre, Arrangement::tetrahedra})
      for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian}) {
        if (frame == KernelFrame::eulerian && ks == 16) continue;
        DiscretisationSpec s = spec(frame, Integration::stress_points);
        s.dim = 3;
        s.arrangement = arr;
        StabilityOptions o;
        o.k_samples = ks;
        double t0 = now();
        const StateAnalyser<3> an(s, mat, o);
        const double build = now() - t0;
        const int repeats = frame == KernelFrame::lagrangian ? 50 : 3;
        t0 = now();
        for (int r = 0; r < repeats; ++r) {
          const Mat<3> F = Vec<3>(0.9 + 0.2 * r / repeats, 1.05, 0.98).asDiagonal();
          volatile double sink = an.analyse(F).min_normalised;
          (void)sink;
        }
        const double t = (now() - t0) / repeats;
        std::printf("  %-10s %-10s k-samples %2d (%5zu k): %9.2f ms per state (target %s), "
                    "analyser built in %7.1f ms\n",
                    to_string(frame).c_str(), to_string(arr).c_str(), ks, an.samples().size(),
                    1e3 * t, frame == KernelFrame::lagrangian ? "2 ms" : "30 ms", 1e3 * build);
      }
  }
  return 0;
}
