"""Where PySPH compiles, and whether it is there at all.

PySPH (Debian python3-pysph 1.0b1) turns the equations into Cython, compiles them with cython3 and
the C++ compiler on first use and caches the extension in ~/.pysph/source/<platform>/ (the root is
expanduser('~/.pysph/...') in pysph/sph/acceleration_eval_cython_helper.py; compyle also reads
~/.compyle/config.py at import). Both follow $HOME, so the harness points HOME at a cache folder of
its own before importing PySPH: nothing is written to the user's home or to the source tree.
"""
import os
import sys
import tempfile

SKIP_EXIT_CODE = 77  # ctest's SKIP_RETURN_CODE convention in this project


def default_cache_dir():
    """$MFSTAB_PYSPH_CACHE, else a per-user folder in the system temporary directory."""
    env = os.environ.get("MFSTAB_PYSPH_CACHE")
    if env:
        return env
    return os.path.join(tempfile.gettempdir(), "mfstab-pysph-cache-{}".format(os.getuid()))


def use_cache_dir(path):
    """Must run before the first PySPH import. Returns the absolute cache folder."""
    path = os.path.abspath(path)
    os.makedirs(path, exist_ok=True)
    os.environ["HOME"] = path
    return path


def import_pysph_or_skip():
    """Imports PySPH, or exits 77 saying why (the project's skip convention)."""
    try:
        import pysph  # noqa: F401
        import Cython  # noqa: F401  (cython3: PySPH compiles its generated code with it)
    except ImportError as error:
        print("SKIP: PySPH is not usable here ({}); install Debian's python3-pysph "
              "(scripts/install_dependencies.sh) and run with /usr/bin/python3".format(error),
              file=sys.stderr)
        sys.exit(SKIP_EXIT_CODE)
    import pysph
    return pysph.__version__
