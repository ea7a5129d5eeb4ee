// Dispersion branches of one state along the path G - X - M - Y - G of the square lattice's
// Brillouin zone, G = (0, 0), X = (pi/h, 0), M = (pi/h, pi/h), Y = (0, pi/h): at each sample the
// two eigenvalues omega^2 = mu / (rho0 V0) of D(k) (eq. 9), sorted by real part, and the larger
// growth rate Im omega = sqrt((|omega^2| - Re omega^2) / 2) (growth_rate.hpp). At G, where D = 0,
// k = 1e-6 (X - G) stands in for k = 0.
//
//   const StateAnalyser<2> analyser(spec, material);
//   const BandPath path = band_path(analyser, plane_stretch(1.2, 1.0), 60);
#pragma once

#include "mfstab/stability.hpp"

#include <array>
#include <complex>
#include <string>
#include <utility>
#include <vector>

namespace mfstab {

struct BandSample {
  double s = 0.0;                                  // arc length along the path, in pi/h
  Vec<2> k = Vec<2>::Zero();                       // rad/m
  std::array<std::complex<double>, 2> omega2 = {}; // rad^2/s^2, ascending real part
  double growth = 0.0;                             // 1/s
};

struct BandPath {
  std::vector<BandSample> samples;
  std::vector<std::pair<double, std::string>> ticks; // (s, corner name) for plots
};

/// points_per_leg samples per leg (>= 2; the corners shared by two legs once).
BandPath band_path(const StateAnalyser<2>& analyser, const Mat<2>& F, int points_per_leg);

} // namespace mfstab
