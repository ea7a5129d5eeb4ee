#include "mfstab/patch_prediction.hpp"

#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"

#include <cmath>
#include <vector>

namespace mfstab {

template <int dim>
PatchPrediction<dim> predict_patch(const DiscretisationSpec& spec, const Material& material,
                                   const Mat<dim>& F, long cells, const PatchSeedChoice& choice) {
  const StateAnalyser<dim> analyser(spec, material);
  PatchPrediction<dim> p;
  p.zone = analyser.analyse(F);
  p.mass = analyser.mass();
  const bool hermitian = spec.kernel.frame == KernelFrame::lagrangian;
  std::vector<PatchMode<dim>> modes;
  if (p.zone.verdict != Verdict::degenerate) {
    const double dk = 2.0 * M_PI / (cells * spec.spacing);
    const long lo = -(cells - 1) / 2, hi = cells / 2;
    for (long i = lo; i <= hi; ++i)
      for (long j = (dim >= 2 ? lo : 0); j <= (dim >= 2 ? hi : 0); ++j) {
        if (i == 0 && j == 0) continue;
        Vec<dim> k;
        k(0) = i * dk;
        if constexpr (dim >= 2) k(1) = j * dk;
        const ComplexMat<dim> D = analyser.matrix(F, k);
        const auto mu = small_eigenvalues<dim>(D, hermitian);
        for (const auto& m : mu)
          modes.push_back({k, m, small_eigenvector<dim>(D, m), growth_rate(m, p.mass)});
      }
  }
  if (choice.by_index) {
    Vec<dim> k;
    k(0) = 2.0 * M_PI * choice.m1 / (cells * spec.spacing);
    if constexpr (dim >= 2) k(1) = 2.0 * M_PI * choice.m2 / (cells * spec.spacing);
    const ComplexMat<dim> D = analyser.matrix(F, k);
    const auto mu = small_eigenvalues<dim>(D, hermitian);
    p.seeded = {k, mu[0], small_eigenvector<dim>(D, mu[0]), growth_rate(mu[0], p.mass)};
  } else if (!modes.empty()) { // fastest growing, or else the softest (smallest Re omega^2)
    p.seeded = modes[0];
    for (const PatchMode<dim>& m : modes)
      if (m.growth > p.seeded.growth ||
          (p.seeded.growth == 0.0 && m.growth == 0.0 && m.mu.real() < p.seeded.mu.real()))
        p.seeded = m;
  }
  for (const PatchMode<dim>& m : modes)
    p.fastest_patch = std::max(p.fastest_patch, m.growth);
  p.growth_rate = choice.noise ? p.fastest_patch : p.seeded.growth;
  // unstable if that rate exceeds the verdict tolerance: |Im mu| or -Re mu above 1e-6 mu0 V0 |k|^2
  p.unstable = p.growth_rate > 0.0 && p.zone.verdict == Verdict::unstable;
  return p;
}

template PatchPrediction<1> predict_patch<1>(const DiscretisationSpec&, const Material&,
                                             const Mat<1>&, long, const PatchSeedChoice&);
template PatchPrediction<2> predict_patch<2>(const DiscretisationSpec&, const Material&,
                                             const Mat<2>&, long, const PatchSeedChoice&);

} // namespace mfstab
