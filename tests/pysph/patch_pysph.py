"""The periodic patch built and run with PySPH's own equations, integrator and periodic ghosts.

Import only after pysph_env.use_cache_dir(). The equations are ElasticSolidsScheme.get_equations()
unchanged; with ghost_groups = 'fixed' one group is put in front of them that runs IsothermalEOS and
MonaghanArtificialStress over real *and* ghost particles (Group(real=False)), so the ghosts' p and
r00..r22 belong to the current stage (SCHEME.md, "Periodic ghosts").
"""
import numpy as np

from pysph.base import kernels as pysph_kernels
from pysph.base.nnps import DomainManager, LinkedListNNPS
from pysph.sph.equation import Group
from pysph.sph.solid_mech.basic import (ElasticSolidsScheme, IsothermalEOS,
                                        MonaghanArtificialStress,
                                        get_particle_array_elastic_dynamics)

from patch_state import Material, homogeneous_state, lattice, lattice_spacings, time_step

ARRAY = "solid"
STATE_PROPS = ["x", "y", "u", "v", "rho", "s00", "s01", "s11", "s22"]
RATE_PROPS = ["ax", "ay", "au", "av", "arho", "as00", "as01", "as11", "as22"]


def build_equations(settings):
    scheme = ElasticSolidsScheme(elastic_solids=[ARRAY], solids=[], dim=2,
                                 artificial_stress_eps=settings.eps, xsph_eps=settings.xsph_eps,
                                 alpha=settings.alpha, beta=settings.beta)
    equations = scheme.get_equations()
    if settings.ghost_groups == "fixed":
        ghosts_too = Group(equations=[
            IsothermalEOS(dest=ARRAY, sources=None),
            MonaghanArtificialStress(dest=ARRAY, sources=None, eps=settings.eps)], real=False)
        equations = [ghosts_too] + equations
    return scheme, equations


