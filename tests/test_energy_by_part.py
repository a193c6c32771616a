"""Modes.energy_by_part (docs/theory.md §5, "Energy by part"): shares sum to
one, a rigid hinged blade's flap spring against the closed form, the energy
method's damping against the complex solve, and the result's exports."""

import math

import numpy as np
import pytest

import rotormodes as rm

INF = float("inf")
R, E, NU = 6.096, 1.6383, 14.34  # paper Table 2, Case I


def rigid_blade(stiff=1e8):
    s = math.sqrt(stiff)
    return rm.Blade.from_frequencies(
        radius=R, attachment=E, mass=NU, i_yy=0.8421e-2, i_zz=0.1768,
        lag_rad_s=33.1 * s, flap_rad_s=7.2 * s, torsion_rad_s=160.4 * s, modes=(3, 3, 2),
    )  # fmt: skip


def test_shares_sum_to_one_and_columns_follow_the_retention():
    rotor = rm.paper.case("II")
    modes = rotor.modes(rpm=286)
    e = modes.energy_by_part()
    assert isinstance(e, rm.EnergyByPart)
    assert e.parts == [*rotor.retention.part_names, "blade (elastic)", "blade (centrifugal)"]
    assert e.strain.shape == (len(modes), len(e.parts))
    np.testing.assert_allclose(e.strain.sum(axis=1), 1.0, atol=1e-12)
    # The lag damper is Case II's only damper: all the dissipation is its,
    # in every mode that moves it (not the unconed blade's flap modes).
    moving = e.predicted_damping_ratio > 1e-11
    assert moving[e.kind.index("lag 1")] and not moving[e.kind.index("flap 1")]
    np.testing.assert_allclose(e.dissipation[moving].sum(axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(e.dissipation[moving, e.parts.index("lag_damper")], 1.0, atol=1e-12)
    np.testing.assert_array_equal(e.dissipation[e.kind.index("flap 1")], 0.0)
    assert e.kind == modes.kind
    np.testing.assert_array_equal(e.damping_ratio, modes.damping_ratio)


def test_rigid_flap_spring_share_matches_the_closed_form():
    # A rigid uniform blade on a flap hinge at the attachment (offset e) with
    # a flap spring K: its flap stiffness is K + Ω²(I + eS), I = νL³/3,
    # S = νL²/2 (the centrifugal term ∫T ds of docs/theory.md §2; Johnson,
    # Helicopter Theory, §9.2: ν² = 1 + 3e/(2L) + K/(IΩ²)), so the spring's
    # share is K/(K + Ω²(I + eS)) and the centrifugal share the rest.
    k = 4.55e5
    ret = rm.Retention().root_springs(k_y=INF, k_z=INF, k_xi=INF, k_beta=k, k_theta=INF)
    rotor = rm.Rotor(rigid_blade(), ret)
    length = R - E
    inertia, first = NU * length**3 / 3, NU * length**2 / 2
    for rpm in (0.0, 150.0, 300.0):
        e = rotor.modes(rpm=rpm).energy_by_part()
        om2 = (rpm * math.pi / 30) ** 2
        cf = om2 * (inertia + E * first)
        assert e.kind[0] == "flap 1"
        assert e.share(0, "root_springs") == pytest.approx(k / (k + cf), abs=1e-6)
        assert e.share("flap 1", "blade (centrifugal)") == pytest.approx(cf / (k + cf), abs=1e-6)
        assert abs(e.share(0, "blade (elastic)")) < 1e-6
        assert not e.has_dampers
        assert np.all(e.dissipation == 0.0)
        assert "no damper" in e.table()


def test_elastomer_share_times_loss_factor_is_the_damping_to_first_order():
    # The modal strain-energy method (Johnson & Kienholz, AIAA J. 20 (1982)
    # 1284): ζ ≈ η s/2, s the elastomer's share of the undamped mode's strain
    # energy. Elastic Case II blade at 286 rpm on a hinge with an elastomeric
    # lag spring; the relative error is O(η²): ~4x smaller for η/2.
    def rotor(eta):
        ret = rm.Retention().root_springs(k_y=INF, k_z=INF, k_xi=0.0, k_beta=0.0, k_theta=INF)
        ret = ret.angular(dof="xi", k=4.0e5, loss_factor=eta, name="pad")
        return rm.Rotor(rm.paper.case("II", modes=(6, 6, 3)).blade, ret)

    s = rotor(0.0).modes(rpm=286).energy_by_part()
    lag = s.kind.index("lag 1")
    share = s.share(lag, "pad")
    assert 0.05 < share < 1.0
    errors = []
    for eta in (0.2, 0.1, 0.05):
        modes = rotor(eta).modes(rpm=286)
        errors.append(abs(eta * share / 2 / modes.damping_ratio[lag] - 1))
        # The damped mode's own energy estimate is its elastomer share × η / 2.
        own = modes.energy_by_part()
        assert own.predicted_damping_ratio[lag] == pytest.approx(
            eta * own.share(lag, "pad") / 2, rel=1e-12
        )
    assert 3.0 < errors[0] / errors[1] < 5.5, errors
    assert 3.0 < errors[1] / errors[2] < 5.5, errors


def test_exports():
    e = rm.paper.case("I").modes(rpm=286).energy_by_part()
    t = e.table(n_modes=3)
    assert "strain energy (%)" in t and "lag_damper (viscous)" in t
    df = e.to_pandas()
    assert len(df) == len(e.kind) * len(e.parts)
    assert set(df.columns) >= {"mode", "kind", "part", "strain", "dissipation"}
    np.testing.assert_allclose(df.groupby("mode")["strain"].sum(), 1.0, atol=1e-12)
    html = e._repr_html_()
    assert html.startswith("<table>") and "pitch_link" in html
    with pytest.raises(rm.InputError, match="part"):
        e.share(0, "no such part")
