"""PySPH's right-hand side linearised about the prestressed patch, one zone-boundary wave vector at a time.

State per particle y_a = (x, y, u, v, rho, s00, s01, s11, s22) and PySPH's rates F_a = (ax, ay, au,
av, arho, as00, as01, as11, as22) (ax = the XSPH-corrected velocity). For a zone-boundary wave
vector the pattern phi_a = cos(k . X_a) = +-1 is real, so a 9 x 9 real Jacobian per k holds the mode:

  J_rc = sum_a phi_a [F_r(y0 + d phi e_c) - F_r(y0 - d phi e_c)]_a / (2 d sum_a phi_a^2)

with every evaluation one pass of PySPH's own AccelerationEval (its compiled equations, its periodic
ghosts). The switched viscosity makes F odd but not smooth in the velocity amplitude: its beta term
gives F(d) = a d + b d|d|, so the central difference is a + b d; the Jacobian is therefore the
Richardson combination 2 J(d/2) - J(d), exact for that form. Rows and columns are made
dimensionless with the scales of state_scales(), so the eigenvalues come out in units of c_L / dx
(dx the given spacing, also with --lattice reference).
"""
import numpy as np

from patch_pysph import RATE_PROPS, STATE_PROPS


def state_scales(patch):
    c_l = patch.material.c_longitudinal
    dx = patch.settings.dx
    return np.array([dx, dx, c_l, c_l, patch.state.rho] + [patch.material.E] * 4)


def epec_rate(eigenvalue, dt):
    """Growth rate per unit time of EPEC (explicit midpoint) on y' = lambda y: ln|1 + z + z^2/2| / dt."""
    z = eigenvalue * dt
    return float(np.log(abs(1.0 + z + 0.5 * z * z)) / dt)


def polarisation(vector):
    """'x' or 'y' from the displacement and velocity components, or 'none' for the rho/S ones."""
    x = abs(vector[0]) + abs(vector[2])
    y = abs(vector[1]) + abs(vector[3])
    if max(x, y) < 1e-6 * np.abs(vector).max():
        return "none"
    return "x" if x >= y else "y"


def responses(patch, name, perturbation):
    patch.reset(**{name: perturbation})
    plus = patch.rates()
    patch.reset(**{name: -perturbation})
    return plus, patch.rates()


def jacobian(patch, pattern, relative_step=1e-6):
    """The dimensionless 9 x 9 Jacobian of PySPH's right-hand side on the pattern, with two checks:
    how far each response is from the pattern itself (translation invariance: ghosts, lattice) and
    how far the one-sided slopes differ (the switched viscosity is piecewise linear)."""
    scales = state_scales(patch)
    rate_scales = scales * patch.material.c_longitudinal / patch.settings.dx
    patch.reset()
    base = patch.rates()
    norm = float(pattern @ pattern)
    J = np.zeros((9, 9))
    pattern_residual = one_sided_gap = 0.0
    for col, name in enumerate(STATE_PROPS):
        step = relative_step * scales[col]
        plus, minus = responses(patch, name, step * pattern)
        half_plus, half_minus = responses(patch, name, 0.5 * step * pattern)
        for row, rate in enumerate(RATE_PROPS):
            central = (plus[rate] - minus[rate]) / (2.0 * step)
            half = (half_plus[rate] - half_minus[rate]) / step
            central = 2.0 * half - central
            J[row, col] = pattern @ central / norm
            scale = rate_scales[row] / scales[col]
            pattern_residual = max(pattern_residual,
                                   np.abs(central - J[row, col] * pattern).max() / scale)
            forward = pattern @ (plus[rate] - base[rate]) / (step * norm)
            backward = pattern @ (base[rate] - minus[rate]) / (step * norm)
            one_sided_gap = max(one_sided_gap, abs(forward - backward) / scale)
    patch.reset()
    dimensionless = J / rate_scales[:, None] * scales[None, :]
    return dimensionless, {"pattern_residual": pattern_residual, "one_sided_gap": one_sided_gap}


def mode_roots(dimensionless_jacobian, patch):
    """Eigenvalues (units c_L/dx), each with its polarisation, growth and EPEC growth per step."""
    unit = patch.material.c_longitudinal / patch.settings.dx
    values, vectors = np.linalg.eig(dimensionless_jacobian)
    roots = []
    for k, value in enumerate(values):
        roots.append({"lambda": [float(value.real), float(value.imag)],
                      "polarisation": polarisation(vectors[:, k]),
                      "epec_rate": epec_rate(value * unit, patch.dt) / unit})
    return roots


def growth_for(roots, polarisation_name):
    """The root of that polarisation with the largest real part (units c_L/dx)."""
    mine = [r for r in roots if r["polarisation"] == polarisation_name]
    if not mine:
        return None
    best = max(mine, key=lambda r: r["lambda"][0])
    return {"rate": best["lambda"][0], "imag": best["lambda"][1],
            "epec_rate": max(r["epec_rate"] for r in mine)}


def decoupling(dimensionless_jacobian):
    """Largest entry coupling (x, v) with (rho, S) either way: zero for zone-boundary modes."""
    J = dimensionless_jacobian
    return float(max(np.abs(J[:4, 4:]).max(), np.abs(J[4:, :4]).max()))