class PySPHPatch:
    """One compiled PySPH solver on the N x N periodic patch; the state can be set and read in the
    lattice order (property 'i0' labels each real particle, whatever order PySPH keeps)."""

    def __init__(self, settings):
        self.settings = settings
        self.material = Material(settings.youngs_modulus, settings.poisson_ratio, settings.rho0)
        self.state = homogeneous_state(self.material, settings.stretch_x, settings.stretch_y)
        self.dt = time_step(settings, self.material)
        self.kernel = getattr(pysph_kernels, settings.kernel)(dim=2)
        self.h = settings.hdx * settings.dx
        if settings.deltap > 0.0:
            self.wdeltap = self.kernel.kernel(rij=settings.deltap * settings.dx, h=self.h)
        else:
            self.wdeltap = -1.0
        self.i, self.j, self.X, self.Y = lattice(settings)
        self.ax, self.ay = lattice_spacings(settings)
        self.box = (settings.n * self.ax, settings.n * self.ay)
        self.particles = self._particle_array()
        scheme, self.equations = build_equations(settings)
        scheme.configure_solver(kernel=self.kernel, dt=self.dt, tf=settings.steps * self.dt)
        self.solver = scheme.get_solver()
        self.solver.set_disable_output(True)
        self.solver.set_parallel_manager(None)
        domain = DomainManager(xmin=0.0, xmax=self.box[0], ymin=0.0, ymax=self.box[1],
                               periodic_in_x=True, periodic_in_y=True)
        self.nnps = LinkedListNNPS(dim=2, particles=[self.particles],
                                   radius_scale=self.kernel.radius_scale, domain=domain, cache=True)
        self.solver.setup(particles=[self.particles], equations=self.equations, nnps=self.nnps,
                          kernel=self.kernel)
        self.acceleration_eval = self.solver.acceleration_evals[0]
        self.base = {name: self.get(name) for name in STATE_PROPS}

    def _particle_array(self):
        s, st = self.settings, self.state
        mass = st.rho * self.ax * self.ay
        ones = np.ones_like(self.X)
        pa = get_particle_array_elastic_dynamics(
            name=ARRAY, x=self.X.copy(), y=self.Y.copy(), m=mass * ones, rho=st.rho * ones,
            h=self.h * ones, constants=dict(E=s.youngs_modulus, nu=s.poisson_ratio, rho_ref=s.rho0,
                                            wdeltap=self.wdeltap, n=s.n_exp))
        pa.add_property("i0")
        pa.i0[:] = np.arange(self.X.size, dtype=float)
        pa.s00[:], pa.s11[:], pa.s22[:] = st.S
        pa.p[:] = st.p
        return pa

    # -- state in lattice order ------------------------------------------------------------
    def _order(self):
        n_real = self.particles.get_number_of_particles(real=True)
        return np.argsort(self.particles.i0[:n_real])

    def get(self, name):
        return getattr(self.particles, name)[self._order()].copy()

    def set(self, name, values):
        getattr(self.particles, name)[self._order()] = values

    def reset(self, **perturbation):
        """Base state plus perturbation {prop: array in lattice order}; ghosts re-made after."""
        for name in STATE_PROPS:
            self.set(name, self.base[name] + perturbation.get(name, 0.0))
        self.evaluate()

    def displacement(self):
        x, y = self.get("x") - self.X, self.get("y") - self.Y
        return (x - self.box[0] * np.round(x / self.box[0]),
                y - self.box[1] * np.round(y / self.box[1]))

    # -- one evaluation of PySPH's right-hand side -------------------------------------------
    def evaluate(self):
        """Ghosts re-made from the real particles, then the equations evaluated twice so the
        ghosts' p and r (copied from the real particles) belong to this state whatever the groups:
        the right-hand side F(y) of the ODE, as the fixed groups compute it in one pass."""
        for _ in range(2):
            self.nnps.update_domain()
            self.nnps.update()
            self.acceleration_eval.compute(0.0, self.dt)

    def rates(self):
        self.evaluate()
        return {name: self.get(name) for name in RATE_PROPS}

    # -- time integration ----------------------------------------------------------------------
    def integrate(self, steps, record):
        """EPEC steps with PySPH's Solver from the current state; record(solver) after each step
        returns False to stop (PySPH's loop ends once tf <= t)."""
        solver = self.solver
        solver.t, solver.count, solver.dt = 0.0, 0, self.dt
        solver.set_final_time(steps * self.dt)
        solver.set_max_steps(steps)

        def after_step(s):
            if not record(s.t + s.dt):
                s.tf = s.t
        solver.post_step_callbacks = [after_step]
        solver.solve(show_progress=False)
        return solver.count

    # -- the ghost lag, seen directly -------------------------------------------------------------
    def ghost_pressure_lag(self, velocity_amplitude):
        """After one EPEC step from a long-wave velocity u = U sin(2 pi x / L), evaluates once
        (as the next stage does) and returns max |p_ghost - c0^2 (rho_ghost - rho0)| over the same
        for the real particles' p - p_base: how stale the ghosts' pressure is at that stage."""
        u = velocity_amplitude * np.sin(2.0 * np.pi * self.X / self.box[0])
        self.reset(u=u)
        self.solver.integrator.step(0.0, self.dt)
        self.nnps.update()
        self.acceleration_eval.compute(0.0, self.dt)
        pa = self.particles  # attribute access (pa.p) sees the real particles only
        n_real = pa.get_number_of_particles(real=True)
        p, rho = (pa.get_carray(name).get_npy_array() for name in ("p", "rho"))
        eos = self.material.c0 ** 2 * (rho - self.settings.rho0)
        ghost_error = np.abs(p[n_real:] - eos[n_real:]).max()
        real_error = np.abs(p[:n_real] - eos[:n_real]).max()
        signal = np.abs(p[:n_real] - self.state.p).max()
        return {"ghosts": int(p.size - n_real),
                "max_ghost_p_minus_eos_over_dp": ghost_error / signal,
                "max_real_p_minus_eos_over_dp": real_error / signal,
                "pressure_perturbation_Pa": signal}
