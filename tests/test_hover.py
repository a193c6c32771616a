"""Hover aeroelastic stability (docs/theory.md §9) against references we
did not write into the solver: closed forms of the rigid blade (W. Johnson,
*Helicopter Theory*, 1980, §§5.1, 9.x; Ormiston & Hodges, J. AHS 17(2),
1972), the rigid flap-lag model of Ormiston & Hodges derived and solved
independently in ``tests/hover_reference.py``, and their paper's
qualitative result for a stiff-inplane rotor."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hover_fe import FEBlade
from hover_reference import RigidFlapLag, spring_matrix
from scipy.integrate import solve_bvp

import rotormodes as rm

INF = float("inf")
RPM = 300.0
OMEGA = RPM * math.pi / 30.0
# Rotor of the comparisons: R = 6 m, 4 blades, γ = 5, σ = 0.05 with a = 5.73
# (m = 0.05·3πρaR²/(4γ), c = γm/(3ρaR)), c_d0 = 0.01, sea level.
R, NB, GAMMA, SIGMA, A, CD, RHO = 6.0, 4, 5.0, 0.05, 5.73, 0.01, 1.225
MASS = SIGMA * 3 * math.pi * RHO * A * R**2 / (NB * GAMMA)
CHORD = GAMMA * MASS / (3 * RHO * A * R)


def near_rigid(offset=0.0, modes=(2, 2, 1)):
    """A near-rigid blade: EI 1e11, GJ 1e9, negligible inertias."""
    return rm.Blade.uniform(
        radius=R,
        attachment=offset,
        mass=MASS,
        i_yy=1e-6,
        i_zz=1e-6,
        ei_flap=1e11,
        ei_lag=1e11,
        gj=1e9,
        modes=modes,
    )


def air(drag=CD):
    return rm.Aerodynamics(
        blades=NB, chord=CHORD, lift_slope=A, drag_coefficient=drag, air_density=RHO
    )


def springs(nu_flap, nu_lag, offset=0.0):
    """Hinge springs giving rotating frequencies ν (per rev) of a rigid blade
    hinged at ``offset`` (Johnson §9: ν_β² = 1 + 3e/2L + K/IΩ², ν_ζ² = 3e/2L + K/IΩ²)."""
    L = R - offset
    inertia = MASS * L**3 / 3
    ratio = 1.5 * offset / L
    return (nu_lag**2 - ratio) * inertia * OMEGA**2, (nu_flap**2 - 1 - ratio) * inertia * OMEGA**2


def rotor_with(k, offset=0.0, delta3=0.0):
    """Hinge at the attachment, springs ``k`` (2×2 over lag, flap), rigid pitch link."""
    kk = np.zeros((5, 5))
    kk[1, 1], kk[1, 3], kk[3, 1], kk[3, 3] = k[0, 0], k[0, 1], k[1, 0], k[1, 1]
    ret = (
        rm.Retention()
        .hinge(at=0.0, kind="both")
        .pitch_link(k_c=INF, e_theta=0.2, delta3_deg=delta3, hinge=0.0)
    )
    if np.any(kk):
        ret = ret.root_stiffness(kk)
    return rm.Rotor(near_rigid(offset), ret)


def reference(k, offset=0.0, delta3=0.0, drag=CD):
    return RigidFlapLag(
        radius=R,
        offset=offset,
        mass=MASS,
        blades=NB,
        chord=CHORD,
        lift_slope=A,
        drag=drag,
        density=RHO,
        omega=OMEGA,
        k=k,
        delta3_deg=delta3,
    )


def pick(h, family):
    k = [i for i, name in enumerate(h.kind) if name == f"{family} 1"]
    assert len(k) == 1, h.kind
    return h.eigenvalues[k[0]]


def test_flap_alone_matches_the_closed_form():
    """Rigid flap hinged at the rotor centre, lag held, λ = 0 (θ = 0), no
    drag: λ/Ω = −γ/16 ± i√(ν² − (γ/16)²) (Johnson, Helicopter Theory §9.2)."""
    for nu in (1.0, 1.15):
        k_beta = (nu**2 - 1) * MASS * R**3 / 3 * OMEGA**2
        ret = rm.Retention().hinge(at=0.0, kind="both").root_springs(k_xi=INF, k_beta=k_beta)
        ret = ret.pitch_link(k_c=INF, e_theta=0.2)
        h = rm.Rotor(near_rigid(), ret).hover(rpm=RPM, collective_deg=0.0, aerodynamics=air(0.0))
        assert h.equilibrium["inflow"] == 0.0 or abs(h.equilibrium["inflow"]) < 1e-12
        lam = pick(h, "flap") / OMEGA
        g = air(0.0).lock_number(near_rigid())
        assert abs(g - GAMMA) < 1e-9 * GAMMA
        want = complex(-g / 16, math.sqrt(nu**2 - (g / 16) ** 2))
        assert abs(lam - want) < 2e-5 * abs(want), (lam, want)


def test_lag_alone_matches_the_closed_form():
    """Rigid lag hinged at the rotor centre, flap held: ζ = (γ/4)(λθ/3 +
    c_d0/2a)/ν_ζ (Johnson). Exact at θ = 0 (drag alone); the λθ term is the
    small-angle limit (φ ≈ U_P/U_T, U ≈ U_T), whose neglected terms are of
    relative order φ² ~ λ²: measured 1.1e-4, 7.1e-5, 8.8e-4 at 2, 4, 8 deg."""
    nu = 0.7
    k_xi = nu**2 * MASS * R**3 / 3 * OMEGA**2
    ret = rm.Retention().hinge(at=0.0, kind="both").root_springs(k_xi=k_xi, k_beta=INF)
    rotor = rm.Rotor(near_rigid(), ret.pitch_link(k_c=INF, e_theta=0.2))
    closed = lambda lam, th: GAMMA / 4 * (lam * th / 3 + CD / (2 * A)) / nu  # noqa: E731
    h = rotor.hover(rpm=RPM, collective_deg=0.0, aerodynamics=air())
    z = -pick(h, "lag").real / abs(pick(h, "lag"))
    assert abs(z - closed(0.0, 0.0)) < 2e-6 * z
    errors = []
    for th in (2.0, 4.0, 8.0):
        h = rotor.hover(rpm=RPM, collective_deg=th, aerodynamics=air())
        lam = h.equilibrium["inflow"]
        z = -pick(h, "lag").real / abs(pick(h, "lag"))
        induced = z - closed(0.0, 0.0)
        errors.append((lam, abs(induced / (GAMMA / 4 * lam * math.radians(th) / 3 / nu) - 1)))
    # The induced-drag part within the small-angle theory's own order, λ².
    assert all(err < lam**2 for lam, err in errors), errors


ROTORS = {
    # articulated: hinge offset 5 %, no springs
    "articulated": dict(offset=0.3, nu=None),
    # soft-inplane hingeless (springs at the centre), R_s = 0
    "soft-inplane": dict(offset=0.0, nu=(1.15, 0.7)),
    # stiff-inplane hingeless, R_s = 0
    "stiff-inplane": dict(offset=0.0, nu=(1.15, 1.4)),
    # soft-inplane with δ3 = 30° on the rigid pitch link
    "soft-inplane, delta3 30": dict(offset=0.0, nu=(1.15, 0.7), delta3=30.0),
}


def case_k(name, theta):
    c = ROTORS[name]
    if c["nu"] is None:
        return np.zeros((2, 2)), c["offset"]
    kl, kf = springs(*c["nu"], c["offset"])
    return spring_matrix(kl, kf, theta, 0.0), c["offset"]


@pytest.mark.parametrize("name", list(ROTORS))
def test_rigid_flap_lag_model_over_collective(name):
    """The near-rigid blade on hinges and springs against the rigid flap-lag
    model derived in tests/hover_reference.py, 0-12 deg: flap and lag
    frequencies and damping, coning, lag angle, inflow, C_T."""
    worst = dict(freq=0.0, zeta=0.0, coning=0.0, lag=0.0, inflow=0.0, ct=0.0)
    guess = (0.0, 0.0, 0.0)
    for th in np.linspace(0.0, 12.0, 7):
        k, e = case_k(name, 0.0)
        d3 = ROTORS[name].get("delta3", 0.0)
        ref = reference(k, e, d3)
        y, lamb, flap = ref.modes(math.radians(th), guess)
        guess = tuple(y)
        h = rotor_with(k, e, d3).hover(rpm=RPM, collective_deg=th, aerodynamics=air())
        eq = h.equilibrium
        for fam, want in (("flap", lamb[flap > 0.5][0]), ("lag", lamb[flap < 0.5][0])):
            got = pick(h, fam)
            worst["freq"] = max(worst["freq"], abs(abs(got) / abs(want) - 1))
            zg, zw = -got.real / abs(got), -want.real / abs(want)
            worst["zeta"] = max(worst["zeta"], abs(zg - zw) / max(abs(zw), 1e-3))
        worst["coning"] = max(worst["coning"], abs(eq["coning_deg"] - math.degrees(y[1])))
        worst["lag"] = max(worst["lag"], abs(eq["lag_deg"] - math.degrees(y[0])))
        worst["inflow"] = max(worst["inflow"], abs(eq["inflow"] - y[2]))
        ct = ref.ct_scale() * ref.loads(y[:2], np.zeros(2), y[2], math.radians(th))[1]
        worst["ct"] = max(worst["ct"], abs(eq["thrust_coefficient"] - ct) / max(abs(ct), 1e-4))
    # Measured (docs/hover.md): frequencies 8e-9 / 1.5e-6 / 5.9e-6, damping
    # 2e-7 / 2e-6 / 5e-5 (relative), coning and lag within 5e-6 deg; the
    # near-rigid blade's own flexibility (EI 1e11) sets the level.
    print(name, worst)
    assert worst["freq"] < 2e-5, worst
    assert worst["zeta"] < 2e-4, worst
    assert worst["coning"] < 2e-5 and worst["lag"] < 2e-5, worst  # degrees
    assert worst["inflow"] < 1e-6 and worst["ct"] < 2e-5, worst


def test_lag_lean_against_the_rigid_model():
    """``steady_lag=False`` (linearized as if the steady lag were zero)
    against the rigid flap-lag model of tests/hover_reference.py linearized
    the same way, articulated rotor at 4, 8, 12 deg: the lag damping with and
    without the lean, and so its worth (docs/hover.md: -0.7 %, -2.2 %,
    -4.3 %)."""
    k, e = case_k("articulated", 0.0)
    ref = reference(k, e)
    rotor = rotor_with(k, e)
    shifts = []
    for th in (4.0, 8.0, 12.0):
        zeta = {}
        for drop in (False, True):
            _, lamb, flap = ref.modes(math.radians(th), drop_lag=drop)
            want = lamb[flap < 0.5][0]
            h = rotor.hover(rpm=RPM, collective_deg=th, aerodynamics=air(), steady_lag=not drop)
            got = pick(h, "lag")
            zw, zg = -want.real / abs(want), -got.real / abs(got)
            assert zg == pytest.approx(zw, rel=1e-4), (th, drop, zg, zw)
            zeta[drop] = (zg, zw)
        shift_got = zeta[True][0] / zeta[False][0] - 1
        shift_want = zeta[True][1] / zeta[False][1] - 1
        assert shift_got == pytest.approx(shift_want, abs=1e-4), (th, shift_got, shift_want)
        shifts.append(shift_got)
    print("lag-lean worth (relative change of the lag damping)", shifts)
    # The lean's worth grows with collective (the steady lag grows with the
    # profile and induced drag).
    assert shifts[0] < 0 and shifts[2] < shifts[1] < shifts[0]


def test_flexible_blade_against_a_finite_element_model():
    """A cantilevered elastic blade in hover at 8 deg against the
    finite-element model of tests/hover_fe.py (cubic Hermite elements, the
    same kinematics and aerodynamics on a discretization of its own,
    linearized by central differences): steady coning, lag and inflow, and
    the lowest three modes (frequency and damping). The FE model converges
    as h⁴ (flap 1 moves 1.4e-4 from 8 to 16 elements, so 16 are within
    about 1e-5); the modal side uses the enriched (8, 10, 4) basis. Its
    exact steady tip twist under the propeller moment is checked against
    the torsion equation GJφ'' = ½Ω²(I_zz − I_yy) sin 2(θ₀ + φ), solved by
    scipy's solve_bvp."""

    props = dict(mass=6.0, i_yy=0.001, i_zz=0.02, ei_flap=3e4, ei_lag=4e5, gj=2e4)
    theta = 8.0
    fe = FEBlade(
        radius=R,
        attachment=0.3,
        theta0=math.radians(theta),
        omega=OMEGA,
        blades=NB,
        chord=0.24,
        lift_slope=A,
        drag=CD,
        density=RHO,
        n_el=16,
        **props,
    )
    # The FE gradient is the complex-step derivative of its own potential.
    x = np.random.default_rng(1).normal(size=fe.ndof) * 0.01
    xc = x.astype(complex)
    xc[7] += 1e-30j
    assert abs(fe.potential(xc).imag / 1e-30 - fe.grad(x)[7]) < 1e-12 * abs(fe.grad(x)[7])
    y = fe.solve()
    lamb, fam, xs, lam = fe.modes(y)
    tip = xs[-6:]
    # u at the tip: the whole span's ∫(v'² + w'²).
    u_tip = -0.5 * np.sum(fe.w * ((fe.v1 @ xs) ** 2 + (fe.w1 @ xs) ** 2))
    length = R - 0.3
    c = OMEGA**2 * (props["i_zz"] - props["i_yy"]) / props["gj"]
    th = math.radians(theta)
    s = np.linspace(0.0, R - 0.3, 100)
    bvp = solve_bvp(
        lambda s, y: np.vstack([y[1], 0.5 * c * np.sin(2 * (th + y[0]))]),
        lambda a, b: np.array([a[0], b[1]]),
        s,
        np.zeros((2, 100)),
        tol=1e-10,
    )
    assert abs(tip[4] - bvp.y[0, -1]) < 1e-6 * abs(bvp.y[0, -1])
    blade = rm.Blade.uniform(radius=R, attachment=0.3, modes=(8, 10, 4), basis="enriched", **props)
    h = rm.Rotor(blade).hover(
        rpm=RPM, collective_deg=theta, aerodynamics=rm.Aerodynamics(blades=NB, chord=0.24)
    )
    eq = h.equilibrium
    assert abs(eq["inflow"] - lam) < 1e-6 * lam, (eq["inflow"], lam)
    coning = math.degrees(math.atan2(tip[2], length + u_tip))
    lag = math.degrees(math.atan2(tip[0], math.hypot(length + u_tip, tip[2])))
    assert abs(eq["coning_deg"] - coning) < 1e-4 * abs(coning), (eq["coning_deg"], coning)
    assert abs(eq["lag_deg"] - lag) < 1e-3 * abs(lag), (eq["lag_deg"], lag)
    # (Flap 3, the fourth mode, moves 4.5e-4 from 8 to 16 elements: the FE's
    # own error there is 3e-5, the size of the difference.)
    for k in range(3):
        got = h.eigenvalues[k]
        assert h.kind[k].split()[0] == fam[k], (h.kind, fam)
        assert abs(abs(got) / abs(lamb[k]) - 1) < 3e-5, (k, got, lamb[k])
        zg, zw = -got.real / abs(got), -lamb[k].real / abs(lamb[k])
        assert abs(zg - zw) < 3e-5, (k, zg, zw)


