// The chain scenes of the paper's example 4.2 (solver/scenes/chain_full_md.toml,
// chain_bridging.toml, chain_handshake.toml): reading a ChainSettings from a scene, integrating a
// ChainModel with the leapfrog (as a scene kind: chain_kind.hpp), and the measurements of issue 13:
//   energy history   E_M (X < X_B), E_B (the overlap or band), E_C (X > X_M) and their sum,
//                    normalised by E0 (the initial energy, all in the molecular region);
//   at t_m           (the measurement time, after the pulse has left the molecular region):
//                    reflected fraction E_M/E0, carried into the continuum E_C/E0, held in the
//                    overlap E_B/E0, absorbed 1 - (E_M + E_B + E_C)/E0;
//   snapshots        displacement of atoms and continuum at chosen times;
//   against a        the same wave on the full MD chain stepped alongside: the largest
//   reference        |d_coupled - d_full| over the atoms of the molecular region, per sample.
// The default t_m: the slowest part of the wave (group velocity c cos(k r0/2) of its carrier,
// c for a plain Gaussian) has passed X_M, plus 10 %.
//
// Units: reduced LJ (epsilon = sigma = m = 1, time tau = sigma sqrt(m/epsilon)).
#pragma once

#include "mfstab/chain_coupling.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <vector>

namespace mfstab {

struct ChainRunSettings {
  double dt = 0.02;              // tau
  double end_time = 0.0;         // tau (0: 1.25 t_m)
  double measure_time = 0.0;     // t_m, tau (0: the default above)
  long sample_every = 50;        // steps between records of the energy history
  std::vector<double> snapshots; // tau
  void validate() const;
};

/// Reads [chain], [potential], [continuum], [bridging], [handshake], [wave]; throws InvalidInput.
ChainSettings read_chain_settings(const Scene& scene);
/// Reads [run] dt, end_time, sample_every and [measure] time, snapshots (a comma list).
ChainRunSettings read_chain_run(const Scene& scene);

/// The default measurement time t_m of a model's wave (tau).
double default_measure_time(const ChainModel& model);

struct ChainSnapshot {
  double t = 0.0;
  std::vector<std::array<double, 2>> atoms, continuum; // (X, u), sigma
};

struct ChainRunRecord {
  std::vector<double> t, molecular, overlap, continuum, total, residual, deviation;
  std::vector<ChainSnapshot> snapshots;
  double E0 = 0.0, measure_time = 0.0;
  double reflected = 0.0, transmitted = 0.0, held = 0.0, absorbed = 0.0; // at t_m, / E0
  double max_residual = 0.0;  // max |g| (eq. 17) over the run
  double max_deviation = 0.0; // against the reference, over the run (sigma)
  double seconds = 0.0;       // wall time of the integration (the reference's not counted)
  long steps = 0;
  nlohmann::json summary() const;
};

/// Integrates the model from its initial wave. With `reference` (a full MD chain with the same
/// wave), steps it alongside and records the deviation in the molecular region (its time is
/// not counted in `seconds`).
ChainRunRecord run_chain(ChainModel& model, const ChainRunSettings& settings,
                         ChainModel* reference = nullptr);

/// Writes dir/time_series.csv (t, E_M, E_B, E_C, total over E0, |g|, deviation) and
/// dir/snapshots.csv (t, part, X, u), each all-or-nothing.
void write_chain_outputs(const ChainRunRecord& record, const std::string& dir);

} // namespace mfstab
