#include "mfstab/band_path.hpp"

#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

BandPath band_path(const StateAnalyser<2>& analyser, const Mat<2>& F, int points_per_leg) {
  if (points_per_leg < 2 || points_per_leg > 100000)
    throw InvalidInput("points per leg = " + std::to_string(points_per_leg) +
                       ": allowed 2 to 100000");
  const DiscretisationSpec& spec = analyser.spec();
  const double kz = M_PI / spec.spacing;
  const Vec<2> corners[5] = {Vec<2>(0, 0), Vec<2>(kz, 0), Vec<2>(kz, kz), Vec<2>(0, kz),
                             Vec<2>(0, 0)};
  const char* names[5] = {"G", "X", "M", "Y", "G"};
  const bool hermitian = spec.kernel.frame == KernelFrame::lagrangian;
  BandPath path;
  double s = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    path.ticks.emplace_back(s, names[leg]);
    const double len = (corners[leg + 1] - corners[leg]).norm() / kz;
    for (int p = (leg == 0 ? 0 : 1); p <= points_per_leg; ++p) {
      const double t = double(p) / points_per_leg;
      Vec<2> k = corners[leg] + t * (corners[leg + 1] - corners[leg]);
      if (k.norm() == 0.0) k = 1e-6 * (corners[1] - corners[0]); // avoid k = 0 exactly
      const std::vector<std::complex<double>> mu =
          lapack_eigenvalues(analyser.matrix(F, k), hermitian);
      BandSample b;
      b.s = s + t * len;
      b.k = k;
      b.omega2 = {mu[0] / analyser.mass(), mu[1] / analyser.mass()};
      std::sort(b.omega2.begin(), b.omega2.end(),
                [](auto a, auto c) { return a.real() < c.real(); });
      for (auto m : b.omega2)
        b.growth = std::max(b.growth, growth_rate(m));
      path.samples.push_back(b);
    }
    s += len;
  }
  path.ticks.emplace_back(s, names[4]);
  return path;
}

} // namespace mfstab
