"""Solver edge cases (docs/theory.md, "Solver edge cases"): each solve
returns finite numbers or a typed error, never NaN or a panic, and with
``check=True`` reports its residual and condition estimate.

References used below, none written by this project:
- Euler-Bernoulli cantilever roots of ``cos bL cosh bL = -1``: 1.8751040687,
  4.6940911330 (Blevins, Formulas for Natural Frequency and Mode Shape,
  table 8-1): ``omega_n = (b_n L)^2 sqrt(EI / (m L^4))``.
- A rigid bar of uniform mass ``m`` and length ``L`` pivoting at one end:
  ``I = m L^3 / 3``, so a root spring ``k`` gives ``omega = sqrt(3 k / (m L^3))``
  at zero speed.
- A double root of ``det(lambda^2 M + lambda C + K)``, perturbed by a
  relative ``eps``, splits by ``O(sqrt(eps))`` (Wilkinson, The Algebraic
  Eigenvalue Problem, ch. 2, a 2x2 Jordan block).
"""

import math

import numpy as np
import pytest

import rotormodes as rm

B1, B2 = 1.8751040687, 4.6940911330
R, EA, M, EI = 6.0, 0.0, 10.0, 2.0e5


def _blade(ei_flap=EI, ei_lag=EI, modes=(3, 3, 2)):
    return rm.Blade.uniform(
        radius=R,
        attachment=EA,
        mass=M,
        i_yy=0.01,
        i_zz=0.05,
        ei_flap=ei_flap,
        ei_lag=ei_lag,
        gj=5.0e4,
        modes=modes,
    )


def _cantilever(n_root, ei=EI):
    return n_root**2 * math.sqrt(ei / (M * R**4))


def _finite(m):
    for a in (m.frequency, m.damping_ratio, m.real_roots, m.eigenvalues.real, m.eigenvalues.imag):
        assert np.isfinite(a).all()
    assert m.residual is not None and m.residual <= 1e-8
    assert math.isfinite(m.condition) and m.condition >= 1.0


def test_repeated_frequencies_of_a_symmetric_blade():
    # Equal flap and lag stiffness, clamped, at rest: every bending
    # frequency is double (lag n = flap n), the exact cantilever values.
    rotor = rm.Rotor(_blade(), rm.Retention.clamped())
    m = rotor.modes(rpm=0.0, check=True)
    _finite(m)
    bending = [f for f, k in zip(m.frequency, m.kind, strict=True) if not k.startswith("torsion")]
    for n, root in enumerate((B1, B2)):
        pair = bending[2 * n : 2 * n + 2]
        np.testing.assert_allclose(pair, _cantilever(root), rtol=1e-9)
    # Two independent shapes for each double frequency: one lag, one flap
    # (any orthogonal pair spans the eigenspace; the energies still add to 1).
    kinds = sorted(k.split()[0] for k in m.kind[:2])
    assert kinds == ["flap", "lag"], m.kind[:4]


def test_mode_exactly_at_its_exceptional_point():
    # A lag damper strong enough to make the rigid lag mode critically
    # damped (about c = 2 sqrt(k_xi I) = 7.6e3 N m s for the rigid blade):
    # bisect the damper rate to adjacent floats where the lag pair becomes
    # two real roots, and solve on both sides.
    blade = _blade(ei_lag=4 * EI)

    def rotor(c):
        ret = rm.Retention().root_springs(
            k_y=math.inf, k_z=math.inf, k_xi=2e4, k_beta=1e5, k_theta=1e5
        )
        return rm.Rotor(blade, ret.lag_damper(c_xi=c, eps_xi=1.0))

    def slow_real_roots(c):  # real roots near the rigid lag frequency, 5.3 rad/s
        return int(np.sum(np.abs(rotor(c).modes(rpm=0.0).real_roots) < 20.0))

    lo, hi = 1e3, 8e3
    assert slow_real_roots(lo) == 0 and slow_real_roots(hi) == 2
    while (mid := 0.5 * (lo + hi)) not in (lo, hi):
        if slow_real_roots(mid):
            hi = mid
        else:
            lo = mid
    assert np.nextafter(lo, hi) == hi and abs(lo / (2 * math.sqrt(2e4 * 720.0)) - 1) < 0.1
    below, above = (rotor(c).modes(rpm=0.0, check=True) for c in (lo, hi))
    for m in (below, above):
        _finite(m)
    # Just below: the lag pair, critically damped (zeta -> 1, Im -> 0).
    lag = below.kind.index("lag 1")
    assert below.damping_ratio[lag] > 1 - 1e-9
    # Just above: two real roots where the pair was, a double root split by
    # O(sqrt(eps)) relative (Wilkinson), at the pair's natural frequency.
    new = np.sort(above.real_roots)
    near = new[np.abs(np.abs(new) - below.frequency[lag]) < 1e-3 * below.frequency[lag]]
    assert len(near) == 2, (new, below.frequency[lag])
    assert abs(near[1] - near[0]) <= 1e-6 * abs(near[0])


