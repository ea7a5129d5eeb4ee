// Speed of the finite-body mode analysis (a benchmark: it prints, it asserts nothing).
// Run: ./build/tests/bench/mfstab_bench_modes [cells per side ...]
// The 10 lowest modes of a free, triangulated square lattice (stress points by the finite-element
// mapping, Lagrangian kernel, R0/h = 2): assembly, factorisation and ARPACK times.
#include "mfstab/arrangement.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/timing.hpp"

#include <cstdio>
#include <cstdlib>

using namespace mfstab;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i)
    sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {50, 100, 200};
  for (int n : sizes) {
    const InternalForce<2> force(
        make_lattice(Arrangement::triangles, n, n, 1e-3, Integration::stress_points, false),
        KernelSettings{}, PaperHyperelastic{});
    ModesOptions o;
    o.modes = 10;
    o.solver = ModesOptions::Solver::arpack;
    const auto t0 = Clock::now();
    const ModesResult<2> r = lowest_modes<2>(
        force, homogeneous_configuration(force.model(), Mat<2>(Mat<2>::Identity())), 1000.0, {}, o);
    const double total = seconds_since(t0);
    std::printf(
        "%7zu particles (%4d x %4d cells): %8.2f s total, assembly %7.2f s, factorisation %7.2f s, "
        "ARPACK %6.2f s; %s, %d zero modes (target: 100000 particles < 60 s)\n",
        force.model().num_particles(), n, n, total, r.assembly_seconds, r.factor_seconds,
        r.eigen_seconds, to_string(r.verdict).c_str(), r.zero);
  }
  return 0;
}
