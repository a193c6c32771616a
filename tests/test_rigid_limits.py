"""Large finite values behave as their limits through the Python API and the
input files (docs/theory.md §3, "Rigid limits"). The reference of each is
the same rotor with the value's limit written out (``inf`` in the file, a
rigid element), so a spectrum lost in round-off fails."""

import numpy as np
import pytest

import rotormodes as rm


def _case_file(tmp_path, k_c):
    text = rm.paper.case("II").to_toml()
    lines = []
    for line in text.splitlines():
        if line.strip().startswith("k_c ="):
            line = f"k_c = {k_c}"
        lines.append(line)
    p = tmp_path / f"case_{k_c}.toml"
    p.write_text("\n".join(lines) + "\n")
    return p


def test_toml_with_a_huge_pitch_link_is_the_rigid_one(tmp_path):
    # Reported: k_c = 1e30 in the file gave [31.18, 77.76, 77.84] rad/s
    # against [8.48, 31.11, 79.74] with k_c = inf.
    rigid = rm.load(_case_file(tmp_path, "inf")).modes(rpm=286.0)
    for k in ("1e30", "1e100", "1e300"):
        big = rm.load(_case_file(tmp_path, k)).modes(rpm=286.0)
        np.testing.assert_allclose(big.frequency[:6], rigid.frequency[:6], rtol=1e-9)


def test_paper_case_overrides():
    rigid = rm.paper.case("II", k_c=float("inf")).modes(rpm=286.0)
    big = rm.paper.case("II", k_c=1e30).modes(rpm=286.0)
    np.testing.assert_allclose(big.frequency[:6], rigid.frequency[:6], rtol=1e-9)
    assert big.kind[:3] == rigid.kind[:3]


def test_a_huge_lag_damper_locks_instead_of_destabilizing():
    # Reported: c_xi = 1e20 removed flap 1 and gave lag 1 ζ = -0.20. The
    # lock is the damper's row held: a rigid angular element on the lag
    # angle (the damper's row at (0, eps_xi, 0) along x is -eps_xi on xi).
    r = rm.paper.case("II", c_xi=1e20)
    m = r.modes(rpm=286.0)
    ref_ret = rm.paper.case("II", c_xi=0.0).retention.angular("xi", k=float("inf"))
    ref = rm.Rotor(r.blade, ref_ret).modes(rpm=286.0)
    np.testing.assert_allclose(m.frequency[:6], ref.frequency[:6], rtol=1e-8)
    assert np.all(m.damping_ratio >= -1e-6)
    assert m.kind[:2] == ref.kind[:2]


def test_a_hub_with_a_huge_spring_is_held():
    # Reported: k_x = 1e22 made every ground-resonance root 0, "stable".
    # Held in x, the hub's x coordinate leaves; the rest is the limit of
    # stiff finite hubs, which approach it like 1/k_x: the Richardson
    # extrapolation of k_x = 1e10 and 1e11 (both below the hold).
    hub = {"m_x": 2000.0, "m_y": 1500.0, "k_x": 1e22, "k_y": 6e5, "c_x": 2e4, "c_y": 1.5e4}
    rotor = rm.paper.case("II")

    def low(k_x):
        f = rm.GroundResonance(rotor, 4, {**hub, "k_x": k_x}).modes(286.0).frequency
        return np.sort(f[(f > 1.0) & (f < 200.0)])

    held = rm.GroundResonance(rotor, 4, hub).modes(286.0)
    stiff = rm.GroundResonance(rotor, 4, {**hub, "k_x": 1e10}).modes(286.0)
    assert "hub x" not in held.kind and "hub x" in stiff.kind
    f1, f2 = low(1e10), low(1e11)
    np.testing.assert_allclose(low(1e22), (1e11 * f2 - 1e10 * f1) / (1e11 - 1e10), rtol=1e-7)
    assert np.all(held.frequency[held.frequency != 0] > 1.0)


@pytest.mark.parametrize(
    ("field", "value", "text"),
    [
        ("lag_snubber.h", 1e30, "within 100 blade radii"),
        ("pitch_link.e_theta", 1e9, "within 100 blade radii"),
        ("lag_damper.loss_factor", 1e3, "[0, 10]"),
    ],
)
def test_values_with_no_limit_name_the_usable_range(field, value, text):
    r = rm.paper.case("II")
    with pytest.raises(rm.InputError, match=rf"{field}.*{value:g}|{field}") as e:
        kw = {field: value}
        if field == "lag_damper.loss_factor":
            kw["lag_damper.k"] = 1e5
        r.with_params(**kw).modes(rpm=286.0)
    assert text in str(e.value) and field in str(e.value)