def test_stiff_inplane_rotor_of_ormiston_and_hodges():
    """Their paper's qualitative result: a stiff-inplane hingeless rotor,
    ν_β = ν_ζ = 1.15, γ = 5 (σ = 0.05, c_d0 = 0.01), loses lag stability
    at high collective when the flexibility is inboard of the pitch bearing
    (R_s = 0) and is stable when it is outboard (R_s = 1). The stability
    boundary of the near-rigid blade (Rotor.hover_stability's crossing)
    matches the rigid reference model's to 1e-3 deg."""
    kl, kf = springs(1.15, 1.15)
    coll = np.linspace(0.0, 20.0, 11)
    # R_s = 0: the springs do not turn with pitch (root_springs).
    ret = rm.Retention().hinge(at=0.0, kind="both").root_springs(k_xi=kl, k_beta=kf)
    rotor = rm.Rotor(near_rigid(), ret.pitch_link(k_c=INF, e_theta=0.2))
    s = rotor.hover_stability(rpm=RPM, collective_deg=coll, aerodynamics=air())
    lag = s.kind.index("lag 1")
    z = s.damping_ratio[:, lag]
    assert z[0] > 0 and z[-1] < 0 and not s.stable[-1]
    (edge,) = s.crossings(lag)
    ref = reference(spring_matrix(kl, kf, 0.0, 0.0))
    zr = []
    guess = (0.0, 0.0, 0.0)
    for th in coll:
        y, lamb, flap = ref.modes(math.radians(th), guess)
        guess = tuple(y)
        lagr = lamb[flap < 0.5][0]
        zr.append(-lagr.real / abs(lagr))
    zr = np.array(zr)
    assert np.max(np.abs(z - zr)) < 1e-6, np.max(np.abs(z - zr))
    i = int(np.argmax(zr < 0))
    edge_ref = coll[i - 1] + (coll[i] - coll[i - 1]) * zr[i - 1] / (zr[i - 1] - zr[i])
    assert abs(edge - edge_ref) < 1e-3, (edge, edge_ref)
    assert 8.0 < edge < 14.0
    # R_s = 1: the springs turn with the pitch θ (a root stiffness per point).
    for th in coll:
        h = rotor_with(spring_matrix(kl, kf, math.radians(th), 1.0)).hover(
            rpm=RPM, collective_deg=th, aerodynamics=air()
        )
        lagh = pick(h, "lag")
        assert -lagh.real / abs(lagh) > 0.0, th
        assert h.is_stable
