"""The enriched basis's accuracy targets on the whole speed grid of
docs/theory.md §2 ("Accuracy of the basis"), in the release build (the Rust
test `enriched_grid` runs one rotor at one speed; this is its full grid):
paper Cases I-III, Case I's blade clamped, and the tapered, twisted blade
on those roots, at 0, 100, 200, 286 and 400 rpm, the first six frequencies
(relative) and damping ratios (absolute), against the converged cantilever
basis (30, 30, 20), an independent discretization."""

import numpy as np
import pytest

import rotormodes as rm

RPMS = (0.0, 100.0, 200.0, 286.0, 400.0)
REFERENCE = (30, 30, 20)


def uniform(case):
    return rm.paper.case(case).blade


def tapered(case="I"):
    # Case I's blade with mass and inertias falling linearly from 1.25 to
    # 0.75 times Table 2's, rigidities from 1.5 to 0.5 times (GJ 1.4 to 0.6),
    # and -12 degrees of linear twist (docs/theory.md §2).
    b = rm.paper.case("I").blade
    s = b.sections
    span = np.linspace(0.0, b.radius - b.attachment, 11)
    x = span / span[-1]

    def lin(v, a, c):
        return v[0] * (a + c * x)

    return rm.Blade(
        radius=b.radius,
        attachment=b.attachment,
        span=span,
        mass=lin(s["mass"], 1.25, -0.5),
        i_yy=lin(s["i_yy"], 1.25, -0.5),
        i_zz=lin(s["i_zz"], 1.25, -0.5),
        ei_flap=lin(s["ei_flap"], 1.5, -1.0),
        ei_lag=lin(s["ei_lag"], 1.5, -1.0),
        gj=lin(s["gj"], 1.4, -0.8),
        twist_deg=-12.0 * x,
    )


ROTORS = [
    ("I", lambda: uniform("I"), "I"),
    ("II", lambda: uniform("II"), "II"),
    ("III", lambda: uniform("III"), "III"),
    ("I, clamped", lambda: uniform("I"), None),
    ("tapered, I", tapered, "I"),
    ("tapered, II", tapered, "II"),
    ("tapered, III", tapered, "III"),
    ("tapered, clamped", tapered, None),
]


@pytest.mark.parametrize("name, blade, root", ROTORS, ids=[r[0] for r in ROTORS])
def test_enriched_meets_both_targets_on_the_grid(name, blade, root):
    retention = rm.paper.case(root).retention if root else rm.Retention.clamped()
    b = blade()
    reference = rm.Rotor(b, retention).with_modes(REFERENCE)
    # Targets: 1e-4 at (4, 7, 2), N = 18, and 1e-3 at (3, 6, 1), N = 15.
    for modes, target in (((4, 7, 2), 1e-4), ((3, 6, 1), 1e-3)):
        rotor = rm.Rotor(b.with_basis("enriched"), retention).with_modes(modes)
        assert rotor.blade.basis == "enriched" and rotor.blade.reference_rpm == 350.0
        for rpm in RPMS:
            r, m = reference.modes(rpm=rpm), rotor.modes(rpm=rpm)
            df = np.max(np.abs(m.frequency[:6] / r.frequency[:6] - 1.0))
            dz = np.max(np.abs(m.damping_ratio[:6] - r.damping_ratio[:6]))
            assert df < target and dz < target, f"{name} {modes} at {rpm} rpm: {df:.2e} / {dz:.1e}"
