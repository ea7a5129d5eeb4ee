// Each production code's own time-step rule in its own terms, and its share of the critical step
// (critical_step.hpp) the analysis predicts. Plain parameters (SI units), so any preset can call
// them with its settings (../shared/reference/production-schemes.md, section 6):
//
// LAMMPS SMD, `fix ID group smd/adjust_dt s_fact` (src/MACHDYN/fix_smd_adjust_dt.cpp with the pair
// styles' CFL estimate, pair_smd_tlsph.cpp / pair_smd_ulsph.cpp):
//   dt = s_fact min_i (2 r_i) / c_i,   c_i = sqrt(M_i / rho_i)                   (s)
// 2 r_i = h, the kernel's support radius (m; LAMMPS's h, the examples' diameter), M_i the effective
// longitudinal modulus, lambda + 2G for linear elasticity (c_i = c_L, m/s). s_fact is required
// (no default), in (0, 1] here; the shipped examples take 0.1 with h = 2.01 dx.
//
// SPHinXsys total Lagrangian, `solid_dynamics::AcousticTimeStep(body, CFL = 0.6)`:
//   dt = CFL min(h / (c0 + |v|_max), sqrt(h / |a|_max))                           (s)
// h the smoothing length (m; 1.3 dx by default), c0 = sqrt(K / rho0) the bulk sound speed (m/s),
// |v|_max (m/s) and |a|_max (m/s^2) the largest particle speed and acceleration (0 at rest: the
// second term is then absent). CFL in (0, 1] here.
//
// PySPH: the solid equations register no time-step factors (Solver(cfl=...) has nothing to act
// on), so the user's fixed dt (s) is the step; > 0.
//
// The sentence: "<rule> gives dt = X s: it uses N % of the critical step (dt_crit = Y s)", or,
// when no dt is stable, that no step is.
#pragma once

#include <string>

namespace mfstab {

/// s_fact (2 r) / c (s): support_radius 2 r = h (m), longitudinal_speed c (m/s). InvalidInput
/// naming s_fact outside (0, 1], or a radius or speed not > 0.
double lammps_adjust_dt_step(double s_fact, double support_radius, double longitudinal_speed);

/// CFL min(h / (c0 + v_max), sqrt(h / a_max)) (s); a_max = 0 drops the second term. InvalidInput
/// naming CFL outside (0, 1], h or c0 not > 0, v_max or a_max < 0.
double sphinxsys_acoustic_step(double cfl, double smoothing_length, double bulk_speed,
                               double max_speed = 0.0, double max_acceleration = 0.0);

/// PySPH's fixed dt (s), returned as given; InvalidInput naming dt unless > 0 and finite.
double pysph_fixed_step(double dt);

/// dt / dt_crit; InvalidInput unless dt > 0; 0 when dt_crit is 0 (no stable step).
double critical_step_fraction(double dt, double critical_dt);

/// "<rule> gives dt = X s: it uses N % of the critical step (dt_crit = Y s)"; with critical_dt =
/// 0, "... : no time step is stable (a root grows for every dt)". rule: e.g. "LAMMPS fix
/// smd/adjust_dt s_fact = 0.1".
std::string critical_step_usage(const std::string& rule, double dt, double critical_dt);

} // namespace mfstab
