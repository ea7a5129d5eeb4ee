"""One case on the periodic patch: equilibrium check, closed form, PySPH's linearisation, PySPH's run.

Rates are reported in units of c_L / dx (c_L = sqrt((K + 4G/3) / rho0), dx the given spacing);
'unit_per_s' converts them to 1/s.
"""
import dataclasses
import time

import numpy as np

from patch_fit import fit_growth, linear_phase_end, map_rate
from patch_linearise import decoupling, growth_for, jacobian, mode_roots, state_scales
from patch_pysph import RATE_PROPS, PySPHPatch
from patch_spec import spec_roots
from patch_state import MODES, mode_pattern, wave_vector_label


def derived_quantities(patch):
    m, st, s = patch.material, patch.state, patch.settings
    return {"G": m.G, "K": m.K, "c0_bulk": m.c0, "c_longitudinal": m.c_longitudinal,
            "rho": st.rho, "p": st.p, "S_xx_yy_zz": st.S.tolist(), "sigma_xx_yy_zz": st.sigma.tolist(),
            "sigma_over_E": (st.sigma / m.E).tolist(), "mass": st.rho * patch.ax * patch.ay,
            "spacings": [patch.ax, patch.ay], "h": patch.h, "wdeltap": patch.wdeltap, "dt": patch.dt,
            "dt_cL_over_dx": patch.dt * m.c_longitudinal / s.dx,
            "unit_per_s": m.c_longitudinal / s.dx}


def equilibrium_check(patch):
    """Largest rate at the unperturbed state, in units of each rate's scale (round-off if exact)."""
    patch.reset()
    rates = patch.rates()
    scales = state_scales(patch) * patch.material.c_longitudinal / patch.settings.dx
    return float(max(np.abs(rates[name]).max() / scale for name, scale in zip(RATE_PROPS, scales)))


def linearise(patch, waves, relative_step):
    out = {}
    for wave in waves:
        pattern = np.where((wave[0] * patch.i + wave[1] * patch.j) % 2 == 0, 1.0, -1.0)
        J, checks = jacobian(patch, pattern, relative_step)
        out[wave] = dict(checks, roots=mode_roots(J, patch), decoupling=decoupling(J))
    return out


def integrate_mode(patch, mode, series=False):
    s = patch.settings
    (_, _), pol = MODES[mode]
    phi = mode_pattern(mode, patch.i, patch.j)
    norm = float(phi @ phi)
    disp_name, vel_name = ("x", "u") if pol == 0 else ("y", "v")
    seed = s.amplitude * s.dx
    if s.seed == "velocity":
        patch.reset(**{vel_name: seed * patch.material.c_longitudinal / s.dx * phi})
    else:
        patch.reset(**{disp_name: seed * phi})
    times, disp, vel, leak = [], [], [], []

    def record(t):
        d = patch.displacement()
        a = float(phi @ d[pol] / norm)
        rest = np.hypot(d[0] - (a * phi if pol == 0 else 0.0), d[1] - (a * phi if pol == 1 else 0.0))
        times.append(t)
        disp.append(a / s.dx)
        vel.append(float(phi @ patch.get(vel_name) / norm) / patch.material.c_longitudinal)
        leak.append(float(rest.max() / abs(a)) if a != 0.0 else float("inf"))
        return abs(a) / s.dx <= 10.0 * s.max_amplitude
    start = time.time()
    steps = patch.integrate(s.steps, record)
    wall = time.time() - start
    unit = patch.material.c_longitudinal / s.dx
    floor = 1e-3 * s.amplitude
    fit = fit_growth(times, disp, s.max_amplitude, floor)
    for key in ("rate", "stderr"):
        if fit[key] is not None:
            fit[key] /= unit
    end = max(fit["samples_in_linear_phase"] - 1, 0)
    rate = map_rate(np.array(times), np.array(disp), np.array(vel),
                    linear_phase_end(np.array(disp), s.max_amplitude, floor))
    result = {"fit_displacement": fit, "map_rate": rate / unit if rate is not None else None,
              "steps": steps, "wall_s": wall,
              "amplitude_start_end_dx": [disp[0], disp[end]] if disp else None,
              "leak_at_window_end": leak[end] if leak else None}
    if series:
        result["series"] = {"t": times, "A_over_dx": disp, "V_over_cL": vel}
    patch.reset()
    return result


def clean_log_fit(fit, drift_limit=0.005):
    """A peak fit, or a monotone fit whose slope drifts by at most 0.5 % across its window (not a
    damped oscillation caught between zero crossings, nor a transient still fading)."""
    if fit["rate"] is None:
        return False
    if fit["kind"] == "oscillating":
        return True
    return fit["kind"] == "monotone" and fit["drift"] is not None and abs(fit["drift"]) <= drift_limit


def compare(integrated, predicted):
    """Relative difference for a clear growth or decay; absolute (units c_L/dx) near zero."""
    if integrated is None or predicted is None:
        return None
    diff = integrated - predicted
    return {"absolute": diff, "relative": diff / abs(predicted) if abs(predicted) > 1e-4 else None}


def run_case(settings, integrate=True, relative_step=1e-6, series=False, ghost_check=False):
    start = time.time()
    patch = PySPHPatch(settings)
    report = {"settings": dataclasses.asdict(settings), "derived": derived_quantities(patch),
              "timing": {"setup_s": time.time() - start}}
    report["equilibrium_max_rate"] = equilibrium_check(patch)
    waves = sorted({MODES[m][0] for m in settings.modes})
    lin = linearise(patch, waves, relative_step)
    report["jacobians"] = {wave_vector_label_for(w): lin[w] for w in waves}
    modes = {}
    for mode in settings.modes:
        wave, pol = MODES[mode]
        pol_name = "xy"[pol]
        spec, spec_parts = spec_roots(settings, patch.material, patch.state, wave, (patch.ax, patch.ay))
        entry = {"wave_vector": wave_vector_label(mode), "polarisation": pol_name,
                 "spec": growth_for([dict(r, epec_rate=0.0) for r in spec], pol_name),
                 "spec_terms": spec_parts,
                 "linearised": growth_for(lin[wave]["roots"], pol_name)}
        entry["spec"].pop("epec_rate")
        if integrate:
            entry["integrated"] = integrate_mode(patch, mode, series)
            integrated = entry["integrated"]
            clean = clean_log_fit(integrated["fit_displacement"])
            integrated["rate"] = (integrated["fit_displacement"]["rate"] if clean
                                  else integrated["map_rate"])
            integrated["rate_from"] = "log-amplitude fit" if clean else "one-step map"
            entry["integrated_vs_linearised_epec"] = compare(integrated["rate"],
                                                             entry["linearised"]["epec_rate"])
        modes[mode] = entry
    report["modes"] = modes
    if ghost_check:
        report["ghost_pressure_lag"] = patch.ghost_pressure_lag(1e-4 * patch.material.c_longitudinal)
    report["timing"]["total_s"] = time.time() - start
    return report


def wave_vector_label_for(wave):
    return "({}, {})".format("pi/ax" if wave[0] else "0", "pi/ay" if wave[1] else "0")
