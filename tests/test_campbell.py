"""Campbell diagrams from rest: modes born at speed, overdamped stretches,
veerings, names at the reference speed, and the figures.

References: the classical rigid hinged blade (W. Johnson, *Helicopter
Theory*, ch. 9: a uniform blade of length L hinged at e has
(ω_β/Ω)² = 1 + 3e/(2L) + K/(IΩ²) and (ω_ξ/Ω)² = 3e/(2L) + K/(IΩ²), I = mL³/3),
the viscously damped single-DOF oscillator (critical damping c² = 4IK),
and each speed's own solve.
"""

import math
import warnings

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.io import load_example

R, E, NU = 6.096, 0.3048, 11.36  # Case II (paper Tables 1-2)
L = R - E
I_RIGID = NU * L**3 / 3
K_SNUB = 0.1751e6 * E**2  # lag snubber k_sxi at lever e: k_sxi e^2 (N m/rad)


def _quiet(f, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*a, **k)


def _same_root(rotor, rpm, freq, real_part):
    """The tracked value is a root of that speed's own solve."""
    m = rotor.modes(rpm=float(rpm))
    if freq > 0:
        return np.min(np.abs(m.frequency / freq - 1)) < 1e-10
    roots = np.append(m.real_roots, 0.0)
    return np.min(np.abs(roots - real_part)) <= 1e-9 * max(1.0, abs(real_part))


@pytest.fixture(scope="module")
def case_ii():
    rotor = load_example("II")  # [operating] rpm = 286
    return rotor, _quiet(rotor.campbell, np.linspace(0, 400, 41), n_modes=6)


def test_rigid_flap_and_lag_curves_from_rest(case_ii):
    rotor, c = case_ii
    assert c.reference_rpm == 290.0  # the grid speed nearest the operating 286 rpm
    jf, jl = c.kind.index("flap 1"), c.kind.index("lag 1")
    # zero roots at rest: present, frequency 0, named "real" there
    assert c.frequency[0, jf] == 0.0 and c.kind_at[0][jf] == "real"
    assert c.frequency[0, jl] == 0.0 or c.kind_at[0][jl] == "lag 1"
    for i, rpm in enumerate(c.rpm):
        if rpm == 0:
            continue
        for j in (jf, jl):
            assert np.isfinite(c.frequency[i, j]), (rpm, j)
            assert _same_root(rotor, rpm, c.frequency[i, j], c.real_part[i, j]), (rpm, j)
        om = rpm * math.pi / 30
        # the rigid hinged blade (Johnson): flap without spring, lag on the snubber
        flap = om * math.sqrt(1 + 3 * E / (2 * L))
        lag = math.sqrt(om**2 * 3 * E / (2 * L) + K_SNUB / I_RIGID)
        assert c.frequency[i, jf] == pytest.approx(flap, rel=2e-3), rpm
        # (the snubber also pitches the blade, alpha2, which softens its lag
        # restraint slightly: the paper's Fig. 9 ratio below 1)
        assert c.frequency[i, jl] == pytest.approx(lag, rel=1e-2), rpm


def test_curves_are_named_at_the_reference_speed(case_ii):
    rotor, c = case_ii
    assert c.kind == c.kind_at[c.reference]
    m = rotor.modes(rpm=c.reference_rpm)
    assert sorted(c.kind) == sorted(m.kind[:6])
    # the elastic first flap mode is "flap 1" at rest and "flap 2" at speed:
    # the curve keeps its reference name and the change is warned about
    j = c.kind.index("flap 2")
    assert c.kind_at[0][j] == "flap 1"
    assert any("'flap 2'" in w and "flap 1 → flap 2" in w for w in c.warnings)
    with pytest.warns(UserWarning, match="changes name"):
        rotor.campbell([0.0, 100.0, 286.0], n_modes=3)


def test_explicit_operating_rpm_and_highest_by_default():
    rotor = rm.paper.case("II")  # no operating point: the highest speed
    assert not rotor.has_operating
    c = _quiet(rotor.campbell, [0.0, 150.0, 300.0], n_modes=4)
    assert c.reference_rpm == 300.0 and c.operating_rpm is None
    c = _quiet(rotor.campbell, [0.0, 150.0, 300.0], n_modes=4, operating_rpm=140.0)
    assert c.reference_rpm == 150.0 and c.operating_rpm == 140.0


