"""Design sensitivities (docs/theory.md §8) against references this project
did not write:

- central differences through the public API: each parameter set to
  ``p ± h``, ``p ± 2h`` (``Rotor.with_params``, or the operating point) and the rotor
  solved again; a central difference errs by ``O(h²)`` (any numerical
  analysis text). The core is real-valued, so no complex step;
- masks where no derivative exists: the double bending frequencies of a
  blade with equal flap and lag rigidity on a clamp (Euler-Bernoulli
  cantilever, Blevins, Formulas for Natural Frequency and Mode Shape,
  table 8-1) and a lag mode at its exceptional point (critical damping, a
  2x2 Jordan block; Wilkinson, The Algebraic Eigenvalue Problem, ch. 2),
  both built as in tests/test_edge_cases.py.
"""

import math
import warnings

import numpy as np
import pytest
from test_edge_cases import _blade

import rotormodes as rm

TOL = 1e-6  # normalized: |dλ - dλ_fd| s_p / |λ|


def _solve(rotor, op, name, value):
    if name in op:
        return rotor.modes(**{**op, name: value}).eigenvalues
    return rotor.with_params(**{name: value}).modes(**op).eigenvalues


def _check(rotor, op, names, units=None, tol=TOL):
    """Every valid entry against the fourth-order central difference
    ``(-f(2h) + 8f(h) - 8f(-h) + f(-2h)) / 12h`` at ``h = 3e-4 s_p``
    (``s_p = |p|``, or ``units[name]`` (default 0.1) where ``p = 0``): its
    ``O(h⁴)`` truncation is far below the tolerance, and the step large
    against the round-off of the solves (about 1e-11 of ``|λ|`` with the
    stiff snubbers of Case III, which a weakly coupled entry divides by
    ``h``). Returns the worst normalized error."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = rotor.sensitivities(parameters=names, **op)
    base = rotor.modes(**op)
    np.testing.assert_array_equal(s.eigenvalues, base.eigenvalues)
    assert s.d_eigenvalue.shape == (len(base), len(names))
    worst = 0.0
    for j, name in enumerate(names):
        p = s.values[j]
        sp = abs(p) if p != 0 else (units or {}).get(name, 0.1)
        h = 3e-4 * sp
        sols = {m: _solve(rotor, op, name, p + m * h) for m in (-2, -1, 1, 2)}
        for k, lam in enumerate(s.eigenvalues):
            if not s.valid[k, j]:
                continue
            d = s.d_eigenvalue[k, j]
            # The perturbed eigenvalue nearest the first-order prediction.
            f = {m: v[np.argmin(abs(v - (lam + d * m * h)))] for m, v in sols.items()}
            fd = (-f[2] + 8 * f[1] - 8 * f[-1] + f[-2]) / (12 * h)
            err = abs(fd - d) * sp / abs(lam)
            assert err <= tol, (name, s.kind[k], d, fd, err)
            worst = max(worst, err)
    return s, worst


def _random_rotor(rng, rigid=False):
    u = rng.uniform
    blade = rm.Blade.uniform(
        radius=6.0,
        attachment=u(0.2, 0.6),
        mass=u(8.0, 12.0),
        i_yy=0.01,
        i_zz=0.05,
        ei_flap=u(1.5e5, 2.5e5),
        ei_lag=u(6e5, 9e5),
        gj=u(4e4, 6e4),
        modes=(4, 4, 2),
    )
    xh = u(-0.3, -0.05)
    # One lever and offset for both snubbers (as in the paper's cases), so
    # the bare names `lever` and `h` are one parameter each.
    lever, h = u(0.1, 0.4), u(0.02, 0.08)
    r = rm.Retention()
    if rigid:
        r = r.hinge(at=xh)
    else:
        r = r.root_springs(
            k_y=u(3e5, 9e5),
            k_z=u(3e5, 9e5),
            k_xi=u(1e5, 5e5),
            k_beta=u(1e5, 5e5),
            k_theta=u(2e4, 6e4),
        )
    r = (
        r.pitch_link(
            k_c=math.inf if rigid else u(5e5, 2e6),
            e_theta=u(0.1, 0.2),
            delta3_deg=u(-30, 30),
            hinge=xh,
        )
        .lag_snubber(k_sxi=u(1e5, 3e5), lever=lever, h=h, hinge=xh, c=u(0, 50))
        .flap_snubber(k_sbeta=u(1e5, 1e6), lever=lever, h=h, hinge=xh, c=u(0, 50))
        .lag_damper(c_xi=u(1e4, 1e5), eps_xi=u(0.05, 0.2), k=u(1e5, 5e5), loss_factor=u(0.05, 0.3))
        .point(
            at=[u(-0.2, 0.2), u(-0.2, 0.2), u(-0.2, 0.2)],
            direction=[u(-1, 1), u(-1, 1), u(0.5, 1)],
            k=u(1e5, 5e5),
            c=u(0, 200),
            loss_factor=u(0, 0.2),
        )
        .angular("phi", k=u(1e4, 5e4), c=u(0, 100), loss_factor=u(0, 0.2))
    )
    op = dict(rpm=u(200, 350), collective_deg=u(2, 10), coning_deg=u(1, 5))
    return rm.Rotor(blade, r), op


@pytest.mark.parametrize("seed", range(4))
def test_every_parameter_matches_central_differences(seed):
    # Every name Retention.params lists (bare Table-1 names and part.param),
    # with the operating point: coned, pitched, damped, elastomeric.
    rotor, op = _random_rotor(np.random.default_rng(seed))
    names = sorted(rotor.retention.params) + ["rpm", "collective_deg", "coning_deg"]
    s, worst = _check(rotor, op, names, units={"collective_deg": 1.0, "coning_deg": 1.0})
    assert s.valid.all(), s.warnings
    assert worst > 0


@pytest.mark.parametrize("seed", range(3))
def test_constrained_geometry_matches_central_differences(seed):
    # A hinge and a rigid pitch link: the constraint rows move with the
    # hinge station, δ3, e_θ; the rigid link's k_c has no derivative.
    rotor, op = _random_rotor(np.random.default_rng(100 + seed), rigid=True)
    names = ["hinge.at", "delta3_deg", "e_theta", "pitch_link.hinge", "lever", "h", "c_xi"]
    names += ["k_sxi", "rpm", "coning_deg"]
    s, _ = _check(rotor, op, names, units={"coning_deg": 1.0})
    assert s.valid.all()
    # The rate of a rigid element: masked for every mode, with a reason.
    with pytest.warns(UserWarning, match="infinite"):
        s = rotor.sensitivities(parameters=["k_c", "k_sxi"], **op)
    assert not s.valid[:, 0].any() and s.valid[:, 1].all()
    assert np.isnan(s.d_frequency[:, 0]).all()
    assert all("pitch_link.k_c" in r[0] for r in s.reasons)


def test_flexstrap_and_rpm_match_central_differences():
    # Paper Case III: the strap's Eq. 14 stiffness depends on the root
    # tension, so on the rotor speed.
    rotor = rm.paper.case("III")
    for rpm in (30.0, 120.0, 286.0):
        names = ["length_f", "ei_lag_f", "ei_flap_f", "gj_f", "k_c", "c_xi", "rpm"]
        _check(rotor, dict(rpm=rpm), names, units={"rpm": 10.0})


def test_repeated_eigenvalue_is_masked():
    # Equal flap and lag rigidity on a clamp at rest: double frequencies.
    rotor = rm.Rotor(_blade(), rm.Retention.clamped())
    with pytest.warns(UserWarning, match="repeated eigenvalue"):
        s = rotor.sensitivities(rpm=0.0, parameters=["rpm", "collective_deg"])
    bending = [k for k in range(len(s.kind)) if not s.kind[k].startswith("torsion")]
    for k in bending[:4]:
        assert not s.valid[k].any()
        assert "repeated" in s.reasons[k][0]
        assert np.isnan(s.d_eigenvalue[k]).all()


def test_exceptional_point_is_masked():
    # The lag damper bisected to the rate where the rigid lag pair becomes
    # two real roots (tests/test_edge_cases.py).
    blade = _blade(ei_lag=4 * 2.0e5)

    def rotor(c):
        ret = rm.Retention().root_springs(
            k_y=math.inf, k_z=math.inf, k_xi=2e4, k_beta=1e5, k_theta=1e5
        )
        return rm.Rotor(blade, ret.lag_damper(c_xi=c, eps_xi=1.0))

    def slow(c):
        return int(np.sum(np.abs(rotor(c).modes(rpm=0.0).real_roots) < 20.0))

    lo, hi = 1e3, 8e3
    while (mid := 0.5 * (lo + hi)) not in (lo, hi):
        lo, hi = (lo, mid) if slow(mid) else (mid, hi)
    with pytest.warns(UserWarning, match="exceptional point"):
        s = rotor(lo).sensitivities(rpm=0.0, parameters=["c_xi", "k_xi"])
    lag = s.kind.index("lag 1")
    assert not s.valid[lag].any() and "exceptional" in s.reasons[lag][1]
    others = [k for k in range(len(s.kind)) if k != lag]
    assert s.valid[others].all()
    # Away from it the same derivative is valid and matches.
    _check(rotor(0.5 * lo), dict(rpm=0.0), ["c_xi", "k_xi"])


def test_normalized_table_pandas_html():
    rotor = rm.paper.case("II")
    s = rotor.sensitivities(rpm=286.0, parameters=["c_xi", "k_sxi", "delta3_deg"])
    nf, nz = s.normalized()
    w = np.abs(s.eigenvalues)[:, None]
    np.testing.assert_allclose(nf[:, :2], s.values[:2] / w * s.d_frequency[:, :2], rtol=1e-12)
    np.testing.assert_allclose(nz[:, :2], s.values[:2] / 100 * s.d_damping_ratio[:, :2], rtol=1e-12)
    assert (nf[:, 2] == 0).all()  # δ3 = 0: a zero parameter has no relative change
    # The Eq. 13 lag damper: more damping raises the lag mode's damping ratio.
    assert s.d_damping_ratio[s.kind.index("lag 1"), 0] > 0
    assert "c_xi" in s.table() and "lag 1" in s.table()
    df = s.to_pandas()
    assert len(df) == len(s.kind) * 3 and df["valid"].all()
    assert "<table>" in s._repr_html_()


def test_bad_names_and_types():
    rotor = rm.paper.case("II")
    with pytest.raises(rm.InputError, match="did you mean `c_xi`"):
        rotor.sensitivities(rpm=286.0, parameters=["c_xii"])
    with pytest.raises(rm.InputTypeError, match="parameters"):
        rotor.sensitivities(rpm=286.0, parameters=[1.0])
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.sensitivities(rpm=-1.0, parameters=["c_xi"])


def test_docs_page_runs():
    # The Python blocks of docs/sensitivities.md run as written.
    from test_readme import ROOT, run

    run(ROOT / "docs" / "sensitivities.md")


@pytest.mark.parametrize("start", [2e4, 2.5e5])
def test_solve_for_damping_from_both_sides(start):
    # Paper Case II's lag damper sized for 15 % critical damping of lag 1,
    # starting below and above the answer; checked by a re-solve.
    rotor = rm.paper.case("II", c_xi=start)
    s = rotor.solve_for("c_xi", "lag 1", damping_ratio=0.15, rpm=286.0, bounds=(1e3, 3e5))
    m = rotor.with_params(c_xi=s.value).modes(rpm=286.0)
    assert abs(m.damping_ratio[m.kind.index("lag 1")] - 0.15) < 1e-9
    assert s.iterations <= 8 and s.solves == s.iterations + 2
    # A per-rev target through the rotor speed, and a frequency target.
    f = rotor.solve_for("rpm", "lag 1", per_rev=0.33, rpm=286.0, bounds=(150.0, 400.0))
    m = rotor.modes(rpm=f.value)
    assert abs(m.per_rev[m.kind.index("lag 1")] - 0.33) < 1e-9
    w = rotor.solve_for("k_sxi", "lag 1", frequency=10.0, rpm=286.0, bounds=(0.0, 1e6))
    m = rotor.with_params(k_sxi=w.value).modes(rpm=286.0)
    assert abs(m.frequency[m.kind.index("lag 1")] / 10.0 - 1) < 1e-9


def test_solve_for_errors():
    rotor = rm.paper.case("II")
    with pytest.raises(rm.InputError, match="within reach"):
        rotor.solve_for("c_xi", damping_ratio=0.5, rpm=286.0, bounds=(1e3, 3e5))
    with pytest.raises(rm.InputError, match="exactly one"):
        rotor.solve_for("c_xi", damping_ratio=0.1, per_rev=0.3, rpm=286.0, bounds=(1e3, 3e5))
    with pytest.raises(rm.InputError, match="did you mean"):
        rotor.solve_for("c_xii", damping_ratio=0.1, rpm=286.0, bounds=(1e3, 3e5))


def test_solve_for_bad_arguments_are_typed_errors_naming_the_field():
    rotor = rm.paper.case("II")
    for kwargs, field in [
        (dict(bounds=1e3), "bounds"),
        (dict(bounds=(1e3, 3e5, 5)), "bounds"),
        (dict(bounds=("a", "b")), "bounds"),
        (dict(bounds=(1e4, 1e6), mode=0), "mode"),
    ]:
        args = dict(mode="lag 1", damping_ratio=0.15, rpm=286, bounds=(1e4, 1e6))
        args.update(kwargs)
        with pytest.raises(rm.InputTypeError, match=f"`{field}`"):
            rotor.solve_for("c_xi", **args)
    # An unknown name lists the operating parameters too.
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.solve_for("c_x", mode="lag 1", damping_ratio=0.15, rpm=286, bounds=(1e4, 1e6))
