"""Ground resonance (docs/theory.md §7): N identical blades on a hub moving
in x and y, against the classic closed forms (Coleman & Feingold, NACA
Report 1351, 1958; Deutsch's criterion as W. Johnson, Helicopter Theory,
"Mechanical instability", gives it), an independent Floquet analysis of
the rotating-frame equations written here (no multiblade transform), and
the rigid-blade limit of flexible blades."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.ground_resonance import EXAMPLE_HUB, Coleman, LagDamping, load_hub

INF = float("inf")
R, E, MASS = 6.0, 0.3, 10.0  # the uniform test blade: radius, hinge = attachment, kg/m
L = R - E
S_B, I_B = MASS * L**2 / 2, MASS * L**3 / 3  # first moment and inertia about the hinge
NU = math.sqrt(E * S_B / I_B)  # Coleman & Feingold: ν² = e S_b / I_b without a lag spring
M_B = MASS * L


def hinged(ei_lag=1e12, c=0.0, modes=(3, 1, 1)):
    """The uniform blade on a lag hinge at the attachment (flap and pitch
    held), with an angular lag damper of rate ``c`` (N·m·s/rad)."""
    blade = rm.Blade.uniform(
        radius=R,
        attachment=E,
        mass=MASS,
        i_yy=0.01,
        i_zz=0.1,
        ei_flap=1e9,
        ei_lag=ei_lag,
        gj=1e9,
        modes=modes,
    )
    ret = rm.Retention().root_springs(k_y=INF, k_z=INF, k_xi=0.0, k_beta=INF, k_theta=INF)
    return rm.Rotor(blade, ret.angular(dof="xi", c=c))


# -- Coleman & Feingold: the undamped band ----------------------------------


def coleman_unstable(omega, m_hub, k_hub, n=4):
    """Coleman & Feingold's characteristic equation for rigid lagging blades
    on an isotropic undamped hub, in the fixed frame with s = iω:
    I_b (ν²Ω² − (ω − Ω)²)(k − M ω²) − (N/2) S_b² ω⁴ = 0, M the hub mass with
    the blades. Unstable when this real quartic in ω has complex roots."""
    lag = np.poly1d([-1.0, 2 * omega, (NU**2 - 1) * omega**2]) * I_B
    hub = np.poly1d([-m_hub, 0.0, k_hub])
    p = lag * hub - np.poly1d([n / 2 * S_B**2, 0, 0, 0, 0])
    r = np.roots(p.coeffs)
    return np.max(np.abs(r.imag)) > 1e-7 * np.max(np.abs(r))


def coleman_band(m_hub, k_hub):
    """Band edges (rpm) of the closed form, by bisection on the root count."""
    om0 = math.sqrt(k_hub / m_hub) / (1 - NU)
    grid = np.linspace(0.3 * om0, 3 * om0, 400)
    u = np.array([coleman_unstable(o, m_hub, k_hub) for o in grid])
    i = np.nonzero(u)[0]

    def edge(a, b, ua):
        for _ in range(60):
            m = 0.5 * (a + b)
            a, b = (m, b) if coleman_unstable(m, m_hub, k_hub) == ua else (a, m)
        return 0.5 * (a + b) * 30 / math.pi

    return edge(grid[i[0] - 1], grid[i[0]], False), edge(grid[i[-1]], grid[i[-1] + 1], True)


M_HUB, K_HUB = 500.0, 2.0e5
M_TOT = M_HUB + 4 * M_B


def test_coleman_band_of_rigid_blades_on_an_undamped_hub():
    # Coleman & Feingold (1958): rigid lagging blades on an isotropic
    # undamped hub are unstable in a band around the speed where the
    # regressing lag frequency (1 − ν)Ω meets the hub frequency √(k/M);
    # its edges from the closed-form characteristic equation.
    lo, hi = coleman_band(M_TOT, K_HUB)
    meet = math.sqrt(K_HUB / M_TOT) / (1 - NU) * 30 / math.pi
    assert lo < meet < hi
    gr = rm.GroundResonance(hinged(), 4, dict(m_x=M_HUB, m_y=M_HUB, k_x=K_HUB, k_y=K_HUB))
    c = gr.coleman(np.linspace(50, 450, 41))
    assert len(c.unstable_bands) == 1
    ((a, b),) = c.unstable_bands
    assert a == pytest.approx(lo, rel=1e-7) and b == pytest.approx(hi, rel=1e-7)
    assert c.bands[0]["modes"] == ["regressing lag"]
    # Outside the band every mode is neutral (no damping anywhere).
    m = gr.modes(rpm=0.5 * lo)
    assert m.is_stable and np.max(np.abs(m.real_part)) < 1e-9 * np.max(np.abs(m.eigenvalues))


def test_flexible_blades_converge_to_the_rigid_band():
    # The same band for ever stiffer (flexible) blades: the elastic lag modes
    # recede like 1/EI, so the edges approach the closed form of rigid blades
    # (Coleman & Feingold) about tenfold per decade of stiffness.
    lo, hi = coleman_band(M_TOT, K_HUB)
    hub = dict(m_x=M_HUB, m_y=M_HUB, k_x=K_HUB, k_y=K_HUB)
    errs = []
    for ei in (1e6, 1e7, 1e8, 1e9):
        gr = rm.GroundResonance(hinged(ei_lag=ei), 4, hub)
        ((a, b),) = gr.coleman(np.linspace(50, 450, 41)).unstable_bands
        errs.append(max(abs(a / lo - 1), abs(b / hi - 1)))
    assert errs[0] > 1e-4, errs  # a soft blade does differ
    for e1, e2 in zip(errs, errs[1:], strict=False):
        assert e2 < e1 / 5, errs
    assert errs[-1] < 1e-6, errs


# -- Deutsch's criterion ------------------------------------------------------


@pytest.mark.parametrize("scale, zeta_hub", [(300.0, 0.01), (1000.0, 0.01)])
def test_deutsch_criterion_for_an_isotropic_damped_hub(scale, zeta_hub):
    # Deutsch's criterion (W. Johnson, Helicopter Theory, "Mechanical
    # instability"): at the coalescence Ω = ω_x/(1 − ν) the system is stable
    # when the product of the hub's and the lag damping exceeds a bound,
    # C_ζ C_x ≥ (N/2) S_b² ω_x² (1 − ν)/ν. It is the two-mode limit, exact
    # to order of the coupling N S_b²/(2 I_b M) and of the damping ratios
    # squared: the lag damper rate we need converges to it as the hub grows.
    m_hub, k = M_HUB * scale, K_HUB * scale
    m = m_hub + 4 * M_B
    wx = math.sqrt(k / m)
    c_hub = 2 * zeta_hub * math.sqrt(k * m)
    deutsch = 4 / 2 * S_B**2 * wx**2 * (1 - NU) / (NU * c_hub)
    gr = rm.GroundResonance(
        hinged(ei_lag=1e10), 4, dict(m_x=m_hub, m_y=m_hub, k_x=k, k_y=k, c_x=c_hub, c_y=c_hub)
    )
    at = wx / (1 - NU) * 30 / math.pi
    need = gr.required_lag_damping(rpm=(0.8 * at, 1.2 * at), parameter="angular.c", n_rpm=21)
    zeta_lag = deutsch / (2 * I_B * NU * wx / (1 - NU))
    coupling = 4 * S_B**2 / (2 * I_B * m)
    bound = coupling + zeta_hub**2 + zeta_lag**2
    assert need.value == pytest.approx(deutsch, rel=bound)
    assert need.worst_rpm == pytest.approx(at, rel=0.01)  # at the coalescence
    assert need.angular_rate == pytest.approx(need.value, rel=1e-12)  # an angular damper


def test_deutsch_bound_is_only_a_limit():
    # The same construction with a light hub (strong coupling): the two-mode
    # bound no longer holds (the required damping is far off it).
    m = M_HUB * 10 + 4 * M_B
    k = K_HUB * 10
    c_hub = 2 * 0.02 * math.sqrt(k * m)
    wx = math.sqrt(k / m)
    deutsch = 2 * S_B**2 * wx**2 * (1 - NU) / (NU * c_hub)
    gr = rm.GroundResonance(
        hinged(ei_lag=1e10),
        4,
        dict(m_x=M_HUB * 10, m_y=M_HUB * 10, k_x=k, k_y=k, c_x=c_hub, c_y=c_hub),
    )
    at = wx / (1 - NU) * 30 / math.pi
    need = gr.required_lag_damping(rpm=(0.8 * at, 1.2 * at), parameter="angular.c", n_rpm=21)
    assert abs(need.value / deutsch - 1) > 0.05


# -- Floquet: the rotating-frame equations, no multiblade transform ----------

# Hammond (J. AHS 19(4), 1974), as transcribed in SI. Read here as the hub's
# own masses (the model adds the blades' 4 x 94.9 kg); the Floquet check does
# not depend on that reading, both sides using the same masses.
HAMMOND_HUB = dict(
    m_x=8026.6, m_y=3283.6, k_x=1240481.8, k_y=1240481.8, c_x=51078.7, c_y=51078.7 / 2
)


def hammond_rotor(ei_lag, modes=(3, 2, 1)):
    """A blade with Hammond's rigid-blade data about its lag hinge at
    e = 0.3048 m: mass 94.9 kg, S_b = 289.1 kg·m, I_b = 1084.7 kg·m² (a
    linear mass distribution over 5.2734 m has exactly these three moments),
    and his lag damper 4067.5 N·m·s/rad; flap hinged, pitch held."""
    length = 5.273414315577467
    a = np.linalg.solve([[length, length**2 / 2], [length**2 / 2, length**3 / 3]], [94.9, 289.1])
    span = np.array([0.0, length])
    mass = a[0] + a[1] * span
    blade = rm.Blade(
        radius=0.3048 + length,
        attachment=0.3048,
        span=span,
        mass=mass,
        i_yy=[0.01, 0.01],
        i_zz=[0.1, 0.1],
        ei_flap=[2e6, 2e6],
        ei_lag=[ei_lag, ei_lag],
        gj=[1e6, 1e6],
        modes=modes,
    )
    ret = rm.Retention().root_springs(k_y=INF, k_z=INF, k_xi=0.0, k_beta=0.0, k_theta=INF)
    return rm.Rotor(blade, ret.angular(dof="xi", c=4067.5))


def test_hammond_blade_has_hammonds_moments():
    # Hammond's blade data (first moment, inertia) seen through the modal
    # model of a stiff blade: s_t² = S_b²/I_b, k = ν²Ω² with ν² = e S_b/I_b,
    # damping C_ζ/I_b (mass-normalized modes).
    gr = rm.GroundResonance(hammond_rotor(1e12, modes=(3, 1, 1)), 4, HAMMOND_HUB)
    b = gr.blade_model(rpm=200)
    om = 200 * math.pi / 30
    assert b["blade_mass"] == pytest.approx(94.9, rel=1e-12)
    assert b["s_t"][0] ** 2 == pytest.approx(289.1**2 / 1084.7, rel=1e-6)
    assert b["stiffness"][0, 0] / om**2 == pytest.approx(0.3048 * 289.1 / 1084.7, rel=1e-6)
    assert b["damping"][0, 0] == pytest.approx(4067.5 / 1084.7, rel=1e-6)


def floquet_exponents(model, hub, n_blades, omega, steps=2000):
    """Real parts of the characteristic exponents of the rotating-frame
    equations over one revolution (monodromy matrix by fixed-step RK4).
    Blade k at ψ_k = Ωt + 2πk/N: M η̈ + D η̇ + K η = −s_r a_r − s_t a_t with
    the hub acceleration along its radial and lead axes; the hub: M_x ẍ +
    c_x ẋ + k_x x + Σ_k d²/dt²[cos ψ_k s_r·η_k − sin ψ_k s_t·η_k] = 0 (and y),
    the second derivatives expanded by hand."""
    mb, db, kb = model["mass"], model["damping"], model["stiffness"]
    sr, st = model["s_r"], model["s_t"]
    m = len(st)
    n = 2 + n_blades * m
    mx = hub["m_x"] + n_blades * model["blade_mass"]
    my = hub["m_y"] + n_blades * model["blade_mass"]

    def state_matrix(t):
        M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        M[0, 0], M[1, 1] = mx, my
        D[0, 0], D[1, 1], K[0, 0], K[1, 1] = hub["c_x"], hub["c_y"], hub["k_x"], hub["k_y"]
        w = omega
        for k in range(n_blades):
            psi = omega * t + 2 * math.pi * k / n_blades
            c, s = math.cos(psi), math.sin(psi)
            j = slice(2 + k * m, 2 + (k + 1) * m)
            M[j, j], D[j, j], K[j, j] = mb, db, kb
            # Blade: s_r a_r + s_t a_t, a_r = ẍ c + ÿ s, a_t = −ẍ s + ÿ c.
            M[j, 0] = sr * c - st * s
            M[j, 1] = sr * s + st * c
            # Hub x: d²/dt² (c s_r·η − s s_t·η).
            M[0, j] = c * sr - s * st
            D[0, j] = -2 * w * s * sr - 2 * w * c * st
            K[0, j] = -(w**2) * c * sr + w**2 * s * st
            # Hub y: d²/dt² (s s_r·η + c s_t·η).
            M[1, j] = s * sr + c * st
            D[1, j] = 2 * w * c * sr - 2 * w * s * st
            K[1, j] = -(w**2) * s * sr - w**2 * c * st
        mi = np.linalg.inv(M)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-mi @ K, -mi @ D]])

    period = 2 * math.pi / omega
    h = period / steps
    phi = np.eye(2 * n)
    for i in range(steps):
        t = i * h
        a0, a1, a2 = state_matrix(t), state_matrix(t + h / 2), state_matrix(t + h)
        k1 = a0 @ phi
        k2 = a1 @ (phi + h / 2 * k1)
        k3 = a1 @ (phi + h / 2 * k2)
        k4 = a2 @ (phi + h * k3)
        phi = phi + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    rho = np.linalg.eigvals(phi)
    return np.sort(np.log(np.abs(rho)) / period)


@pytest.mark.parametrize(
    "rpm, blade_modes, coning_deg", [(165.0, 1, 0.0), (250.0, 2, 0.0), (210.0, 2, 10.0)]
)
def test_floquet_analysis_of_the_rotating_frame_agrees(rpm, blade_modes, coning_deg):
    # Floquet theory (Hammond 1974): for an anisotropic hub the rotating-frame
    # equations are periodic; the characteristic exponents of their
    # monodromy matrix over one revolution are the fixed-frame eigenvalues of
    # the multiblade equations (real parts; the imaginary parts are defined
    # modulo Ω). Hammond's hub and blade data, a flexible blade with one or
    # two lag modes, unconed and coned (radial first moments).
    gr = rm.GroundResonance(hammond_rotor(4e5), 4, HAMMOND_HUB, blade_modes, coning_deg=coning_deg)
    model = gr.blade_model(rpm)
    modes = gr.modes(rpm)
    ours = np.sort(np.concatenate([[x.real] * (2 if x.imag > 0 else 1) for x in modes.eigenvalues]))
    omega = rpm * math.pi / 30
    theirs = floquet_exponents(model, gr.hub, 4, omega)
    # Coned 10 deg, flap 1 (below lag 2) carries 3 % of the in-plane first
    # moment (sin² β_c) and joins the model (docs/theory.md §7, "Blade modes").
    kept = len(model["kind"])
    assert kept == blade_modes + (coning_deg > 0 and blade_modes > 1)
    assert len(ours) == len(theirs) == 2 * (2 + 4 * kept)
    np.testing.assert_allclose(ours, theirs, atol=1e-6, rtol=0)
    if coning_deg:
        # Coned, the lag modes carry flap motion and a radial first moment
        # (−sin β_c ∫ m w ds); without it the exponents would differ here.
        assert np.all(model["s_r"] != 0)
        flat = {**model, "s_r": np.zeros_like(model["s_r"])}
        assert np.max(np.abs(floquet_exponents(flat, gr.hub, 4, omega) - ours)) > 1e-5


# -- the worked example and the API ------------------------------------------


def test_required_damper_removes_the_band():
    # docs/theory.md §7, "Required lag damping": at the rate found every
    # mode is stable over the range, and 1 % less leaves a band (the root is
    # the least stable mode's damping crossing zero).
    gr = rm.GroundResonance(rm.paper.case("II"), 4, EXAMPLE_HUB)
    need = gr.required_lag_damping(rpm=(0.0, 400.0))
    assert isinstance(need, LagDamping) and need.parameter == "c_xi"
    assert need.undamped_worst < 0 and abs(need.worst_damping_ratio) < 1e-6
    assert need.worst_label == "regressing lag"
    # c_xi acts as C_ξ ε_ξ² on the lag angle (docs/theory.md §3).
    assert need.angular_rate == pytest.approx(need.value * 0.127**2, rel=1e-12)
    rpm = np.linspace(0.0, 400.0, 41)
    ok = rm.GroundResonance(rm.paper.case("II", c_xi=float(need)), 4, EXAMPLE_HUB)
    assert ok.coleman(rpm).unstable_bands == []
    low = rm.GroundResonance(rm.paper.case("II", c_xi=0.99 * need.value), 4, EXAMPLE_HUB)
    ((a, b),) = low.coleman(rpm).unstable_bands
    assert a < need.worst_rpm < b
    # With a margin the rate is higher and the least damping ratio is the margin.
    more = gr.required_lag_damping(rpm=(0.0, 400.0), margin=0.02)
    assert more.value > need.value
    assert more.worst_damping_ratio == pytest.approx(0.02, abs=1e-6)


def test_modes_and_coleman_results():
    gr = rm.GroundResonance(rm.paper.case("II", c_xi=0.0), 4, EXAMPLE_HUB, blade_modes=2)
    assert gr.hub_masses == pytest.approx(
        (2000.0 + 4 * gr.rotor.blade.total_mass, 1500.0 + 4 * gr.rotor.blade.total_mass)
    )
    m = gr.modes(rpm=286)
    assert len(m) == 2 + 4 * 2
    assert set(m.kind) == {
        "regressing lag",
        "progressing lag",
        "hub x",
        "hub y",
        "collective lag",
        "reactionless lag",
    }
    assert len(set(m.labels)) == len(m.labels)
    assert not m.is_stable and m.least_damped()[0] == "regressing lag 1"
    np.testing.assert_allclose(m.real_part, m.eigenvalues.real)
    np.testing.assert_allclose(m.frequency, m.eigenvalues.imag)
    assert "regressing lag 1" in m.table()
    c = gr.coleman(np.linspace(0.0, 400.0, 21))
    assert isinstance(c, Coleman)
    assert c.frequency.shape == (21, 10) and c.rotating.shape == (21, 2)
    # The collective curves are the isolated blade's modes (no hub force):
    # their frequency is the blade solve's rotating-frame one at every speed.
    for j in (1, 2):
        k = c.labels.index(f"collective lag {j}")
        np.testing.assert_allclose(c.frequency[:, k], c.rotating[:, j - 1], rtol=1e-9)
    reg, prog = c.images()
    assert reg.shape == prog.shape == (21, 2)
    header, rows = c.rows()
    assert len(header) == 1 + 3 * 10 and len(rows) == 21
    ((lo, hi),) = c.unstable_bands
    assert c.bands[0]["open_hi"] and hi == 400.0 and 0 < lo < 100


def test_coleman_plot(tmp_path):
    pytest.importorskip("matplotlib")
    gr = rm.GroundResonance(rm.paper.case("II"), 4, EXAMPLE_HUB)
    c = gr.coleman(np.linspace(0.0, 400.0, 21))
    ax = c.plot(title="t")
    assert len(ax.figure.axes) == 2
    assert len(ax.patches) == len(c.bands) == 1  # the band is shaded
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "regressing lag" in labels and "|ω − Ω|" in labels and "ω + Ω" in labels
    ax.figure.savefig(tmp_path / "c.png")
    ax = c.plot(damping=False, images=False, hub_lines=False)
    assert len(ax.figure.axes) == 1


def test_hub_files_and_bad_input(tmp_path):
    f = tmp_path / "hub.toml"
    f.write_text("[hub]\nm_x = 2000.0\nm_y = 1500\nk_x = 1.0e6\nk_y = 0.6e6\nc_x = 2.0e4\n")
    assert load_hub(f) == dict(m_x=2000.0, m_y=1500.0, k_x=1.0e6, k_y=0.6e6, c_x=2.0e4, c_y=0.0)
    rotor = rm.paper.case("II")
    assert rm.GroundResonance(rotor, 4, f).hub == load_hub(f)
    f.write_text("[hub]\nm_x = 2000.0\nm_y = -1.0\nk_x = 1.0e6\nk_y = 0.6e6\n")
    with pytest.raises(rm.InputError, match=r"hub\.toml.*hub\.m_y` \(line 3\).*-1"):
        load_hub(f)
    with pytest.raises(rm.InputError, match="`blades`: 2"):
        rm.GroundResonance(rotor, 2, EXAMPLE_HUB)
    with pytest.raises(rm.InputTypeError, match="`blades`"):
        rm.GroundResonance(rotor, "four", EXAMPLE_HUB)
    with pytest.raises(rm.InputTypeError, match="`hub`"):
        rm.GroundResonance(rotor, 4, [1, 2, 3])
    with pytest.raises(rm.InputError, match="`hub.k_y`: missing"):
        rm.GroundResonance(rotor, 4, dict(m_x=1.0, m_y=1.0, k_x=1.0))
    with pytest.raises(rm.InputError, match="hub key `mass`"):
        rm.GroundResonance(rotor, 4, {**EXAMPLE_HUB, "mass": 1.0})
    with pytest.raises(rm.InputTypeError, match="`hub.c_x`"):
        rm.GroundResonance(rotor, 4, {**EXAMPLE_HUB, "c_x": "soft"})
    with pytest.raises(rm.InputTypeError, match="`rotor`"):
        rm.GroundResonance("II", 4, EXAMPLE_HUB)
    gr = rm.GroundResonance(rotor, 4, EXAMPLE_HUB)
    with pytest.raises(rm.InputError, match=r"`rpm\[1\]`"):
        gr.coleman([100.0, 50.0])
    with pytest.raises(rm.InputTypeError, match="`rpm`"):
        gr.required_lag_damping(rpm=300.0)
    with pytest.raises(rm.InputError, match="`margin`"):
        gr.required_lag_damping(rpm=(0, 400), margin=-0.1)


def run(*args, check=True):
    p = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", *args], capture_output=True, text=True, timeout=300
    )
    if check:
        assert p.returncode == 0, p.stderr
    return p


def test_cli_ground_resonance(tmp_path):
    hub = tmp_path / "hub.toml"
    hub.write_text("[hub]\n" + "".join(f"{k} = {v!r}\n" for k, v in EXAMPLE_HUB.items()))
    case = tmp_path / "case_II.toml"
    case.write_text(rm.io.example_text("II"))
    png, csv = tmp_path / "c.png", tmp_path / "c.csv"
    out = run(
        "ground-resonance",
        str(case),
        "--blades",
        "4",
        "--hub",
        str(hub),
        "--rpm",
        "0:400:21",
        "--plot",
        str(png),
        "--csv",
        str(csv),
        "--required-damping",
    ).stdout
    assert "unstable bands" in out and "regressing lag" in out and "c_xi = 2011" in out
    assert png.stat().st_size > 10_000 and csv.read_text().count("\n") == 22
    data = json.loads(
        run(
            "ground-resonance",
            "--case",
            "II",
            "--blades",
            "4",
            "--hub",
            str(hub),
            "--rpm",
            "0:400:21",
            "--json",
        ).stdout
    )
    gr = rm.GroundResonance(rm.paper.case("II"), 4, EXAMPLE_HUB)
    c = gr.coleman(np.linspace(0, 400, 21))
    assert data["label"] == c.labels and data["blades"] == 4
    assert [(b["lo"], b["hi"]) for b in data["unstable_bands"]] == c.unstable_bands
    np.testing.assert_allclose(data["real_part"], c.real_part)
    p = run("ground-resonance", "--case", "II", "--blades", "2", "--hub", str(hub), check=False)
    assert p.returncode == 2 and "`blades`" in p.stderr and "Traceback" not in p.stderr
    hub.write_text("[hub]\nm_x = 1.0\n")
    p = run("ground-resonance", "--case", "II", "--blades", "4", "--hub", str(hub), check=False)
    assert p.returncode == 2 and "hub.m_y" in p.stderr and "missing" in p.stderr


def test_ground_resonance_doc_examples_run():
    # docs/ground-resonance.md: every Python block runs, and the worked
    # example's numbers there are asserted by the blocks themselves.
    import pathlib
    import re

    doc = pathlib.Path(__file__).resolve().parents[1] / "docs" / "ground-resonance.md"
    blocks = re.findall(r"```python\n(.*?)```", doc.read_text(), flags=re.S)
    assert len(blocks) == 2
    for code in blocks:
        exec(compile(code, str(doc), "exec"), {"print": lambda *a, **k: None})


def test_report_section():
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotormodes.ground_resonance import report_section

    s = report_section()
    assert s.title.startswith("Ground resonance")
    assert "52.4-400.0 rpm" in s.text[1] and "245.4-360.9 rpm" in s.text[2]
    header, rows = s.csv
    assert len(rows) == 81 and header[0] == "rpm"
    assert [r[1] for r in s.table[1]] == ["52.4-400.0 rpm", "245.4-360.9 rpm", "none"]
    fig = s.draw(plt)
    assert len(fig.axes) == 2
    plt.close(fig)
