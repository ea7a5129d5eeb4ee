"""The module's calls have real signatures (issue 29): every keyword with its default, made from
the library's readers, so that help() and inspect.signature show them and the defaults shown are
the ones used."""
import inspect

import numpy as np
import pytest

import mfstab

CALLS = ["point", "dispersion", "map", "exact", "modes", "run"]


@pytest.mark.parametrize("name", CALLS)
def test_every_call_has_a_signature_with_defaults_and_a_docstring(name):
    f = getattr(mfstab, name)
    sig = inspect.signature(f)
    keywords = [p for p in sig.parameters.values() if p.kind == p.KEYWORD_ONLY]
    assert len(keywords) >= 4, sig
    assert all(p.default is not p.empty for p in keywords), sig
    assert len(f.__doc__.strip()) > 80


def test_the_signatures_name_the_options_and_the_library_defaults():
    point = inspect.signature(mfstab.point).parameters
    for key in ("kernel", "integration", "arrangement", "weight", "support", "gradient",
                "eulerian_support", "stabilisation", "spacing", "density", "material", "mu",
                "lame_lambda", "k_samples", "zero_tolerance", "imag_tolerance", "no_refine",
                "general_path", "dimension", "F", "lambda1", "lambda2", "lambda3", "shear",
                "rotation"):
        assert key in point, key
    assert point["kernel"].default == "lagrangian" and point["support"].default == 2.0
    assert point["spacing"].default == 1e-3 and point["k_samples"].default == 16
    assert point["no_refine"].default is False and point["F"].default is None
    grid = inspect.signature(mfstab.map).parameters
    assert grid["lambda1"].default == "0.5:3:51" and grid["gamma"].default == "-0.5:0.5:51"
    assert grid["exact"].default is True
    assert list(inspect.signature(mfstab.dispersion).parameters)[:2] == ["F", "ks"]
    assert inspect.signature(mfstab.modes).parameters["solver"].default == "auto"
    assert "log" in inspect.signature(mfstab.run).parameters


def test_the_defaults_shown_are_the_defaults_used():
    # calling with every shown default given explicitly changes nothing
    sig = inspect.signature(mfstab.point)
    given = {k: p.default for k, p in sig.parameters.items() if p.default is not None}
    a = mfstab.point(kernel="eulerian", lambda1=1.1)
    b = mfstab.point(**{**given, "kernel": "eulerian", "lambda1": 1.1})
    assert a["verdict"] == b["verdict"]
    assert a["growth_rate_per_s"] == b["growth_rate_per_s"]
    assert np.array_equal(a["critical_k_rad_per_m"], b["critical_k_rad_per_m"])
