#!/usr/bin/python3
"""Growth rates of the zone-boundary modes of PySPH's elastic-solid scheme on a periodic prestressed patch.

Builds an N x N periodic patch with PySPH's own ElasticSolidsScheme equations (Debian python3-pysph
1.0b1), in the homogeneous state of a plane-strain stretch (lambda_x, lambda_y), seeds one
zone-boundary mode, runs PySPH's EPEC integrator at a fixed dt and fits the mode's growth rate. The
same rate comes, without time integration, from the eigenvalues of PySPH's right-hand side
linearised on the mode (finite differences through PySPH's own evaluator), and from SCHEME.md's
closed form. Output: JSON (stdout or --output). Rates are in units of c_L/dx.

Examples:
  /usr/bin/python3 tests/pysph/periodic_patch.py --stretch 1.05 --mode pi0-long --eps 0
  /usr/bin/python3 tests/pysph/periodic_patch.py --stretch 0.95 --no-viscosity --output c.json
Exit codes: 0 done, 2 bad input (nothing written), 77 PySPH missing (skip).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import pysph_env  # noqa: E402
from patch_state import DEFAULT_MODES, KERNELS, MODES, PatchSettings  # noqa: E402


def parser():
    d = PatchSettings()
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    g = p.add_argument_group("patch and material (SI units)")
    g.add_argument("--n", type=int, default=d.n, help="particles per side (even, >= 6)")
    g.add_argument("--dx", type=float, default=d.dx, help="lattice spacing, m")
    g.add_argument("--lattice", choices=["current", "reference"], default=d.lattice,
                   help="square in the current configuration, or square before the stretch "
                        "(current spacings lambda_x dx, lambda_y dx)")
    g.add_argument("--E", type=float, default=d.youngs_modulus, help="Young's modulus, Pa")
    g.add_argument("--nu", type=float, default=d.poisson_ratio, help="Poisson's ratio")
    g.add_argument("--rho0", type=float, default=d.rho0, help="reference density rho_ref, kg/m^3")
    g.add_argument("--stretch", type=float, default=d.stretch_x,
                   help="lambda_x (> 1 tension, < 1 compression), plane strain")
    g.add_argument("--stretch-y", type=float, default=d.stretch_y, help="lambda_y")
    g = p.add_argument_group("scheme (PySPH names in brackets)")
    g.add_argument("--kernel", choices=KERNELS, default=d.kernel)
    g.add_argument("--hdx", type=float, default=d.hdx, help="h = hdx * dx")
    g.add_argument("--eps", type=float, default=d.eps, help="[artificial_stress_eps]")
    g.add_argument("--n-exp", type=int, default=d.n_exp, help="[n] exponent of f = W/W(dp)")
    g.add_argument("--deltap", type=float, default=d.deltap,
                   help="[wdeltap] = W(deltap * dx, h); <= 0 sets wdeltap = -1 (PySPH: off)")
    g.add_argument("--alpha", type=float, default=d.alpha, help="[alpha] artificial viscosity")
    g.add_argument("--beta", type=float, default=d.beta, help="[beta] artificial viscosity")
    g.add_argument("--no-viscosity", action="store_true", help="alpha = beta = 0")
    g.add_argument("--xsph-eps", type=float, default=d.xsph_eps, help="[xsph_eps]; 0 = off")
    g.add_argument("--ghost-groups", choices=["fixed", "stock"], default=d.ghost_groups,
                   help="'fixed': EOS and artificial stress also over the ghosts, first")
    g = p.add_argument_group("run")
    g.add_argument("--mode", action="append", choices=sorted(MODES),
                   help="mode(s) to seed (repeatable); default: " + " ".join(DEFAULT_MODES))
    g.add_argument("--seed", choices=["displacement", "velocity"], default=d.seed)
    g.add_argument("--amplitude", type=float, default=d.amplitude,
                   help="seed amplitude, units of dx (velocity seed: units of c_L)")
    g.add_argument("--max-amplitude", type=float, default=d.max_amplitude,
                   help="the linear phase ends at this |A|/dx")
    g.add_argument("--steps", type=int, default=d.steps)
    g.add_argument("--dt", type=float, default=0.0, help="time step, s (0: dt = dt-factor * dx / c_L)")
    g.add_argument("--dt-factor", type=float, default=d.dt_factor, help="dt = factor dx / c_L")
    g.add_argument("--fd-step", type=float, default=1e-6,
                   help="relative finite-difference step of the linearisation")
    g.add_argument("--no-integrate", action="store_true", help="linearisation only")
    g.add_argument("--series", action="store_true", help="include the amplitude time series")
    g.add_argument("--ghost-check", action="store_true",
                   help="also measure how stale the ghosts' pressure is one stage on")
    g.add_argument("--cache-dir", default=pysph_env.default_cache_dir(),
                   help="where PySPH compiles its generated code ($MFSTAB_PYSPH_CACHE)")
    g.add_argument("--output", help="JSON file (written whole or not at all); default stdout")
    return p


def check(p, ok, message):
    if not ok:
        p.error(message)  # argparse: message on stderr, exit code 2


def settings_from(p, a):
    finite = all(math.isfinite(v) for v in (a.dx, a.E, a.nu, a.rho0, a.stretch, a.stretch_y, a.hdx, a.deltap,
                                            a.eps, a.alpha, a.beta, a.xsph_eps, a.dt, a.dt_factor))
    check(p, finite, "every number must be finite")
    check(p, a.n >= 6 and a.n % 2 == 0, "--n {} must be even and >= 6".format(a.n))
    for name, value in (("--dx", a.dx), ("--E", a.E), ("--rho0", a.rho0), ("--hdx", a.hdx),
                        ("--amplitude", a.amplitude), ("--fd-step", a.fd_step)):
        check(p, value > 0, "{} {} must be > 0".format(name, value))
    check(p, -1.0 < a.nu < 0.5, "--nu {} must be in (-1, 0.5)".format(a.nu))
    for name, value in (("--stretch", a.stretch), ("--stretch-y", a.stretch_y)):
        check(p, 0.0 < value <= 100.0, "{} {} must be in (0, 100]".format(name, value))
    for name, value in (("--eps", a.eps), ("--alpha", a.alpha), ("--beta", a.beta),
                        ("--xsph-eps", a.xsph_eps), ("--dt", a.dt)):
        check(p, value >= 0, "{} {} must be >= 0".format(name, value))
    check(p, a.n_exp >= 1, "--n-exp {} must be >= 1".format(a.n_exp))
    check(p, a.dt > 0 or a.dt_factor > 0, "--dt-factor {} must be > 0".format(a.dt_factor))
    check(p, a.steps >= 8, "--steps {} must be >= 8".format(a.steps))
    check(p, a.amplitude < a.max_amplitude, "--amplitude {} must be below --max-amplitude {}"
          .format(a.amplitude, a.max_amplitude))
    radius_scale = 3.0 if a.kernel == "QuinticSpline" else 2.0
    smallest = a.n * a.dx * (min(a.stretch, a.stretch_y) if a.lattice == "reference" else 1.0)
    check(p, smallest > 2.0 * radius_scale * a.hdx * a.dx,
          "the patch ({:g} m) must be wider than the kernel's support diameter ({:g} m): raise --n"
          .format(smallest, 2.0 * radius_scale * a.hdx * a.dx))
    if a.output:
        folder = os.path.dirname(os.path.abspath(a.output))
        check(p, os.path.isdir(folder), "--output {}: folder {} does not exist".format(a.output, folder))
    return PatchSettings(
        n=a.n, dx=a.dx, lattice=a.lattice, youngs_modulus=a.E, poisson_ratio=a.nu, rho0=a.rho0,
        stretch_x=a.stretch, stretch_y=a.stretch_y, kernel=a.kernel, hdx=a.hdx, eps=a.eps,
        n_exp=a.n_exp, deltap=a.deltap, alpha=0.0 if a.no_viscosity else a.alpha,
        beta=0.0 if a.no_viscosity else a.beta, xsph_eps=a.xsph_eps, ghost_groups=a.ghost_groups,
        dt_factor=a.dt_factor, dt=a.dt, steps=a.steps, modes=a.mode or list(DEFAULT_MODES),
        seed=a.seed, amplitude=a.amplitude, max_amplitude=a.max_amplitude)


def git_revision():
    try:
        out = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def write_json(report, path):
    text = json.dumps(report, indent=1, sort_keys=False) + "\n"
    if not path:
        sys.stdout.write(text)
        return
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, prefix=".periodic_patch.", suffix=".json")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(temporary, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
    os.replace(temporary, path)


def main(argv=None):
    p = parser()
    a = p.parse_args(argv)
    settings = settings_from(p, a)
    cache = pysph_env.use_cache_dir(a.cache_dir)
    version = pysph_env.import_pysph_or_skip()
    from patch_run import run_case
    report = run_case(settings, integrate=not a.no_integrate, relative_step=a.fd_step,
                      series=a.series, ghost_check=a.ghost_check)
    report = dict({"tool": "tests/pysph/periodic_patch.py", "git_revision": git_revision(),
                   "pysph_version": version, "python": sys.executable, "cache_dir": cache,
                   "rate_unit": "c_L/dx"}, **report)
    write_json(report, a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
