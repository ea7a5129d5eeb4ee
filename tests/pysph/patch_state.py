"""The prestressed periodic patch, without PySPH: material, homogeneous state, lattice, modes.

Units are SI throughout: E in Pa, rho in kg/m^3, lengths in m, times in s.

The state is the one PySPH's continuum equations reach along a rotation-free straight stretch path
V = diag(lambda1, lambda2, 1) (plane strain), see SCHEME.md section "Prestressed state":
  rho   = rho0 / J,               J = lambda1 lambda2          (continuity, d rho/dt = -rho tr D)
  p     = c0^2 (rho - rho0)       = K (1/J - 1)                  (IsothermalEOS, c0^2 = K / rho0)
  S     = 2 G dev(ln V)                                          (Hooke + Jaumann, no spin: S' = 2G dev D)
  sigma = S - p I                 (tension positive)
  m     = rho * (area per particle in the current lattice)
Any uniform (rho, S) on a perfect periodic lattice at rest is an exact equilibrium of PySPH's
equations (every pair sum is an odd function summed over a centrosymmetric lattice); the harness
checks this numerically.
"""
import math
from dataclasses import dataclass, field

import numpy as np

# Wave vectors in units of (pi/ax, pi/ay) and the polarisation (0 = x, 1 = y) of each named mode.
MODES = {
    "pi0-long": ((1, 0), 0),
    "pi0-trans": ((1, 0), 1),
    "0pi-long": ((0, 1), 1),
    "0pi-trans": ((0, 1), 0),
    "pipi-x": ((1, 1), 0),
    "pipi-y": ((1, 1), 1),
}
DEFAULT_MODES = ["pi0-long", "pi0-trans", "pipi-x", "pipi-y"]
KERNELS = ["CubicSpline", "WendlandQuintic", "WendlandQuinticC4", "WendlandQuinticC6", "QuinticSpline"]


@dataclass
class PatchSettings:
    """Everything that defines one run; defaults are PySPH's oscillating_plate.py material and
    ElasticSolidsScheme's defaults (eps = 0.3, xsph_eps = 0.5, alpha = beta = 1)."""
    n: int = 16                  # particles per side
    dx: float = 0.002            # lattice spacing, m (current configuration, see lattice)
    lattice: str = "current"     # 'current': square now; 'reference': square before the stretch
    youngs_modulus: float = 2.0e6
    poisson_ratio: float = 0.3975
    rho0: float = 1000.0
    stretch_x: float = 1.05
    stretch_y: float = 1.0
    kernel: str = "CubicSpline"
    hdx: float = 1.3
    eps: float = 0.3             # artificial_stress_eps (MonaghanArtificialStress)
    n_exp: int = 4               # the exponent n (particle-array constant 'n')
    deltap: float = 1.0          # wdeltap = W(deltap * dx, h); <= 0 gives wdeltap = -1 (PySPH: off)
    alpha: float = 1.0
    beta: float = 1.0
    xsph_eps: float = 0.5
    ghost_groups: str = "fixed"  # 'stock' groups, or EOS + artificial stress over ghosts first
    dt_factor: float = 0.1       # dt = dt_factor * dx / c_L unless dt is given
    dt: float = 0.0
    steps: int = 600
    modes: list = field(default_factory=lambda: list(DEFAULT_MODES))
    seed: str = "displacement"
    amplitude: float = 1.0e-8    # seed amplitude in units of dx (displacement) or of c_L (velocity)
    max_amplitude: float = 1.0e-3  # the fit stops where |A| exceeds this (units of dx)


@dataclass
class Material:
    E: float
    nu: float
    rho0: float

    @property
    def G(self):
        return self.E / (2.0 * (1.0 + self.nu))

    @property
    def K(self):
        return self.E / (3.0 * (1.0 - 2.0 * self.nu))

    @property
    def c0(self):
        """PySPH's sound speed cs = c0_ref = sqrt(E / (3 (1 - 2 nu) rho0)) = sqrt(K / rho0)."""
        return math.sqrt(self.K / self.rho0)

    @property
    def c_longitudinal(self):
        return math.sqrt((self.K + 4.0 * self.G / 3.0) / self.rho0)


@dataclass
class HomogeneousState:
    rho: float
    p: float
    S: np.ndarray      # deviatoric stress s00, s11, s22 (principal, lattice axes), Pa
    sigma: np.ndarray  # total stress S - p I, diagonal, Pa


def homogeneous_state(material, stretch_x, stretch_y):
    J = stretch_x * stretch_y
    log_strain = np.log([stretch_x, stretch_y, 1.0])
    deviator = log_strain - log_strain.sum() / 3.0
    S = 2.0 * material.G * deviator
    p = material.K * (1.0 / J - 1.0)
    return HomogeneousState(rho=material.rho0 / J, p=p, S=S, sigma=S - p)


def lattice_spacings(settings):
    """Current spacings (ax, ay): dx each on a current square lattice, or the stretched reference."""
    if settings.lattice == "reference":
        return settings.dx * settings.stretch_x, settings.dx * settings.stretch_y
    return settings.dx, settings.dx


def lattice(settings):
    """Integer indices (i, j) and current positions of the N x N lattice, at cell centres."""
    ax, ay = lattice_spacings(settings)
    i, j = np.meshgrid(np.arange(settings.n), np.arange(settings.n), indexing="ij")
    i, j = i.ravel(), j.ravel()
    return i, j, (i + 0.5) * ax, (j + 0.5) * ay


def mode_pattern(mode, i, j):
    """cos(k . X_a) for the zone-boundary wave vector of the mode: +-1 on the lattice."""
    (kx, ky), _ = MODES[mode]
    return np.where((kx * i + ky * j) % 2 == 0, 1.0, -1.0)


def wave_vector_label(mode):
    (kx, ky), _ = MODES[mode]
    return "({}, {})".format("pi/ax" if kx else "0", "pi/ay" if ky else "0")


def time_step(settings, material):
    if settings.dt > 0.0:
        return settings.dt
    return settings.dt_factor * min(lattice_spacings(settings)) / material.c_longitudinal
