// The 2D table of kernel options (kernel x gradient x quadrature x arrangement x weight x
// support) that tests/core/test_option_combinations.cpp, test_option_predictions.cpp and
// test_force_paths.cpp run over; the Eulerian kernel with SPH gradients, which the solver refuses,
// is left out.
#pragma once

#include "mfstab/discretisation.hpp"

#include <string>
#include <vector>

namespace mfstab::test {

struct Combination {
  KernelFrame frame;
  GradientKind gradient;
  Integration integration;
  Arrangement arrangement;
  WeightKind weight;
  double support;
  DiscretisationSpec spec() const {
    DiscretisationSpec s;
    s.dim = 2;
    s.kernel.frame = frame;
    s.kernel.gradient = gradient;
    s.kernel.weight = weight;
    s.kernel.support_ratio = support;
    s.integration = integration;
    s.arrangement = arrangement;
    return s;
  }
  std::string name() const {
    return to_string(frame) + "/" + to_string(gradient) + "/" + to_string(integration) + "/" +
           to_string(arrangement) + "/" + to_string(weight) + "/R0=" + num(support) + "h";
  }
};

/// The whole table; the Eulerian kernel with SPH gradients is refused (tested separately).
inline std::vector<Combination> all_combinations(const std::vector<double>& supports,
                                                 const std::vector<WeightKind>& weights) {
  std::vector<Combination> out;
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (GradientKind g : {GradientKind::corrected, GradientKind::shepard, GradientKind::sph})
      for (Integration integ : {Integration::nodal, Integration::stress_points})
        for (Arrangement arr : {Arrangement::centre, Arrangement::triangles})
          for (WeightKind w : weights)
            for (double R : supports) {
              if (frame == KernelFrame::eulerian && g == GradientKind::sph) continue;
              out.push_back({frame, g, integ, arr, w, R});
            }
  return out;
}

} // namespace mfstab::test