@pytest.mark.parametrize("ratio", [1e-6, 1e-3, 1e3, 1e9, 1e12, 1e15])
def test_stiffness_ratios_between_elements(ratio):
    # Root flap and lag springs k = ratio * EI / L on a blade of rigidity EI.
    k = ratio * EI / (R - EA)
    ret = rm.Retention().root_springs(k_y=math.inf, k_z=math.inf, k_xi=k, k_beta=k, k_theta=1e5)
    m = rm.Rotor(_blade(), ret).modes(rpm=0.0, check=True)
    _finite(m)
    if ratio <= 1e-3:
        # A soft root spring: the blade turns rigidly about its root.
        np.testing.assert_allclose(m.frequency[:2], math.sqrt(3 * k / (M * R**3)), rtol=3 * ratio)
    if 1e9 <= ratio <= 1e12:
        # A stiff one: the clamped blade, to O(1 / ratio) and roundoff.
        np.testing.assert_allclose(m.frequency[:2], _cantilever(B1), rtol=10 / ratio + 1e-6)
    assert m.warnings == []
    if ratio > 1e12:
        # Past a root frequency 1e4 times the basis's highest, the lowest
        # modes would lose accuracy the residual does not show: the spring is
        # its limit, the rigid element (inf, a constraint), exactly
        # (docs/theory.md §3, "Rigid limits").
        ret = rm.Retention().root_springs(
            k_y=math.inf, k_z=math.inf, k_xi=math.inf, k_beta=math.inf, k_theta=1e5
        )
        rigid = rm.Rotor(_blade(), ret).modes(rpm=0.0, check=True)
        _finite(rigid)
        np.testing.assert_allclose(rigid.frequency[:2], _cantilever(B1), rtol=1e-9)
        np.testing.assert_allclose(m.frequency, rigid.frequency, rtol=1e-12)


def test_constraints_removing_every_root_dof():
    # Every root DOF held, once (the clamp) and redundantly (clamp + hinge +
    # infinite springs): the cantilever blade, whatever the constraint set.
    once = rm.Rotor(_blade(ei_lag=4 * EI), rm.Retention.clamped()).modes(rpm=0.0, check=True)
    ret = (
        rm.Retention.clamped()
        .hinge(kind="both")
        .root_springs(k_y=math.inf, k_z=math.inf, k_xi=math.inf, k_beta=math.inf)
    )
    twice = rm.Rotor(_blade(ei_lag=4 * EI), ret).modes(rpm=0.0, check=True)
    for m in (once, twice):
        _finite(m)
        assert m.n_zero_roots == 0 and len(m.real_roots) == 0
        np.testing.assert_allclose(m.frequency[0], _cantilever(B1), rtol=1e-9)
        np.testing.assert_allclose(m.frequency[1], _cantilever(B1, 4 * EI), rtol=1e-9)
    np.testing.assert_allclose(twice.frequency, once.frequency, rtol=1e-9)
    assert once.warnings == [] and "11 constraint rows but only 5 independent" in twice.warnings[0]


def test_speed_exactly_at_divergence():
    rotor = rm.paper.case("I")
    d = rotor.divergence()
    rpm = d["rpm"]
    assert rpm is not None and rpm > 0
    at = rotor.modes(rpm=rpm, check=True)
    _finite(at)
    # At divergence the stiffness is singular: a static (zero) root, or a
    # root that small beside the next one.
    lowest = min([*np.abs(at.real_roots), *at.frequency])
    assert at.n_zero_roots >= 1 or lowest < 1e-4 * at.frequency[1]
    # Either side: omega^2 of the diverging mode is linear in Omega^2 near
    # divergence, so omega ~ sqrt(rpm_d - rpm) below it.
    f1 = rotor.modes(rpm=rpm * (1 - 1e-4)).frequency[0]
    f2 = rotor.modes(rpm=rpm * (1 - 4e-4)).frequency[0]
    np.testing.assert_allclose(f2 / f1, 2.0, rtol=1e-2)
