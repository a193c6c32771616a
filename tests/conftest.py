"""Shared fixtures of the Python tests."""

import os
import subprocess
import sys

import pytest
from shared_build import built_once

try:
    from hypothesis import settings
except ImportError:  # the wheel's smoke tests run with pytest alone
    settings = None
if settings is not None:
    # Hypothesis draws its examples from a seed fixed per test (CI's run is
    # reproducible and cannot fail on a lucky draw);
    # ROTORMODES_HYPOTHESIS_SEED=random searches afresh (docs/developing.md).
    settings.register_profile(
        "rotormodes", derandomize=os.environ.get("ROTORMODES_HYPOTHESIS_SEED") != "random"
    )
    settings.load_profile("rotormodes")


@pytest.fixture(scope="session")
def paper_report(tmp_path_factory):
    """``(directory, stdout)`` of ``rotormodes paper --out DIR``, run once per
    test run (the command-line test and the browser check read the same
    report)."""
    with built_once(tmp_path_factory, "report") as (shared, done):
        out = shared / "report"  # not there before: `--out` creates it
        if not done:
            p = subprocess.run(
                [sys.executable, "-m", "rotormodes.cli", "paper", "--out", str(out)],
                capture_output=True,
                text=True,
                timeout=300,
            )
            assert p.returncode == 0, p.stderr
            (shared / "stdout.txt").write_text(p.stdout)
    return out, (shared / "stdout.txt").read_text()


@pytest.fixture
def bir():
    """Bir's uniform blade (the Wright et al. 1982 cases; SI) as keyword
    arguments of ``Blade.uniform``: radius 31.623 m, hinge at the centre."""
    return dict(
        radius=31.623,
        attachment=0.0,
        mass=100.0,
        i_yy=1.0,
        i_zz=1.0,
        ei_flap=1e8,
        ei_lag=1e9,
        gj=1e5,
    )
