"""The report's section "The paper's unreproduced numbers, computed" lists
what an independent solve through the public API gives: each placement of
Fig. 6b, Points A with the strap's cross terms as computed, removed and of
the other sign, and Fig. 11's divergence at Fig. 6's coning and pitch."""

import math
import re

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.report import unreproduced
from rotormodes.report.common import Output
from rotormodes.report.document import Document

T = rm.paper.TABLE1["I"]
E = T["e"]
RPM = 286.0


class _Quiet:
    def step(self, *_):
        pass


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    doc = Document("t", "t", [])
    unreproduced.add_sections(Output(tmp_path_factory.mktemp("r"), (4, 4, 2)), doc, _Quiet())
    (sec,) = doc.sections
    text = " ".join(sec.paragraphs)
    return {row[0]: row[1] for row in sec.table[1]}, text


def _number(cell):
    return float(re.match(r"[-0-9.]+", cell).group())


def _special(**kw):
    """Case I-special's parts (docs/theory.md §6) with the lag restraint
    placed as ``kw`` says, written out here from Table 1."""
    r = rm.Retention()
    if kw.get("lag_hinge_at_attachment"):
        r.hinge(at=-E, kind="flap").hinge(at=0.0, kind="lag")
    else:
        r.hinge(at=-E, kind="both")
    r.pitch_link(k_c=T["k_c"], e_theta=T["e_theta"], delta3_deg=-30.0, hinge=-E)
    r.lag_snubber(k_sxi=T["k_sxi"], lever=kw.get("lever", 0.0), h=T["h"], hinge=kw.get("snub", -E))
    if "k_xi" in kw:
        r.angular("xi", k=kw["k_xi"])
    return r


PLACEMENTS = {
    "lag hinge at the attachment, snubber moved with it (lever 0)": dict(
        lag_hinge_at_attachment=True, snub=0.0
    ),
    "lag hinge at the attachment, snubber left at the centre": dict(lag_hinge_at_attachment=True),
    "centre hinge with Case I's k_xi": dict(k_xi=T["k_xi"]),
    "lag snubber at its Case I lever from the centre hinge": dict(lever=E),
}


@pytest.mark.parametrize("label", list(PLACEMENTS))
@pytest.mark.parametrize("pitch", [3.3, 8.3])
def test_fig6b_placements_are_listed_with_their_lag_frequency(table, label, pitch):
    rows, _ = table
    blade = rm.paper.case("I").blade
    m = rm.Rotor(blade, _special(**PLACEMENTS[label])).modes(
        rpm=RPM, collective_deg=pitch, coning_deg=5.73
    )
    f = m.frequency[m.kind.index("lag 1")]
    cell = rows[f"Fig. 6b: {label}, pitch {pitch:g} deg"]
    assert _number(cell) == pytest.approx(f, abs=0.005)
    om = RPM * math.pi / 30
    assert ("sub-1/rev" in cell) == (f < om)
    assert ("unstable" in cell) == (not m.is_stable)


def test_three_placements_give_a_stable_sub_1_rev_lag_mode(table):
    # The paper's Fig. 6b has one (23.77 rad/s); three of ours do, none as read.
    rows, text = table
    good = {k.split(", pitch")[0] for k, v in rows.items() if "sub-1/rev, stable" in v}
    assert len(good) == 3, good
    as_read = rm.paper.case("I-special", delta3_deg=-30.0).modes(
        rpm=RPM, collective_deg=3.3, coning_deg=5.73
    )
    f = as_read.frequency[as_read.kind.index("lag 1")]
    assert f > RPM * math.pi / 30  # the first elastic lag mode
    assert f"{f:.2f} rad/s" in text and "first elastic lag mode" in text


def test_points_a_with_the_cross_terms_of_either_sign(table):
    rows, _ = table
    p = rm.paper.case("III").retention.params
    strap = rm.paper.case("III").with_retention(
        rm.Retention().flexstrap(
            length=p["length_f"], ei_lag=p["ei_lag_f"], ei_flap=p["ei_flap_f"], gj=p["gj_f"]
        )
    )
    k = strap.root_stiffness(RPM)
    flip = k.copy()
    for a, b in ((0, 1), (2, 3)):
        flip[a, b] = flip[b, a] = -k[a, b]
    assert k[0, 1] < 0 < flip[0, 1]
    got = {}
    for name, kk in (
        ("as Eq. 14 (k12 < 0)", k),
        ("cross terms removed", np.diag(np.diag(k))),
        ("cross terms of the other sign (k12 > 0)", flip),
    ):
        r = (
            rm.Retention()
            .root_stiffness(kk)
            .pitch_link(k_c=p["k_c"], e_theta=p["e_theta"])
            .lag_snubber(k_sxi=p["k_sxi"], lever=E, h=p["h"])
            .flap_snubber(k_sbeta=p["k_sbeta"], lever=E, h=p["h"])
            .lag_damper(c_xi=p["c_xi"], eps_xi=p["eps_xi"])
        )
        f = rm.Rotor(strap.blade, r).modes(rpm=RPM).frequency[0]
        cell = rows[f"Points A (Case III, {RPM:g} rpm), strap {name}: first lag"]
        assert _number(cell) == pytest.approx(f, abs=0.005)
        got[name] = f
    # With k12 > 0 the cross terms raise the first lag frequency, as the
    # paper says; with the computed k12 < 0 they lower it.
    assert got["cross terms of the other sign (k12 > 0)"] > got["cross terms removed"]
    assert got["as Eq. 14 (k12 < 0)"] < got["cross terms removed"]


@pytest.mark.parametrize("pitch", [3.3, 8.3])
def test_fig11_divergence_at_fig6_coning_and_pitch(table, pitch):
    rows, _ = table
    rotor = rm.paper.case("I", k_y=T["k_y"] / 4)
    d = rotor.divergence_rpm(collective_deg=pitch, coning_deg=5.73)
    cell = rows[f"Fig. 11: Case I at k_y/4, coning 5.73 deg, pitch {pitch:g} deg"]
    assert _number(cell) == pytest.approx(d, rel=1e-4)
    assert d > 400.0  # far from the paper's 326
