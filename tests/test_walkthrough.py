"""docs/model-your-own-rotor.md runs as written, prints what it shows, and every
number it states is what the code gives and, where one exists, what a closed
form gives:

- classical rigid-blade theory (W. Johnson, Helicopter Theory, rotating flap
  and lag of a hinged blade): (w_beta/W)^2 = 1 + eS/I + K/(I W^2),
  (w_xi/W)^2 = eS/I + K/(I W^2), zeta = C eps^2 / (2 I w_xi), with
  S = int m (r - e) dr, I = int m (r - e)^2 dr; for a uniform blade
  eS/I = 3e/(2L), I = m L^3/3;
- the two-degree-of-freedom rigid-blade divergence on k_y and k_xi (paper
  Eq. 15, written out here as a 2x2 determinant, and for any mass
  distribution);
- the Euler end stiffness of a cantilever, 12EI/l^3, -6EI/l^2, 4EI/l;
- rigid-body kinematics of a point element (docs/theory.md §1, §3).

The integrals are done here with scipy.integrate.quad over the section
table, independently of the walkthrough's own midpoint rule.
"""

from __future__ import annotations

import contextlib
import importlib.util
import io
import os
import pathlib
import re
import shlex

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

import rotormodes as rm
from rotormodes import cli

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "model-your-own-rotor.md"
FIGURE_SCRIPT = ROOT / "docs" / "figures" / "retention_geometry.py"
FIGURE_PNG = ROOT / "docs" / "figures" / "retention-geometry.png"
FENCE = re.compile(r"```(\w*)\n(.*?)```", re.S)
RPM = 270.0
OMEGA = RPM * np.pi / 30.0
INF = float("inf")


def fenced_blocks(text):
    """(language, body, start, end) of every fenced block, in order."""
    return [(m.group(1), m.group(2), m.start(), m.end()) for m in FENCE.finditer(text)]


def python_examples(text):
    """Each ```python block with the ```text block that directly follows it
    (its printed output), or None."""
    blocks = fenced_blocks(text)
    out = []
    for k, (lang, body, _, end) in enumerate(blocks):
        if lang != "python":
            continue
        expected = None
        if k + 1 < len(blocks):
            nlang, nbody, nstart, _ = blocks[k + 1]
            if nlang == "text" and text[end:nstart].strip() == "":
                expected = nbody
        out.append((body, expected))
    return out


NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\d+)(?:[eE][-+]?\d+)?")


def assert_same_output(expected, got, where):
    """The printed output matches the documented one: the same words, the same
    integers, and each decimal number within one unit of its last printed
    digit (so the sign of a printed zero and round-off do not matter)."""
    words_e = " ".join(NUMBER.sub("#", expected).split())
    words_g = " ".join(NUMBER.sub("#", got).split())
    assert words_e == words_g, f"{where}: text differs\n{expected}\n---\n{got}"
    ne, ng = NUMBER.findall(expected), NUMBER.findall(got)
    assert len(ne) == len(ng), where
    for a, b in zip(ne, ng, strict=True):
        m = re.fullmatch(r"[-+]?\d+(?:\.(\d*))?(?:[eE]([-+]?\d+))?", a)
        decimals, exponent = m.group(1), m.group(2)
        if decimals is None and exponent is None:
            assert a.lstrip("+") == b.lstrip("+"), f"{where}: {a} != {b}"
            continue
        ulp = 10.0 ** (int(exponent or 0) - len(decimals or ""))
        assert abs(float(a) - float(b)) <= ulp * 1.0001, f"{where}: {a} != {b}\n{got}"


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    """Runs every Python block of the walkthrough, in order, in one namespace
    and in a scratch directory; returns the namespace, the outputs and the
    directory."""
    import matplotlib.pyplot as plt

    workdir = tmp_path_factory.mktemp("walkthrough")
    ns: dict = {}
    outputs = []
    old = os.getcwd()
    os.chdir(workdir)
    try:
        for k, (code, expected) in enumerate(python_examples(DOC.read_text())):
            buf = io.StringIO()
            with contextlib.redirect_stdout(buf):
                exec(compile(code, f"{DOC.name} block {k + 1}", "exec"), ns)
            outputs.append((k + 1, expected, buf.getvalue()))
    finally:
        os.chdir(old)
        plt.close("all")
    return ns, outputs, workdir


