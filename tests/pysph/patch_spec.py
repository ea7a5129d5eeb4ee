"""SCHEME.md's closed form for the zone-boundary modes, written from its equations (not from PySPH).

At a zone-boundary k on the lattice every pair sum of (phi_b - phi_a) times an odd function vanishes,
so rho, S, p and R stay uniform to first order and each mode obeys (SCHEME.md, "Zone-boundary modes"):

  d(dx)/dt = Gamma dv,   Gamma = 1 - eps_X sum_b (m/rho) W(r_b) (1 - cos k.x_b)                  [1]
  d(dv)/dt = M dx - C dv,
  M = (2 m / rho^2) sum_b (1 - cos k.x_b) [ sigma . Hess W(x_b) + rho^2 R . Hess Phi(x_b) ]        [2]
  Phi(r) = W(r)^(n+1) / ((n + 1) wdeltap^n),   R = -eps sigma+ / rho^2   (positive principal part)
  C = (1/2) sum_b (1 - cos k.x_b) m alpha c0 h |W'(r_b)| / (rho r_b (r_b^2 + 0.01 h^2)) x_b x_b^T  [3]

(the 1/2 of [3]: the switch v_ab . x_ab < 0 keeps exactly one of each pair b, -b for these modes).
Hess f(x) = f'' e e^T + (f'/r)(I - e e^T). Eigenvalues of [[0, Gamma I], [M, -C]] are the roots.
"""
import math

import numpy as np
from numpy.polynomial import Polynomial as P

# Each kernel: 2D factor sigma (times 1/h^2), support in units of h, and pieces (q_end, polynomial in q).
_ONE_MINUS_HALF_Q = P([1.0, -0.5])
KERNEL_PIECES = {
    "CubicSpline": (10.0 / (7.0 * math.pi), 2.0,
                    [(1.0, P([1.0, 0.0, -1.5, 0.75])), (2.0, 0.25 * P([2.0, -1.0]) ** 3)]),
    "WendlandQuintic": (7.0 / (4.0 * math.pi), 2.0,
                        [(2.0, _ONE_MINUS_HALF_Q ** 4 * P([1.0, 2.0]))]),
    "WendlandQuinticC4": (9.0 / (4.0 * math.pi), 2.0,
                          [(2.0, _ONE_MINUS_HALF_Q ** 6 * P([1.0, 3.0, 35.0 / 12.0]))]),
    "WendlandQuinticC6": (78.0 / (28.0 * math.pi), 2.0,
                          [(2.0, _ONE_MINUS_HALF_Q ** 8 * P([1.0, 4.0, 6.25, 4.0]))]),
    "QuinticSpline": (7.0 / (478.0 * math.pi), 3.0,
                      [(1.0, P([3, -1]) ** 5 - 6 * P([2, -1]) ** 5 + 15 * P([1, -1]) ** 5),
                       (2.0, P([3, -1]) ** 5 - 6 * P([2, -1]) ** 5), (3.0, P([3, -1]) ** 5)]),
}


class RadialKernel:
    """W(r), W'(r), W''(r) in 2D with q = r/h, support (radius_scale) h."""

    def __init__(self, name, h):
        self.factor, self.radius_scale, self.pieces = KERNEL_PIECES[name]
        self.h = h

    def _piece(self, q):
        for q_end, poly in self.pieces:
            if q < q_end:
                return poly
        return None

    def derivatives(self, r):
        q = r / self.h
        poly = self._piece(q)
        if poly is None:
            return 0.0, 0.0, 0.0
        s = self.factor / self.h ** 2
        return (s * poly(q), s * poly.deriv(1)(q) / self.h, s * poly.deriv(2)(q) / self.h ** 2)


def hessian(first, second, e, r):
    outer = np.outer(e, e)
    return second * outer + first / r * (np.eye(2) - outer)


def zone_boundary_system(settings, material, state, wave, spacings):
    """(M, C, Gamma) of [1]-[3] for the wave vector wave = (kx, ky) in units of (pi/ax, pi/ay)."""
    h = settings.hdx * settings.dx
    kernel = RadialKernel(settings.kernel, h)
    rho, m = state.rho, state.rho * spacings[0] * spacings[1]
    sigma = np.diag(state.sigma[:2])
    wdeltap = kernel.derivatives(settings.deltap * settings.dx)[0] if settings.deltap > 0 else -1.0
    eps = settings.eps if wdeltap > 0 else 0.0
    principal = state.sigma  # diagonal in the lattice axes; z decouples in 2D
    R = -eps * np.diag(np.maximum(principal[:2], 0.0)) / rho ** 2
    n = settings.n_exp
    reach = int(math.ceil(kernel.radius_scale * h / min(spacings))) + 1
    M, C, gamma = np.zeros((2, 2)), np.zeros((2, 2)), 1.0
    for a in range(-reach, reach + 1):
        for b in range(-reach, reach + 1):
            xb = np.array([a * spacings[0], b * spacings[1]])
            r = math.hypot(*xb)
            if r == 0.0 or r >= kernel.radius_scale * h:
                continue
            weight = 1.0 - math.cos(math.pi * (wave[0] * a + wave[1] * b))
            if weight == 0.0:
                continue
            e = xb / r
            w, w1, w2 = kernel.derivatives(r)
            f = w / wdeltap if wdeltap > 0 else 0.0
            phi1 = f ** n * w1
            phi2 = f ** n * w2 + (n * f ** (n - 1) * w1 ** 2 / wdeltap if wdeltap > 0 else 0.0)
            M += weight * 2.0 * m * (sigma @ hessian(w1, w2, e, r) / rho ** 2
                                     + R @ hessian(phi1, phi2, e, r))
            C += weight * 0.5 * m * settings.alpha * material.c0 * h * abs(w1) \
                / (rho * r * (r * r + 0.01 * h * h)) * np.outer(xb, xb)
            gamma -= weight * settings.xsph_eps * m / rho * w
    return M, C, gamma


def spec_roots(settings, material, state, wave, spacings):
    """Eigenvalues (units c_L/dx) of [[0, Gamma I], [M, -C]] with their polarisations."""
    M, C, gamma = zone_boundary_system(settings, material, state, wave, spacings)
    A = np.zeros((4, 4))
    A[0:2, 2:4] = gamma * np.eye(2)
    A[2:4, 0:2] = M
    A[2:4, 2:4] = -C
    unit = material.c_longitudinal / settings.dx
    values, vectors = np.linalg.eig(A / unit)
    roots = []
    for k, value in enumerate(values):
        v = vectors[:, k]
        pol = "x" if abs(v[0]) + abs(v[2]) >= abs(v[1]) + abs(v[3]) else "y"
        roots.append({"lambda": [float(value.real), float(value.imag)], "polarisation": pol})
    return roots, {"M": M.tolist(), "C": C.tolist(), "Gamma": gamma}


def normalisation(name, h=1.0, samples=4000):
    """Quadrature of 2 pi int_0^{support} W(r) r dr: 1 for a normalised 2D kernel."""
    kernel = RadialKernel(name, h)
    r = np.linspace(0.0, kernel.radius_scale * h, samples + 1)
    w = np.array([kernel.derivatives(ri)[0] for ri in r])
    return float(2.0 * math.pi * np.trapz(w * r, r))
