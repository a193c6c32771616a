"""The paper's numbers we do not reproduce, computed rather than argued: the
root placements of Fig. 6b that give a stable sub-1/rev lag mode, Points A
of Fig. 11 with the strap's cross terms of the other sign, and Fig. 11's
divergence at Fig. 6's coning and pitch."""

from __future__ import annotations

import math

import numpy as np

from .. import _core, paper
from .common import RPM, Output, case, fmt
from .divergence import _strap_only, _strap_replaced
from .document import Document

#: Progress steps this module takes: Fig. 6b placements (1), Points A (1),
#: divergence at Fig. 6's state (1).
STEPS = 3
#: Fig. 6's operating state: delta3 (deg), coning (deg), the pitch of its
#: captions and of its text (deg).
FIG6_DELTA3, FIG6_CONING, FIG6_PITCHES = -30.0, 5.73, (3.3, 8.3)
#: The paper's Fig. 6b first lag frequency (rad/s).
PAPER_FIG6_LAG = 23.77


def fig6b_retentions() -> dict[str, _core.Retention]:
    """Case I-special's retention (Table 1 values, delta3 = -30 deg) with the
    lag restraint placed so that the rigid lag mode has a stiffness: the lag
    hinge kept at the attachment (Case I's e_xi; flap hinge at the centre),
    with the lag snubber moved with it (restraining pitch only, as Case
    I-special's) or left at the centre (then a lag spring k_sxi e^2 too); the
    centre hinge with Case I's k_xi; the lag snubber at its Case I lever from
    the centre hinge."""
    t = paper.TABLE1["I"]
    e = paper.TABLE1["I"]["e"]

    def base(*, lag_hinge=None, snubber_hinge=-e, k_xi=0.0, lever=0.0):
        r = _core.Retention()
        if lag_hinge is not None:
            r.hinge(at=-e, kind="flap").hinge(at=lag_hinge, kind="lag")
        else:
            r.hinge(at=-e, kind="both")
        r.pitch_link(k_c=t["k_c"], e_theta=t["e_theta"], delta3_deg=FIG6_DELTA3, hinge=-e)
        r.lag_snubber(k_sxi=t["k_sxi"], lever=lever, h=t["h"], hinge=snubber_hinge)
        if k_xi:
            r.angular("xi", k=k_xi)
        return r

    return {
        "lag hinge at the attachment, snubber moved with it (lever 0)": base(
            lag_hinge=0.0, snubber_hinge=0.0
        ),
        "lag hinge at the attachment, snubber left at the centre": base(lag_hinge=0.0),
        "centre hinge with Case I's k_xi": base(k_xi=t["k_xi"]),
        "lag snubber at its Case I lever from the centre hinge": base(lever=e),
    }


def first_lag(modes) -> tuple[float, bool]:
    """The first lag mode's frequency (rad/s) and whether the solve is stable."""
    return modes.frequency[modes.kind.index("lag 1")], bool(modes.is_stable)


def flipped_cross_terms(k: np.ndarray) -> np.ndarray:
    """A strap's root stiffness with its lag (v0-xi) and flap (w0-beta)
    cross terms k12 of the other sign."""
    k = np.array(k, dtype=float)
    for a, b in ((0, 1), (2, 3)):
        k[a, b] = k[b, a] = -k[a, b]
    return k


def unreproduced(out: Output, doc: Document, prog) -> None:
    """The section: the three computations in one table."""
    om = RPM * math.pi / 30
    special = case("I-special", out.modes, delta3_deg=FIG6_DELTA3)
    rows = []
    for label, ret in fig6b_retentions().items():
        rotor = special.with_retention(ret)
        for pitch in FIG6_PITCHES:
            f, stable = first_lag(
                rotor.modes(rpm=RPM, collective_deg=pitch, coning_deg=FIG6_CONING)
            )
            rows.append(
                (
                    f"Fig. 6b: {label}, pitch {pitch:g} deg",
                    f"{f:.2f} rad/s ({f / om:.3f}/rev"
                    f"{', sub-1/rev' if f < om else ''}, {'stable' if stable else 'unstable'})",
                    f"{PAPER_FIG6_LAG:g} rad/s",
                )
            )
    as_read = special.modes(rpm=RPM, collective_deg=FIG6_PITCHES[0], coning_deg=FIG6_CONING)
    f_read, _ = first_lag(as_read)
    prog.step("Fig. 6b placements")

    strap = case("III", out.modes)
    k = strap.with_retention(_strap_only(strap)).root_stiffness(RPM)
    lag = {
        name: _strap_replaced(strap, kk).modes(rpm=RPM).frequency[0]
        for name, kk in (
            ("as Eq. 14 (k12 < 0)", k),
            ("cross terms removed", np.diag(np.diag(k))),
            ("cross terms of the other sign (k12 > 0)", flipped_cross_terms(k)),
        )
    }
    for name, f in lag.items():
        rows.append(
            (
                f"Points A (Case III, {RPM:g} rpm), strap {name}: first lag",
                f"{f:.2f} rad/s",
                "cross terms 'raise' it",
            )
        )
    prog.step("Points A")

    ky = paper.TABLE1["I"]["k_y"]
    k4 = case("I", out.modes, k_y=ky / 4)
    d_flat = k4.divergence_rpm()
    rows.append(("Fig. 11: Case I at k_y/4, unconed, no pitch", f"{fmt(d_flat, 5)} rpm", "326 rpm"))
    for pitch in FIG6_PITCHES:
        d = k4.divergence_rpm(collective_deg=pitch, coning_deg=FIG6_CONING)
        rows.append(
            (
                f"Fig. 11: Case I at k_y/4, coning {FIG6_CONING:g} deg, pitch {pitch:g} deg",
                f"{fmt(d, 5)} rpm",
                "326 rpm",
            )
        )
    prog.step("Fig. 11 at Fig. 6's state")

    doc.section(
        "The paper's unreproduced numbers, computed",
        [
            f"Fig. 6b's first lag mode (paper {PAPER_FIG6_LAG:g} rad/s): Case I-special as read "
            "has its lag hinge at the rotor centre and no lag spring, so its rigid lag mode has "
            "no stiffness (neutral unconed; coned, a real root pair). What it calls 'lag 1' is "
            f"then the first elastic lag mode, {f_read:.2f} rad/s here (pitch "
            f"{FIG6_PITCHES[0]:g} deg), not a sub-1/rev mode. Each placement below gives the "
            "rigid lag mode a stiffness, all other parts as Case I-special at Fig. 6's delta3, "
            f"coning and both pitches; 1/rev is {om:.2f} rad/s.",
            "Points A of Fig. 11: Case III's strap replaced by its Eq. 14 stiffness at "
            f"{RPM:g} rpm, with its cross terms as computed (negative for a strap clamped at the "
            "hub), removed, and of the other sign; the paper says the cross terms raise the "
            "first lag frequency.",
            "Fig. 11's divergence of Case I at k_y/4 also at Fig. 6's coning and pitch (found "
            "directly as the speed where the stiffness turns singular).",
        ],
        table=(["configuration", "ours", "paper"], rows),
    )


#: Adds this module's section to the document.
add_sections = unreproduced
