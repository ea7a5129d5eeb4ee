// Shared helpers for the tests: seeded random deformations and lattices.
#pragma once

#include "mfstab/arrangement.hpp"
#include "mfstab/types.hpp"

#include <random>

namespace mfstab::test {

/// A random deformation gradient near the identity with det F > 0 (seeded).
inline Mat3 random_deformation(std::mt19937& rng, double amplitude = 0.3) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Mat3 F;
  do {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        F(i, j) = (i == j ? 1.0 : 0.0) + u(rng);
  } while (F.determinant() < 0.3);
  return F;
}

/// A free triangulated block whose interior nodes are displaced randomly by up to `jitter` h.
inline SimplexMesh<2> perturbed_mesh(int n, double h, double jitter, unsigned seed) {
  SimplexMesh<2> mesh = make_triangulated_lattice_mesh(n, n, h, false);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * h, jitter * h);
  for (Vec<2>& x : mesh.nodes) {
    const bool boundary =
        x(0) < 1e-12 || x(1) < 1e-12 || x(0) > n * h - 1e-12 || x(1) > n * h - 1e-12;
    if (!boundary) x += Vec<2>(u(rng), u(rng));
  }
  return mesh;
}

} // namespace mfstab::test