def test_overdamped_then_oscillatory_lag_mode_is_tracked():
    # A strong lag damper: the rigid lag SDOF I ξ'' + c ξ' + (K + I ν² Ω²) ξ
    # = 0 is overdamped below c² = 4 I (K + I ν² Ω²), ν² = 3e/(2L).
    c_xi, eps = 6.0e5, 0.127
    rotor = rm.paper.case("II", c_xi=c_xi)
    c_d = c_xi * eps**2
    nu2 = 3 * E / (2 * L)
    om_c = math.sqrt((c_d**2 / (4 * I_RIGID) - K_SNUB) / (I_RIGID * nu2))
    rpm_c = om_c * 30 / math.pi
    rpms = np.linspace(0, 400, 81)
    c = _quiet(rotor.campbell, rpms, n_modes=6)
    j = c.kind.index("lag 1")
    for i, rpm in enumerate(rpms):
        f, re = c.frequency[i, j], c.real_part[i, j]
        assert _same_root(rotor, rpm, f, re), rpm
        if 0 < rpm < 0.9 * rpm_c:
            assert f == 0.0 and re < 0, (rpm, f, re)  # a decaying real root
            assert c.kind_at[i][j] == "real"
        if rpm > 1.1 * rpm_c:
            assert f > 0 and 0 < c.damping_ratio[i, j] < 1, (rpm, f)
    assert 50 < rpm_c < 350  # the crossing lies inside the range


def _twisted_blade():
    # Bir's uniform blade (AIAA 2009-1035: L = 31.623 m, m = 100 kg/m,
    # EI_flap = 1e8, EI_lag = 1e9 N m^2), stiff in torsion, with a built-in
    # twist of -15 deg that couples flap and lag: its first flap and lag
    # modes would cross near 100 rpm untwisted and veer instead.
    n = 11
    span = np.linspace(0, 31.623, n)
    one = np.ones(n)
    return rm.Blade(
        radius=31.623,
        attachment=0.0,
        span=span,
        mass=100 * one,
        i_yy=one,
        i_zz=one,
        ei_flap=1e8 * one,
        ei_lag=1e9 * one,
        gj=1e7 * one,
        twist_deg=np.linspace(0, -15, n),
        modes=(6, 6, 2),
    )


def test_veering_pair_is_followed_without_swapping():
    rotor = rm.Rotor(_twisted_blade())
    fine_rpm = np.linspace(60, 150, 301)
    # The reference: the modes' own solves at fine steps. In a veering the
    # two frequencies never cross, and the lower branch exchanges character
    # (its lag energy fraction goes from ~0 to ~1).
    fine = [rotor.modes(rpm=r) for r in fine_rpm]
    lower = np.array([m.frequency[0] for m in fine])
    upper = np.array([m.frequency[1] for m in fine])
    lag_share = np.array([m.energy_fractions[0, 0] for m in fine])
    assert lag_share[0] < 0.05 and lag_share[-1] > 0.95  # the exchange
    assert np.min(upper - lower) > 0  # no crossing
    # Coarse steps straddle the veering; tracking refines there and must stay
    # on the branches (MAC alone would jump: the flap-like shape at 90 rpm is
    # the upper mode at 120 rpm).
    coarse = np.linspace(60, 150, 4)
    c = _quiet(rotor.campbell, coarse, n_modes=2)
    assert c.refinements > 0
    for i, rpm in enumerate(coarse):
        k = int(np.argmin(np.abs(fine_rpm - rpm)))
        np.testing.assert_allclose(c.frequency[i], [lower[k], upper[k]], rtol=1e-10)
    # the energy fractions carried along say the same
    assert c.energy_fractions[0, 0, 0] < 0.05 and c.energy_fractions[-1, 0, 0] > 0.95


def test_divergent_mode_stays_on_the_diagram():
    # Case I at k_y/4 (paper Fig. 11) diverges near 412 rpm: the diverging lag
    # mode is a real root at the highest speed and still a curve.
    rotor = rm.paper.case("I", k_y=0.679e6 / 4)
    div = rotor.divergence_rpm()
    c = _quiet(rotor.campbell, np.linspace(300, 500, 21), n_modes=4)
    past = c.rpm > div * 1.02
    real_at_top = [j for j in range(4) if c.frequency[-1, j] == 0.0]
    assert past.any() and real_at_top
    j = real_at_top[0]
    assert np.all(c.real_part[past, j] > 0)  # the divergent (positive) real root
    assert np.all(c.frequency[c.rpm < div * 0.98, j] > 0)  # oscillatory before
    for i, rpm in enumerate(c.rpm):
        assert _same_root(rotor, rpm, c.frequency[i, j], c.real_part[i, j]), rpm


