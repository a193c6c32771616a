"""Campbell.placement and its plot markers (docs/theory.md §5, "Frequency
placement"): a rigid hinged blade's flap crossings against the closed form,
the margin, the band, the exports and the markers on the plot."""

import math

import numpy as np
import pytest

import rotormodes as rm

INF = float("inf")
R, E, NU, K = 6.096, 1.6383, 14.34, 4.55e5  # paper Table 2 Case I blade, flap spring


@pytest.fixture(scope="module")
def campbell():
    s = 1e4  # rigidities x 1e8: a rigid blade
    blade = rm.Blade.from_frequencies(
        radius=R, attachment=E, mass=NU, i_yy=0.8421e-2, i_zz=0.1768,
        lag_rad_s=33.1 * s, flap_rad_s=7.2 * s, torsion_rad_s=160.4 * s, modes=(3, 3, 2),
    )  # fmt: skip
    ret = rm.Retention().root_springs(k_y=INF, k_z=INF, k_xi=INF, k_beta=K, k_theta=INF)
    return rm.Rotor(blade, ret).campbell(rpm=np.arange(0.0, 401.0, 10.0), n_modes=2)


def closed_form_rpm(c):
    # Rigid flap on a hinge at offset e with a spring (Johnson, Helicopter
    # Theory, §9.2): ω² = K/I + Ω²(1 + 3e/(2L)), I = νL³/3, L = R − e; it
    # meets cΩ at Ω² = (K/I)/(c² − 1 − 3e/(2L)).
    length = R - E
    inertia = NU * length**3 / 3
    return math.sqrt(K / inertia / (c * c - 1 - 1.5 * E / length)) * 30 / math.pi


def test_crossings_and_margin_match_the_closed_form(campbell):
    p = campbell.placement(per_rev=range(1, 7), rpm_band=(60, 400), margin=0.1)
    assert isinstance(p, rm.Placement)
    flap = [c for c in p.crossings if c.curve == 0]
    assert [c.per_rev for c in flap] == [2, 3, 4, 5]  # 6/rev (53 rpm) is below the band
    for c in flap:
        assert c.refined and c.kind == "flap 1"
        assert c.rpm == pytest.approx(closed_form_rpm(c.per_rev), rel=1e-6)
    near = {m.per_rev: m for m in p.near if m.curve == 0}
    assert near[3].rpm_lo == pytest.approx(closed_form_rpm(3.3), rel=1e-6)
    assert near[3].rpm_hi == pytest.approx(closed_form_rpm(2.7), rel=1e-6)
    assert near[5].rpm_lo == 60.0  # cut by the band
    # Interpolated only, without solves.
    q = campbell.placement(rpm_band=(60, 400), refine=False)
    c3 = next(c for c in q.crossings if c.curve == 0 and c.per_rev == 3)
    assert not c3.refined
    assert 1e-5 < abs(c3.rpm / closed_form_rpm(3) - 1) < 1e-2  # 1.6e-4: the grid's


def test_exports_and_plot_markers(campbell):
    p = campbell.placement(rpm_band=(60, 400), margin=0.1)
    text = p.table()
    assert "crossings:" in text and "2/rev" in text and "within 10 %" in text
    df = p.to_pandas()
    assert len(df) == len(p.crossings) + len(p.near)
    assert set(df["what"]) == {"crossing", "within margin"}
    assert p._repr_html_().startswith("<table>")
    for units in ("rad/s", "Hz", "per_rev"):
        ax = campbell.plot(units=units, placement=p)
        marks = [a for a in ax.lines if a.get_gid() == "placement-crossings"]
        assert len(marks) == 1
        xs, ys = marks[0].get_data()
        np.testing.assert_allclose(xs, [c.rpm for c in p.crossings])
        scale = {"rad/s": 1.0, "Hz": 1 / (2 * math.pi)}
        if units == "per_rev":
            np.testing.assert_allclose(ys, [c.per_rev for c in p.crossings], rtol=1e-12)
        else:
            want = [c.frequency * scale[units] for c in p.crossings]
            np.testing.assert_allclose(ys, want, rtol=1e-12)
        near = [a for a in ax.lines if a.get_gid() == "placement-near"]
        assert len(near) == len(p.near)
        assert any(a.get_gid() == "placement-band" for a in ax.patches)
    # Without placement the plot is unchanged: no markers.
    ax = campbell.plot()
    assert not [a for a in ax.lines if (a.get_gid() or "").startswith("placement")]
    ax = campbell.plot(placement=True)
    assert [a for a in ax.lines if a.get_gid() == "placement-crossings"]


def test_bad_input(campbell):
    with pytest.raises(rm.InputError, match="rpm_band"):
        campbell.placement(rpm_band=(500, 600))
    with pytest.raises(rm.InputError, match="margin"):
        campbell.placement(margin=2.0)
    with pytest.raises(rm.InputError, match="per_rev"):
        campbell.placement(per_rev=[0])
    with pytest.raises(rm.InputTypeError, match="margin"):
        campbell.placement(margin="wide")


def test_bad_per_rev_and_band_are_typed_errors_naming_the_field():
    campbell = rm.paper.case("III").campbell(rpm=range(0, 401, 50), n_modes=3)
    for kwargs, field in [
        (dict(per_rev="12"), "per_rev"),
        (dict(per_rev=["3"]), "per_rev"),
        (dict(per_rev=2), "per_rev"),
        (dict(rpm_band=100), "rpm_band"),
    ]:
        with pytest.raises(rm.InputTypeError, match=f"`{field}`"):
            campbell.placement(**kwargs)
