// Speed of the dynamics solver (a benchmark: it prints, it asserts nothing).
// Run: ./build/tests/bench/mfstab_bench_solver [cells]
// Particle-steps per second on a periodic patch (single thread), for several discretisations, with
// ratios to the 2D Lagrangian stress-point case (support ratio 2), the reference case.
#include "mfstab/discretisation.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/timing.hpp"

#include <cstdio>
#include <cstdlib>
#include <random>

using namespace mfstab;

namespace {

double particle_steps_per_second(KernelFrame frame, Integration integ, int cells, int steps,
                                 int threads = 1) {
  DiscretisationSpec spec;
  spec.kernel.frame = frame;
  spec.integration = integ;
  Mat<2> F;
  F << 1.05, 0.0, 0.0, 0.98;
  ParticleSystem<2> sys(
      InternalForce<2>(periodic_patch<2>(spec, cells), spec.kernel, PaperHyperelastic{}),
      spec.density, F);
  sys.set_threads(threads);
  LeapfrogState s;
  s.x = sys.homogeneous_positions();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-9, 1e-9);
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    s.x(i) += u(rng);
  s.v = Eigen::VectorXd::Zero(s.x.size());
  const Leapfrog lf(2e-7);
  lf.start(sys, s);
  const auto t0 = Clock::now();
  for (int n = 0; n < steps; ++n)
    lf.advance(sys, s);
  const double wall = seconds_since(t0);
  return double(sys.force().model().num_particles()) * steps / wall;
}

} // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 64;
  std::printf(
      "periodic patch %d x %d particles, integration only (no output), one thread unless stated\n",
      cells, cells);
  const double ref =
      particle_steps_per_second(KernelFrame::lagrangian, Integration::stress_points, cells, 200);
  std::printf("  Lagrangian, stress points : %10.3g particle-steps/s (target >= 1e6 per core)\n",
              ref);
  const double two =
      particle_steps_per_second(KernelFrame::lagrangian, Integration::stress_points, cells, 200, 2);
  std::printf(
      "  the same on 2 threads     : %10.3g particle-steps/s (%.2fx, bit-identical forces)\n", two,
      two / ref);
  const double ln =
      particle_steps_per_second(KernelFrame::lagrangian, Integration::nodal, cells, 200);
  std::printf("  Lagrangian, nodal         : %10.3g particle-steps/s (%.2fx)\n", ln, ln / ref);
  const double es =
      particle_steps_per_second(KernelFrame::eulerian, Integration::stress_points, cells, 20);
  std::printf("  Eulerian, stress points   : %10.3g particle-steps/s (%.3fx)\n", es, es / ref);
  const double en = particle_steps_per_second(KernelFrame::eulerian, Integration::nodal, cells, 20);
  std::printf("  Eulerian, nodal           : %10.3g particle-steps/s (%.3fx)\n", en, en / ref);
  return 0;
}