def test_labels_show_shares_below_sixty_percent():
    rotor = rm.Rotor(_twisted_blade())
    # in the middle of the veering the lowest mode is half flap, half lag
    rpms = np.linspace(90, 110, 81)
    share = [rotor.modes(rpm=r).energy_fractions[0, 0] for r in rpms]
    m = rotor.modes(rpm=rpms[int(np.argmin(np.abs(np.array(share) - 0.5)))])
    e = m.energy_fractions
    for lab, k, row in zip(m.labels, m.kind, e, strict=True):
        if row.max() >= 0.6:
            assert lab == k
        else:
            assert lab.startswith(k + " (") and "%" in lab
    assert any(lab != k for lab, k in zip(m.labels, m.kind, strict=True))
    assert "%" in m.labels[0] and m.labels[0] in m.table()


def test_campbell_plot_elements(case_ii):
    plt = pytest.importorskip("matplotlib.pyplot")
    rotor, c = case_ii
    for units, label in (("rad/s", "rad/s"), ("Hz", "Hz"), ("per_rev", "per rev")):
        ax = c.plot(units=units, damping=True)
        fig = ax.figure
        assert len(fig.axes) == 2 and label in ax.get_ylabel()
        assert fig.axes[1].get_ylabel() == "damping ratio"
        texts = [t.get_text() for t in ax.texts]
        assert "1/rev" in texts and any("operating 286" in t for t in texts)
        # per-rev labels inside the axes
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        for t in ax.texts:
            if t.get_text().endswith("/rev"):
                x, y = t.xy
                assert x0 <= x <= x1 and y0 <= y <= y1
        # the legend outside the axes, with a curve per mode
        leg = ax.get_legend()
        assert [t.get_text() for t in leg.get_texts()] == c.labels
        fig.canvas.draw()
        box, axbox = leg.get_window_extent(), ax.get_window_extent()
        assert box.x0 >= axbox.x1 - 1
        # the operating speed is marked by a vertical line in both panels
        for a in fig.axes:
            assert any(list(ln.get_xdata()) == [286.0, 286.0] for ln in a.lines)
        plt.close(fig)
    ax = c.plot(damping="real_part")
    assert "real part" in ax.figure.axes[1].get_ylabel()
    with pytest.raises(rm.InputError, match="units"):
        c.plot(units="rpm")


def test_plot_shapes_in_the_style_of_fig6():
    plt = pytest.importorskip("matplotlib.pyplot")
    rotor = rm.paper.case("I-special", delta3_deg=-30.0)
    m = rotor.modes(rpm=286, coning_deg=5.73, collective_deg=3.3)
    fig = m.plot_shapes(modes=["flap 1", "lag 2", 2])
    axes = fig.axes
    assert [a.get_ylabel().split(",")[0] for a in axes] == ["v", "w", "φ"]
    for a in axes:
        styles = [ln.get_linestyle() for ln in a.lines if len(ln.get_xdata()) > 2]
        assert styles.count("-") == 3 and styles.count("--") == 3  # imag, real per mode
    # the plotted curves are the mode's own shape (normalized: largest tip 1 + 0i)
    i = m.kind.index("flap 1")
    w_tip = m.shape([m.blade_length])[1][i, 0]
    real_w = [ln for ln in axes[1].lines if ln.get_linestyle() == "--"][0]
    assert real_w.get_ydata()[-1] == pytest.approx(w_tip.real, rel=1e-12)
    assert "flap 1" in axes[0].get_title()
    plt.close(fig)
    with pytest.raises(rm.InputError, match="modes"):
        m.plot_shapes(modes=["flap 9"])


def _cli(*args):
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", *args], capture_output=True, text=True, timeout=300
    )