# --- the section table, integrated independently --------------------------------


def section_integral(blade, f):
    """int_0^L m(s) f(s) ds over the linearly interpolated section table,
    interval by interval (exact up to quad's tolerance)."""
    span = blade.sections["span"]
    mass = blade.sections["mass"]
    return sum(
        quad(lambda s: np.interp(s, span, mass) * f(s), a, b, epsabs=0, epsrel=1e-13)[0]
        for a, b in zip(span[:-1], span[1:], strict=True)
    )


def rigid_moments(blade, e):
    """S = int m (r - e) dr and I = int m (r - e)^2 dr, r = e_a + s."""
    ea = blade.attachment
    return (
        section_integral(blade, lambda s: ea + s - e),
        section_integral(blade, lambda s: (ea + s - e) ** 2),
    )


def stiffened(blade, factor=1e6):
    """The same blade with every rigidity times `factor` (a rigid blade in the limit)."""
    sec = blade.sections
    return rm.Blade(
        radius=blade.radius,
        attachment=blade.attachment,
        span=sec["span"],
        mass=sec["mass"],
        i_yy=sec["i_yy"],
        i_zz=sec["i_zz"],
        ei_flap=sec["ei_flap"] * factor,
        ei_lag=sec["ei_lag"] * factor,
        gj=sec["gj"] * factor,
        twist_deg=sec["twist_deg"],
        modes=blade.modes,
    )


def index_of(modes, name):
    return modes.kind.index(name)


# --- (a) the blocks run and print what the doc shows ------------------------------


