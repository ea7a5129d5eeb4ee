// Scene kind periodic_patch: a few cells of a periodic lattice under the homogeneous stretch
// F = diag(lambda1, lambda2), with a seeded Bloch mode or noise, at rest. The dynamic twin of
// `mfstab point`; the dispersion prediction it is compared with is computed above the solver
// (diagnostics/twin_check.hpp) and handed in as plain data, a PatchSeed and a check (PatchTwin).
//
// Keys: [state] lambda1, lambda2; [patch] cells; [perturbation] kind (bloch | noise), mode
// (fastest | index, with m1, m2: k = 2 pi m / (cells h)), amplitude (in h), seed (noise);
// [run] stop_amplitude (in h): the run ends when the perturbation exceeds it.
// With [material] name = "j2" (2D): the patch in steady plastic flow, its cell stretched at a
// constant rate from F0 = diag(lambda1, lambda2) (plastic_flow.hpp: its keys, its history and why
// the frozen consistent tangent describes its perturbations).
#pragma once

#include "mfstab/plastic_flow.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mfstab {

/// The keys of a periodic_patch scene beyond [discretisation], [material] and [run].
template <int dim>
struct PatchSettings {
  DiscretisationSpec spec;
  Material material;
  Mat<dim> F = Mat<dim>::Identity(); // homogeneous stretch
  long cells = 8;                    // lattice cells per direction
  std::string kind = "bloch";        // bloch | noise
  std::string mode = "fastest";      // fastest | index (m1, m2)
  long m1 = 1, m2 = 0;
  double amplitude = 0.0;             // m, RMS of the seeded perturbation
  long noise_seed = 1;                // of the noise generator
  double stop_amplitude = 0.0;        // m
  std::optional<PlasticFlow> plastic; // material j2: the flow (material is its elastic equivalent)
};

/// Reads and validates the patch's keys (InvalidInput with the key and the allowed range).
template <int dim>
PatchSettings<dim> read_patch_settings(const Scene& s);

/// What the patch takes from the dispersion analysis. Empty k (and g) seed a uniform shift along
/// e1; zero omega_max and growth_rate mean none known.
struct PatchSeed {
  std::vector<double> k;               // rad/m: wave vector of the seeded Bloch mode (dim values)
  std::vector<std::complex<double>> g; // its polarisation (dim values)
  double omega_max = 0.0;              // rad/s: time-step hint, the zone's largest |omega|
  double growth_rate = 0.0;            // 1/s: predicted growth if unstable, else 0
};

/// The twin check's verdict on a patch run (plain data, computed above the solver: diagnostics/).
struct TwinVerdict {
  nlohmann::json prediction; // summary.json's "prediction"
  bool agree = false;
  /// |measured - predicted| / predicted, when the analysis predicted an instability
  std::optional<double> relative_error_growth_rate;
  std::string predicted_verdict; // "unstable", "stable", ...
  double predicted_growth = 0.0; // 1/s
};

/// What the dispersion analysis hands a patch run (the twin check): the seed, and the check of the
/// growth the run measured (empty: none).
struct PatchTwin {
  PatchSeed seed;
  std::function<TwinVerdict(const PerturbationGrowth&)> check;
};
template <int dim>
using PatchTwinMaker = std::function<PatchTwin(const PatchSettings<dim>&)>;

/// The patch's particle system at its homogeneous state (no perturbation yet).
template <int dim>
std::unique_ptr<ParticleSystem<dim>> build_patch_system(const PatchSettings<dim>& p);

/// The run set-up: system, seeded initial state (Bloch mode u_I = sqrt 2 a Re(g exp(i k.X_I)), or
/// uniform noise of RMS a), time step (at most 0.05 / growth) and end time (40 / growth when
/// unstable, else run.periods periods of omega_max). Records the time step and the patch in info.
template <int dim>
SceneSetup<dim> setup_patch(const PatchSettings<dim>& p, const RunSettings& rs,
                            const PatchSeed& seed, nlohmann::json& info);

} // namespace mfstab