def test_cli_modes_n_modes_converged_marks_and_no_negative_zero(tmp_path):
    p = _cli("modes", "--case", "II", "--rpm", "286", "--n-modes", "4")
    assert p.returncode == 0, p.stderr
    rows = [ln for ln in p.stdout.splitlines() if ln[:2].strip().isdigit()]
    assert len(rows) == 4
    assert "-0.000000" not in p.stdout
    # an undamped cantilever prints zero damping as 0, not -0
    blade = rm.Blade.uniform(
        radius=31.623, attachment=0.0, mass=100.0, i_yy=1.0, i_zz=1.0,
        ei_flap=1e8, ei_lag=1e9, gj=1e5, modes=(2, 2, 1),
    )  # fmt: skip
    f = tmp_path / "bir.toml"
    rm.save(rm.Rotor(blade).with_operating(rpm=50.0), f)
    p = _cli("modes", str(f), "--all")
    assert p.returncode == 0, p.stderr
    assert "-0.0" not in p.stdout and " 0.000000" in p.stdout
    # modes above the highest retained cantilever frequency are marked
    # (--all), and left out by default with a line saying how many
    m = rm.load(f).modes(rpm=50.0)
    assert not m.converged.all() and m.converged[0]
    marked = [ln for ln in p.stdout.splitlines() if ln.endswith("*")]
    assert len(marked) == int((~m.converged).sum()) and "not converged" in p.stdout
    short = _cli("modes", str(f)).stdout
    assert not any(ln.endswith("*") for ln in short.splitlines())
    assert f"{int((~m.converged).sum())} mode(s) above" in short
    data = __import__("json").loads(_cli("modes", str(f), "--json").stdout)
    assert data["converged"] == m.converged.tolist()


def test_cli_sweep_prints_damping_beside_frequency():
    p = _cli("sweep", "--case", "II", "--param", "c_xi", "--values", "0,150000", "--n-modes", "2")
    assert p.returncode == 0, p.stderr
    rows = [ln.split() for ln in p.stdout.splitlines()[2:]]
    m0 = rm.paper.case("II", c_xi=0.0).modes(rpm=286)
    m1 = rm.paper.case("II").modes(rpm=286)
    # the lag curve: zero damping without the damper, positive with it
    lag0 = m0.kind.index("lag 1")
    assert float(rows[0][1 + 2 * lag0]) == pytest.approx(m0.frequency[lag0], abs=1e-3)
    assert float(rows[0][2 + 2 * lag0]) == 0.0
    assert float(rows[1][2 + 2 * lag0]) == pytest.approx(
        m1.damping_ratio[m1.kind.index("lag 1")], abs=1e-4
    )


def test_cli_needs_a_speed_without_operating(tmp_path):
    f = tmp_path / "r.toml"
    rm.save(rm.paper.case("II"), f)  # built in Python: no operating point
    assert "[operating]" not in f.read_text()
    p = _cli("modes", str(f))
    assert p.returncode == 2 and "[operating]" in p.stderr and "--rpm" in p.stderr
    assert _cli("modes", str(f), "--rpm", "286").returncode == 0
    # the operating state set in Python is what save writes and the CLI uses
    rm.save(rm.paper.case("II").with_operating(rpm=250.0, coning_deg=2.0), f)
    back = rm.load(f)
    assert back.has_operating and back.operating == {
        "rpm": 250.0,
        "collective_deg": 0.0,
        "coning_deg": 2.0,
    }
    data = __import__("json").loads(_cli("modes", str(f), "--json").stdout)
    assert data["rpm"] == 250.0 and data["coning_deg"] == 2.0


def test_cli_campbell_plot_options(tmp_path):
    png = tmp_path / "c.png"
    p = _cli(
        "campbell", "--case", "II", "--rpm", "0:400:21", "--n-modes", "5",
        "--plot", str(png), "--units", "per_rev", "--damping",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    assert png.stat().st_size > 20_000
    assert "changes name" in p.stderr  # the name warnings, as notes


def test_rigid_divergence_of_a_short_flexstrap_is_none_not_a_runaway():
    # A short strap's k11 ~ T0/l grows with Omega^2 as fast as the in-plane
    # softening (paper Eq. 15's m Omega^2 terms): no positive fixed point.
    # The direct divergence pencil (docs/theory.md §5) agrees.
    r = rm.paper.case("III").retention.with_params(length_f=0.3)
    rotor = rm.Rotor(rm.paper.case("III").blade, r)
    assert rotor.rigid_divergence_rpm() is None
    assert rotor.divergence_rpm() is None
