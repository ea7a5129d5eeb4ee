// The twin check of the critical time step: the blow-up dt of mfstab's own solver on a periodic
// patch, bisected, against the analysis' prediction (analysis/mfstab/critical_step.hpp,
// amplification.hpp), for the two schemes:
//   Xiao-Yang   the solver's leapfrog (solver/mfstab/leapfrog.hpp) on the InternalForce of the
//               patch stretched by F; predicted dt_crit = 2 / omega_max, omega_max = max over k of
//               sqrt(mu(k) / (rho0 V0)) of D(k) (stability.hpp), over the sampled Brillouin zone
//               and over the patch's own wave vectors k = 2 pi m / (cells h);
//   rate form   PySPH's EPEC (or the leapfrog form) on the UlsphSystem of the lattice dx F in the
//               prestressed state; predicted the largest dt with rho(G(k)) <= 1 + 1e-8 over the
//               zone samples (reduced_zone_samples) and over the patch's (patch_zone_samples).
// A trial: a seeded random perturbation of `amplitude` in the units of each unknown (positions:
// h or dx; the rate form's v: c_L, rho: rho, S: rho c_L^2), integrated `steps` steps at dt; it
// blows up when the perturbation's norm (in those units) exceeds `growth` times its start.
// Bisection from [lo, hi] = [0.5, 2] x the patch prediction (widened by halving lo or doubling
// hi, within [1e-3, 64] x it, when that does not bracket the blow-up; if none is found, bracketed
// = false and nothing is bisected) to (hi - lo) < resolution x it; bisected = (lo + hi) / 2. Past the limit by a relative eps the perturbation grows per step by
// about 1 + 2 sqrt(eps) (undamped leapfrog) or 1 + c eps (a damped root crossing |g| = 1), so a
// trial of n steps detects eps >~ ln(growth) / (c n): the blow-up dt lies slightly above the limit.
// When the prediction is that no dt is stable (a growing root), one trial at dt = probe_fraction x
// 2 / max|lambda|, long enough for ln(growth) e-foldings of the predicted growth, says whether the
// run blows up there too.
#pragma once

#include "mfstab/rate_integration.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/ulsph_analysis.hpp"

#include <string>

namespace mfstab {

struct BlowUpSearch {
  int steps = 1000;            // per trial
  double growth = 1e3;         // blow-up: the perturbation's norm grows by this factor
  double amplitude = 1e-8;     // of the units of each unknown
  double resolution = 2e-3;    // of the bracket, relative to the prediction
  double probe_fraction = 0.5; // no stable step predicted: the trial at this x 2 / max|lambda|
  long max_probe_steps = 40000;
  unsigned seed = 5;
  /// InvalidInput naming the value: steps < 10, growth <= 1, amplitude outside (0, 1e-3],
  /// resolution outside (0, 0.1], probe_fraction outside (0, 1], max_probe_steps < steps.
  void validate() const;
};

struct BlowUpStep {
  double predicted_zone = 0.0;  // s, over the sampled zone; 0: no dt is stable
  double predicted_patch = 0.0; // s, over the patch's wave vectors; 0: no dt is stable
  bool bracketed = false;       // a stable lo and a blowing-up hi found in [1e-3, 64] x predicted
  double bisected = 0.0;        // s, (lo + hi) / 2; 0 when no limit was bisected
  double lo = 0.0, hi = 0.0;    // s: lo ran stable, hi blew up
  double relative_difference = 0.0; // bisected / predicted_patch - 1 (0 without a limit)
  double dt_unit = 0.0;             // s: h / c_L (Xiao-Yang: c_L small-strain), dx / c_L
  double growth_rate = 0.0;         // 1/s: the analysis' max growth (no stable step), else 0
  bool probe_blew_up = false;       // no stable step predicted: the probe trial's outcome
  double probe_dt = 0.0;            // s
  int cells = 0;
  int trials = 0;
  double seconds = 0.0;
};

/// The Xiao-Yang scheme at the plane F, on max(patch_cells_needed, min_cells) cells per side.
BlowUpStep xiao_yang_blow_up_step(const DiscretisationSpec& spec, const Material& material,
                                  const Mat<2>& F, int min_cells, const BlowUpSearch& search);

/// The rate-form scheme at the plane F (lattice dx F, prestressed_state), on `cells` per side,
/// the viscosity linearised always on (the solver's switch must then be ViscositySwitch::always:
/// InvalidInput otherwise, as the analysis would not describe the run).
BlowUpStep ulsph_blow_up_step(const UlsphSettings& settings, const Mat<2>& F, int cells,
                              RateIntegrator integrator, const BlowUpSearch& search);

} // namespace mfstab
