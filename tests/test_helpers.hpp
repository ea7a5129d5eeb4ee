// Shared helpers for the tests: seeded random deformations and lattices.
#pragma once

#include "mfstab/arrangement.hpp"
#include "mfstab/particle_model.hpp"
#include "mfstab/run.hpp"
#include "mfstab/types.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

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

/// A periodic n x n triangular lattice of spacing a (bond along x), deformed by F; its cell in box.
inline std::vector<Vec<2>> triangular_lattice(int n, double a, const Mat<2>& F,
                                              PeriodicBox<2>& box) {
  const Vec<2> a1(a, 0.0), a2(0.5 * a, 0.5 * std::sqrt(3.0) * a);
  std::vector<Vec<2>> x;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      x.push_back(F * (i * a1 + j * a2));
  box.cell.col(0) = F * (n * a1);
  box.cell.col(1) = F * (n * a2);
  box.periodic = {true, true};
  return x;
}

/// An empty temporary folder name for one test (removed if it exists), unique to this process.
inline std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("mfstab_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

/// A file's bytes.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A 2D periodic patch of the kernel at the stretch (l1, l2), no VTK output; `extra` adds
/// [discretisation] keys.
inline Scene patch(const std::string& kernel, double l1, double l2, const std::string& extra = "") {
  return Scene::from_string("[scene]\nkind = \"periodic_patch\"\ndimension = 2\n"
                            "[discretisation]\nkernel = \"" +
                                kernel + "\"\n" + extra + "[state]\nlambda1 = " +
                                std::to_string(l1) + "\nlambda2 = " + std::to_string(l2) +
                                "\n"
                                "[run]\nvtk = false\noutput_every = 100\n",
                            "patch");
}

/// The scene with the overrides `sets`, run by `kinds` into a fresh temporary folder `name`.
inline RunResult run_fresh(Scene s, const std::string& name, const std::vector<std::string>& sets,
                           const SceneKinds& kinds) {
  for (const auto& a : sets)
    s.set(a);
  RunOptions o;
  o.output_dir = temp_dir(name);
  o.resume = false;
  return run_scene(std::move(s), o, kinds);
}

} // namespace mfstab::test
