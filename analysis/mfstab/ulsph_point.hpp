// One state of a rate-form SPH scheme (ulsph_scheme.hpp) analysed as `mfstab point --scheme`
// reports it: the square lattice of spacing dx stretched by the plane F (cell vectors dx F, plane
// strain), at rest in the stress that F reaches (prestressed_state), and
//   - the verdict over the Brillouin zone (ulsph_analysis.hpp, rate_stability.hpp);
//   - the zone-boundary modes that PySPH's own runs measure (tests/pysph): (pi, 0) with both
//     polarisations, (0, pi) both, (pi, pi) along x and y: the largest Re(lambda) of each mode's
//     roots (1/s);
//   - the critical time step of EPEC and of the leapfrog form (amplification.hpp) over the same
//     samples, and with a dt the fraction dt / dt_crit of each.
// The viscosity is linearised as asked (half: the switched viscosity's first harmonic, exact at
// the zone boundary; always_on); pattern is refused here (it is one mode's, not the zone's).
#pragma once

#include "mfstab/stability_map.hpp"
#include "mfstab/ulsph_analysis.hpp"

#include <string>
#include <vector>

namespace mfstab {

/// A zone-boundary mode of the square lattice: reduced wave vector xi (units pi / a along each
/// cell vector) and direction g; named as tests/pysph/periodic_patch.py names them.
struct UlsphZoneMode {
  std::string name;
  Vec<2> xi, g;
};
/// pi0-long, pi0-trans, 0pi-long, 0pi-trans, pipi-x, pipi-y.
const std::vector<UlsphZoneMode>& ulsph_zone_boundary_modes();

struct UlsphPointRequest {
  UlsphSettings settings;
  Mat<2> F = Mat<2>::Identity();
  ViscosityLinearisation viscosity = ViscosityLinearisation::half;
  RateStabilityOptions analysis;
  double dt = 0.0; // s; 0: no fraction reported
};

struct UlsphModeRate {
  std::string name;              // "pi0-long", ...
  Vec<2> xi, g;                  // reduced wave vector (units pi / dx along each cell vector), g
  double growth_rate = 0.0;      // max Re(lambda) of its roots (1/s)
  double frequency = 0.0;        // |Im lambda| of that root (rad/s)
  double epec_growth_rate = 0.0; // max ln|1 + z + z^2/2| / dt at the request's dt (1/s)
};

struct UlsphPointReport {
  RateStabilityResult<2> zone;
  std::vector<UlsphModeRate> modes;
  TimeStepLimit<2> epec, leapfrog;
  double dt_fraction_epec = 0.0, dt_fraction_leapfrog = 0.0; // dt / dt_crit (0 without dt)
  double rho = 0.0;                                          // kg/m^3 of the state
  double longitudinal_speed = 0.0;                           // c_L (m/s)
  int lattice_cells = 0;                                     // of the analysed patch
};

/// InvalidInput for bad settings, det F <= 0, dt < 0 or the pattern linearisation.
UlsphPointReport analyse_ulsph_point(const UlsphPointRequest& request);

/// The zone verdict of the scheme at each F of a map (stability_map.hpp), as a StateResult:
/// verdict, growth_rate = max Re(lambda) (1/s), k_critical (rad/m), max_omega = max|lambda|,
/// min_normalised = -max Re(lambda) / s(k); degenerate (with the reason) where the state cannot be
/// formed (det F <= 0). No polarisation, no min_omega2 (the roots are not omega^2). Thread-safe.
StateFunction ulsph_state_function(const UlsphSettings& settings, ViscosityLinearisation viscosity,
                                   const RateStabilityOptions& options);

} // namespace mfstab