def test_walkthrough_blocks_run_and_print_what_the_doc_shows(walk):
    _, outputs, workdir = walk
    assert len(outputs) >= 10
    shown = [(k, e, g) for k, e, g in outputs if e is not None]
    assert len(shown) >= 10
    for k, expected, got in outputs:
        if expected is None:
            assert got == "", f"block {k} prints but the doc shows no output"
        else:
            assert_same_output(expected, got, f"block {k}")
    for name in ("articulated-campbell.png", "hingeless-campbell.png"):
        assert (workdir / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_output_comparison_is_strict():
    # The comparison that checks the doc's printed numbers can fail.
    assert_same_output("lag 1 0.2862/rev", "lag 1 0.2863/rev", "ok")
    with pytest.raises(AssertionError):
        assert_same_output("lag 1 0.2862/rev", "lag 1 0.2864/rev", "x")
    with pytest.raises(AssertionError):
        assert_same_output("lag 1 0.2862/rev", "lag 2 0.2862/rev", "x")
    with pytest.raises(AssertionError):
        assert_same_output("7.6e-04", "7.8e-04", "x")
    assert_same_output("zeta -0.000000", "zeta  0.000000", "ok")


# --- (b) the figure ---------------------------------------------------------------


def load_figure_module():
    spec = importlib.util.spec_from_file_location("retention_geometry", FIGURE_SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_retention_figure_builds(tmp_path):
    mod = load_figure_module()
    out = mod.main(tmp_path / "geometry.png")
    data = pathlib.Path(out).read_bytes()
    width, height = png_size(data)
    assert 600 <= width <= 1600 and 600 <= height <= 1600
    assert 20_000 < len(data) < 200_000


def test_committed_figure_is_the_one_the_doc_shows():
    assert "figures/retention-geometry.png" in DOC.read_text()
    data = FIGURE_PNG.read_bytes()
    png_size(data)
    assert len(data) < 200_000


def test_figure_geometry_is_the_codes():
    # The figure places the elements where docs/theory.md §3 and the
    # Retention builders put them.
    mod = load_figure_module()
    assert mod.X_H <= 0
    assert mod.X_PL == pytest.approx(mod.X_H + mod.E_THETA * np.tan(mod.DELTA3))
    assert mod.X_SN == pytest.approx(mod.X_H - mod.LEVER)


# --- (c) hinge(...) or infinite root_springs(...) ---------------------------------


@pytest.mark.parametrize("rpm", [0.0, 150.0, 270.0, 400.0])
def test_hinge_at_attachment_is_infinite_root_springs(walk, rpm):
    ns, _, _ = walk
    blade = ns["blade"]

    def rest(r):
        r = r.root_springs(k_xi=4.0e5, k_beta=1.5e5, k_theta=1.0e3)
        return r.pitch_link(k_c=5.0e5, e_theta=0.2, delta3_deg=10.0).lag_damper(
            c_xi=1.5e5, eps_xi=0.15
        )

    hinge = rest(rm.Retention().hinge(at=0.0, kind="both"))
    springs = rest(rm.Retention().root_springs(k_y=INF, k_z=INF))
    a = rm.Rotor(blade, hinge).modes(rpm=rpm)
    b = rm.Rotor(blade, springs).modes(rpm=rpm)
    assert len(a) == len(b)
    np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=1e-10, atol=0)
    np.testing.assert_allclose(a.real_roots, b.real_roots, rtol=1e-10, atol=1e-12)


def test_walkthrough_hinge_and_springs_agree(walk):
    ns, _, _ = walk
    la, lb = ns["la"], ns["lb"]
    assert len(la) == len(lb) > 6
    np.testing.assert_allclose(la, lb, rtol=1e-10, atol=0)


def test_hinge_inboard_is_points_plus_the_cuff_term(walk):
    # "two rigid point elements at the hinge would give the kinematics but not
    # the cuff term": at rest (T0 = 0) they agree; rotating, they agree once the
    # cuff's T0*l is added on xi and beta, T0 = W^2 int m r dr.
    ns, _, _ = walk
    blade, x_h = ns["blade"], ns["x_h"]

    def with_link(r):
        return r.pitch_link(k_c=5.0e5, e_theta=0.2, delta3_deg=15.0, hinge=x_h)

    hinge = rm.Rotor(blade, with_link(rm.Retention().hinge(at=x_h, kind="both")))

    def points(k_cuff):
        r = (
            rm.Retention()
            .point(at=[x_h, 0, 0], direction=[0, 1, 0], k=INF)
            .point(at=[x_h, 0, 0], direction=[0, 0, 1], k=INF)
        )
        if k_cuff:
            r = r.angular("xi", k=k_cuff).angular("beta", k=k_cuff)
        return rm.Rotor(blade, with_link(r))

    np.testing.assert_allclose(
        hinge.modes(rpm=0).eigenvalues, points(0).modes(rpm=0).eigenvalues, rtol=1e-10
    )
    t0 = OMEGA**2 * section_integral(blade, lambda s: blade.attachment + s)
    cuff = t0 * (-x_h)
    np.testing.assert_allclose(
        hinge.modes(rpm=RPM).eigenvalues, points(cuff).modes(rpm=RPM).eigenvalues, rtol=1e-10
    )
    bare = points(0).modes(rpm=RPM).frequency[:2]
    assert np.all(np.abs(bare / hinge.modes(rpm=RPM).frequency[:2] - 1) > 1e-3)


# --- (d) the numbers the walkthrough states --------------------------------------


def test_blade_numbers(walk):
    ns, _, _ = walk
    blade = ns["blade"]
    text = DOC.read_text()
    assert blade.length == 7.0
    assert blade.total_mass == pytest.approx(section_integral(blade, lambda s: 1.0), rel=1e-12)
    assert "blade mass 80.25 kg" in walk[1][0][2]
    assert f"{OMEGA:.2f}" == "28.27" and "28.27 rad/s" in text
    assert f"{OMEGA * blade.radius:.0f}" == "212" and "tip speed 212 m/s" in text
    e = blade.attachment + ns["x_h"]
    assert e == 0.375 and e / blade.radius == 0.05
    # the twist table is linear, -10 deg over the span
    np.testing.assert_allclose(
        blade.sections["twist_deg"], -10 * blade.sections["span"] / 7.0, atol=0.005
    )


def test_basis_change_estimates_the_basis_error(walk):
    # "(4, 4, 2) against (8, 8, 4): 7.6e-04" estimates the error of the default
    # basis: against a converged (20, 20, 10) basis it is within a factor 1.5.
    ns, _, _ = walk
    rotor = ns["rotor"]
    change = ns["change"]
    stated = np.max(np.abs(change[0] / change[1] - 1))
    assert f"{stated:.1e}" == "7.6e-04"
    ref = rotor.with_modes((20, 20, 10)).modes(rpm=RPM).frequency[:6]
    err = np.max(np.abs(change[0] / ref - 1))
    assert stated / 1.5 < err < stated * 1.5


def test_articulated_against_rigid_blade_theory(walk):
    ns, _, _ = walk
    blade, x_h, modes = ns["blade"], ns["x_h"], ns["modes"]
    e = blade.attachment + x_h
    s_e, i_e = rigid_moments(blade, e)
    flap = np.sqrt(1 + e * s_e / i_e)
    lag = np.sqrt(e * s_e / i_e)
    zeta = 1.0e5 * 0.15**2 / (2 * i_e * lag * OMEGA)
    # the walkthrough's own midpoint integration gives the closed form
    assert ns["rigid_flap"] == pytest.approx(flap, rel=1e-8)
    assert ns["rigid_lag"] == pytest.approx(lag, rel=1e-8)
    assert ns["rigid_zeta"] == pytest.approx(zeta, rel=1e-8)
    assert (f"{flap:.4f}", f"{lag:.4f}", f"{zeta:.4f}") == ("1.0401", "0.2860", "0.1145")
    # "They agree to within 0.1 % in frequency and 0.5 % in damping"
    i_f, i_l = index_of(modes, "flap 1"), index_of(modes, "lag 1")
    assert abs(modes.per_rev[i_f] / flap - 1) < 1e-3
    assert abs(modes.per_rev[i_l] / lag - 1) < 1e-3
    assert abs(modes.damping_ratio[i_l] / zeta - 1) < 5e-3
    # Rayleigh: without the damper, the elastic blade is below the rigid one
    undamped = ns["rotor"].with_params(c_xi=0.0).modes(rpm=RPM)
    assert undamped.per_rev[index_of(undamped, "lag 1")] < lag
    assert undamped.per_rev[index_of(undamped, "flap 1")] < flap


def test_stiffened_blade_is_the_rigid_blade(walk):
    # "a copy of this blade 10^6 times stiffer, on this root with delta3 = 0,
    # reproduces the rigid-blade numbers to 1e-6; with delta3 = 15 deg ... moves
    # flap 1 by a few parts per million"
    ns, _, _ = walk
    blade, x_h = ns["blade"], ns["x_h"]
    e = blade.attachment + x_h
    s_e, i_e = rigid_moments(blade, e)
    flap, lag = np.sqrt(1 + e * s_e / i_e), np.sqrt(e * s_e / i_e)
    zeta = 1.0e5 * 0.15**2 / (2 * i_e * lag * OMEGA)
    stiff = rm.Rotor(stiffened(blade), ns["articulated"])
    m0 = stiff.with_params(delta3_deg=0.0).modes(rpm=RPM)
    assert abs(m0.per_rev[index_of(m0, "flap 1")] / flap - 1) < 1e-6
    assert abs(m0.per_rev[index_of(m0, "lag 1")] / lag - 1) < 1e-6
    assert abs(m0.damping_ratio[index_of(m0, "lag 1")] / zeta - 1) < 1e-6
    m15 = stiff.modes(rpm=RPM)
    shift = abs(m15.per_rev[index_of(m15, "flap 1")] / flap - 1)
    assert 1e-6 < shift < 1e-5
    assert abs(m15.per_rev[index_of(m15, "lag 1")] / lag - 1) < 1e-6


def test_uniform_rigid_blade_closed_form():
    # The uniform special case quoted in the walkthrough: eS/I = 3e/(2L),
    # I = m L^3/3, with springs K on the hinge.
    e, radius, m = 0.4, 7.5, 10.0
    length = radius - e
    k_beta, k_xi = 2.0e4, 3.0e4
    blade = rm.Blade.uniform(
        radius=radius,
        attachment=e,
        mass=m,
        i_yy=0.003,
        i_zz=0.12,
        ei_flap=1.5e11,
        ei_lag=3.0e12,
        gj=1.0e11,
    )
    ret = rm.Retention().hinge(at=0.0, kind="both").root_springs(k_xi=k_xi, k_beta=k_beta)
    ret = ret.angular("phi", k=INF)
    modes = rm.Rotor(blade, ret).modes(rpm=RPM)
    inertia = m * length**3 / 3
    flap = np.sqrt(1 + 3 * e / (2 * length) + k_beta / (inertia * OMEGA**2))
    lag = np.sqrt(3 * e / (2 * length) + k_xi / (inertia * OMEGA**2))
    assert abs(modes.per_rev[index_of(modes, "flap 1")] / flap - 1) < 1e-6
    assert abs(modes.per_rev[index_of(modes, "lag 1")] / lag - 1) < 1e-6


def test_energy_shares_and_twist_coupling(walk):
    # "Flap 3 and lag 2 are coupled by the twist (about a tenth of each one's
    # energy is in the other family)"; the damper reaches flap and torsion
    # modes only through that coupling.
    ns, _, _ = walk
    modes = ns["modes"]
    f3, l2 = index_of(modes, "flap 3"), index_of(modes, "lag 2")
    assert 0.08 < modes.energy_fractions[f3, 0] < 0.12
    assert 0.08 < modes.energy_fractions[l2, 1] < 0.12
    sec = ns["blade"].sections
    flat = rm.Blade(
        radius=7.5,
        attachment=0.5,
        span=sec["span"],
        mass=sec["mass"],
        i_yy=sec["i_yy"],
        i_zz=sec["i_zz"],
        ei_flap=sec["ei_flap"],
        ei_lag=sec["ei_lag"],
        gj=sec["gj"],
    )
    m = rm.Rotor(flat, ns["articulated"]).modes(rpm=RPM)
    for j, name in enumerate(m.kind[:8]):
        if not name.startswith("lag"):
            assert m.energy_fractions[j, 0] < 1e-9, name
            assert abs(m.damping_ratio[j]) < 1e-9, name


@pytest.mark.parametrize("e_theta", [0.2, -0.2])
def test_sign_conventions_of_pitch_link_and_snubber(walk, e_theta):
    # "A rigid link makes phi0 = -tan(delta3) beta" for a leading- or a
    # trailing-edge horn, and "a rigid snubber makes phi0 = (lever/h) xi": the
    # root DOFs of the modes, read from the eigenvectors (order v0, xi, lag
    # modes, w0, beta, flap modes, phi0, torsion modes).
    ns, _, _ = walk
    blade, x_h = ns["blade"], ns["x_h"]
    nv, nw, _ = blade.modes
    i_xi, i_beta, i_phi = 1, nv + 2 + 1, nv + 2 + nw + 2
    link = rm.Retention().hinge(at=x_h, kind="both")
    link = link.pitch_link(k_c=INF, e_theta=e_theta, delta3_deg=20.0, hinge=x_h)
    m = rm.Rotor(blade, link).modes(rpm=RPM)
    checked = 0
    for j in range(6):
        q = m.vectors[:, j]
        if abs(q[i_beta]) > 1e-3 * np.max(np.abs(q)):
            assert q[i_phi] / q[i_beta] == pytest.approx(-np.tan(np.radians(20.0)), rel=1e-9)
            checked += 1
    assert checked >= 2
    snub = rm.Retention().hinge(at=x_h, kind="both").pitch_link(k_c=5.0e5, e_theta=e_theta)
    snub = snub.lag_snubber(k_sxi=INF, lever=0.1, h=0.05, hinge=x_h)
    m = rm.Rotor(blade, snub).modes(rpm=RPM)
    q = m.vectors[:, index_of(m, "lag 1")]
    assert q[i_phi] / q[i_xi] == pytest.approx(0.1 / 0.05, rel=1e-9)


def test_lag_snubber_numbers(walk):
    ns, _, _ = walk
    blade, x_h = ns["blade"], ns["x_h"]
    e = blade.attachment + x_h
    s_e, i_e = rigid_moments(blade, e)
    k_xi = 4.0e6 * 0.10**2
    assert k_xi == pytest.approx(4.0e4, rel=1e-15)
    rigid = np.sqrt(e * s_e / i_e + k_xi / (i_e * OMEGA**2))
    assert f"{rigid:.4f}" == "0.3507"
    m = ns["snubbed"]
    assert index_of(m, "lag 1") == 0
    stiff = rm.Rotor(stiffened(blade), ns["with_snubber"]).modes(rpm=RPM)
    assert abs(stiff.per_rev[index_of(stiff, "lag 1")] / rigid - 1) < 1e-6
    undamped = rm.Rotor(blade, ns["with_snubber"].with_params(c_xi=0.0)).modes(rpm=RPM)
    assert undamped.per_rev[0] < rigid
    # the snubber raises lag 1 and lowers its damping ratio
    assert m.per_rev[0] > ns["modes"].per_rev[0]
    assert m.damping_ratio[0] < ns["modes"].damping_ratio[0]


def test_articulated_campbell_numbers(walk):
    ns, _, _ = walk
    rotor, campbell = ns["rotor"], ns["campbell"]
    blade, x_h = ns["blade"], ns["x_h"]
    # lag 1 damping at 50 rpm: the code, and the rigid-blade zeta, which falls like 1/W
    j = campbell.kind.index("lag 1")
    at50 = rotor.modes(rpm=50.0)
    i50 = list(campbell.rpm).index(50.0)
    assert campbell.damping_ratio[i50, j] == pytest.approx(
        at50.damping_ratio[index_of(at50, "lag 1")], rel=1e-9
    )
    e = blade.attachment + x_h
    s_e, i_e = rigid_moments(blade, e)
    omega50 = 50 * np.pi / 30
    zeta50 = 1.0e5 * 0.15**2 / (2 * i_e * np.sqrt(e * s_e / i_e) * omega50)
    assert abs(campbell.damping_ratio[i50, j] / zeta50 - 1) < 5e-3
    assert f"{zeta50:.3f}" == "0.618"
    # overdamped below about 31 rpm, where the rigid-blade zeta (falling like
    # 1/W) reaches 1: a real root on the grid at 30 rpm, oscillatory at 40
    assert 30 < 50 * zeta50 < 32
    i30, i40 = list(campbell.rpm).index(30.0), list(campbell.rpm).index(40.0)
    assert campbell.frequency[i30, j] == 0.0 and campbell.real_part[i30, j] < 0
    assert campbell.frequency[i40, j] > 0 and campbell.kind_at[i40][j] == "lag 1"

    # flap 2 crosses 3/rev at 210 rpm: a root of the solved frequency, not the
    # interpolated Campbell curve
    def flap2_minus_3rev(rpm):
        m = rotor.modes(rpm=rpm)
        return m.frequency[index_of(m, "flap 2")] - 3 * rpm * np.pi / 30

    crossing = brentq(flap2_minus_3rev, 100.0, 300.0, xtol=1e-6)
    assert f"{crossing:.0f}" == "210"
    assert crossing < RPM


def test_articulated_does_not_diverge(walk):
    ns, _, _ = walk
    assert ns["rotor"].divergence_rpm() is None
    # the lag stiffness about the hinge, W^2 e S, is positive at every speed
    e = ns["blade"].attachment + ns["x_h"]
    assert e * rigid_moments(ns["blade"], e)[0] > 0


def test_hingeless_numbers(walk):
    ns, _, _ = walk
    blade, soft, m = ns["blade"], ns["soft"], ns["soft_modes"]
    i_l, i_f = index_of(m, "lag 1"), index_of(m, "flap 1")
    assert m.per_rev[i_l] < 1.0 < m.per_rev[i_f]  # soft in-plane
    assert m.damping_ratio[-1] > 0.5  # the unconverged top of the basis
    e = blade.attachment
    s_e, i_e = rigid_moments(blade, e)
    lag = np.sqrt(e * s_e / i_e + 4.0e5 / (i_e * OMEGA**2))
    flap = np.sqrt(1 + e * s_e / i_e + 1.5e5 / (i_e * OMEGA**2))
    assert (f"{lag:.3f}", f"{flap:.3f}") == ("0.739", "1.129")
    assert f"{100 * (lag / m.per_rev[i_l] - 1):.0f}" == "11"
    # Rayleigh: the undamped elastic blade lies below the rigid one
    undamped = soft.with_params(c_xi=0.0).modes(rpm=RPM)
    assert undamped.per_rev[index_of(undamped, "lag 1")] < lag
    assert undamped.per_rev[index_of(undamped, "flap 1")] < flap
    # the same root with k_y rigid on the stiffened blade is the rigid blade
    rigid_root = stiffened(blade)
    stiff = rm.Rotor(rigid_root, ns["hingeless"].with_params(k_y=INF)).modes(rpm=RPM)
    assert abs(stiff.per_rev[index_of(stiff, "lag 1")] / lag - 1) < 1e-6
    assert abs(stiff.per_rev[index_of(stiff, "flap 1")] / flap - 1) < 1e-6


def rigid_divergence_rpm(blade, k_y, k_xi):
    """Rigid blade on k_y (v0) and k_xi at the attachment: the smallest X = W^2
    with det(K0 + X K2) = 0, K0 = diag(k_y, k_xi), K2 from the centrifugal
    energy of v = v0 + s xi: [[-M, -S1], [-S1, e_a S1]] (M = int m, S1 = int m s)."""
    mass = section_integral(blade, lambda s: 1.0)
    s1 = section_integral(blade, lambda s: s)
    ea = blade.attachment
    # (k_y - X M)(k_xi + X ea S1) - X^2 S1^2 = 0
    a = -(mass * ea * s1 + s1 * s1)
    b = k_y * ea * s1 - k_xi * mass
    c = k_y * k_xi
    roots = np.roots([a, b, c])
    x = min(r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0)
    return np.sqrt(x) * 30 / np.pi


def test_hingeless_divergence(walk):
    ns, _, _ = walk
    blade, soft = ns["blade"], ns["soft"]
    div = ns["div"]
    assert f"{div:.1f}" == "673.0" and f"{div / RPM:.2f}" == "2.49"
    rigid = rigid_divergence_rpm(blade, 2.0e6, 4.0e5)
    # the rigid blade is a trial motion of the elastic one: the elastic blade
    # diverges first; a stiffened blade diverges where the 2x2 determinant says
    assert div < rigid
    stiff = rm.Rotor(stiffened(blade), ns["hingeless"]).divergence_rpm()
    assert stiff == pytest.approx(rigid, rel=1e-6)
    # the eigen-solve agrees: lag 1 oscillates just below, a positive real root just above
    below, above = soft.modes(rpm=0.999 * div), soft.modes(rpm=1.001 * div)
    assert below.kind[0] == "lag 1" and below.frequency[0] < 0.1 * OMEGA
    assert above.real_roots.max() > 0
    # paper Eq. 15 for a uniform blade of the same mean mass per length:
    # m^2 rb (e + rb) X^2 - m (k_y e rb - k_xi) X - k_y k_xi = 0, m = nu L, rb = L/2
    nu = blade.total_mass / blade.length
    length, e = blade.length, blade.attachment
    mm, rb = nu * length, length / 2
    x = max(np.roots([mm**2 * rb * (e + rb), -mm * (2.0e6 * e * rb - 4.0e5), -2.0e6 * 4.0e5]))
    eq15 = np.sqrt(x) * 30 / np.pi
    assert soft.rigid_divergence_rpm() == pytest.approx(eq15, rel=1e-10)
    assert f"{eq15:.1f}" == "652.0"


def test_hingeless_campbell_crossing(walk):
    ns, _, _ = walk
    soft = ns["soft"]

    def lag1_minus_1rev(rpm):
        m = soft.modes(rpm=rpm)
        return m.frequency[index_of(m, "lag 1")] - rpm * np.pi / 30

    crossing = brentq(lag1_minus_1rev, 50.0, 300.0, xtol=1e-6)
    assert f"{crossing:.0f}" == f"{ns['rpm_1']:.0f}" == "173"


def test_flexstrap_numbers(walk):
    ns, _, _ = walk
    flexure, blade = ns["flexure"], ns["blade"]
    ell, ei = 0.4, 3.0e5
    # at rest the strap is a cantilever: Euler end stiffness on (v0, xi)
    k0 = flexure.root_stiffness(rpm=0.0)
    assert k0[0, 0] == pytest.approx(12 * ei / ell**3, rel=1e-12)
    assert k0[0, 1] == pytest.approx(-6 * ei / ell**2, rel=1e-12)
    assert k0[1, 1] == pytest.approx(4 * ei / ell, rel=1e-12)
    # it stiffens with the tension
    k1 = flexure.root_stiffness(rpm=RPM)
    assert k1[0, 0] > k0[0, 0] and k1[1, 1] > k0[1, 1]
    assert flexure.divergence_rpm() is None
    assert blade.attachment - ell == pytest.approx(0.1)


def test_saved_file_and_command_line(walk, capsys):
    ns, _, workdir = walk
    text = DOC.read_text()
    sh = [body for lang, body, _, _ in fenced_blocks(text) if lang == "sh"]
    assert len(sh) == 1
    commands = [line for line in sh[0].splitlines() if line.strip()]
    assert len(commands) >= 4
    old = os.getcwd()
    os.chdir(workdir)
    try:
        printed = []
        for line in commands:
            argv = shlex.split(line)
            assert argv[0] == "rotormodes"
            capsys.readouterr()
            assert cli.main(argv[1:]) == 0, line
            printed.append(capsys.readouterr().out)
    finally:
        os.chdir(old)
    # "The first prints the table of §3"
    assert_same_output(ns["modes"].table(), printed[0], "rotormodes modes")
    assert (workdir / "hingeless-campbell.csv").read_text().startswith("rpm,")
    assert f"{ns['div']:.2f} rpm" in printed[3]
    # the saved rotor is the same rotor
    again = rm.load(workdir / "hingeless.toml")
    np.testing.assert_array_equal(
        again.modes(rpm=RPM).eigenvalues, ns["soft"].modes(rpm=RPM).eigenvalues
    )


def test_non_coincident_hinges(walk):
    # "two hinges, one "flap" at one station and one "lag" at another, model
    # non-coincident hinges, each with its own cuff term": on a stiffened blade,
    # each frequency is the rigid-blade one about its own hinge.
    ns, _, _ = walk
    blade = ns["blade"]
    x_flap, x_lag = -0.2, -0.05
    ret = (
        rm.Retention()
        .hinge(at=x_flap, kind="flap")
        .hinge(at=x_lag, kind="lag")
        .pitch_link(k_c=5.0e5, e_theta=0.2, hinge=x_flap)
    )
    m = rm.Rotor(stiffened(blade), ret).modes(rpm=RPM)
    e_f, e_l = blade.attachment + x_flap, blade.attachment + x_lag
    s_f, i_f = rigid_moments(blade, e_f)
    s_l, i_l = rigid_moments(blade, e_l)
    assert abs(m.per_rev[index_of(m, "flap 1")] / np.sqrt(1 + e_f * s_f / i_f) - 1) < 1e-6
    assert abs(m.per_rev[index_of(m, "lag 1")] / np.sqrt(e_l * s_l / i_l) - 1) < 1e-6


def test_divergence_rises_with_k_y(walk):
    # "Stiffer k_y (or k_y = inf) pushes divergence up (or away)."
    ns, _, _ = walk
    soft = ns["soft"]
    speeds = [soft.with_params(k_y=k).divergence_rpm() for k in (1.0e6, 2.0e6, 4.0e6)]
    assert speeds[0] < speeds[1] < speeds[2]
    assert speeds[1] == pytest.approx(ns["div"], rel=1e-12)
    assert soft.with_params(k_y=INF).divergence_rpm() is None
