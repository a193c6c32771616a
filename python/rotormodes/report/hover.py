"""Beyond the paper: its three cases in hover (docs/theory.md §9,
docs/hover.md): lag damping against collective with and without the lag
damper, and the effect of δ3 and of the lag snubber's α2."""

from __future__ import annotations

import numpy as np

from ..hover import Aerodynamics
from .common import RPM, Output, case, fmt
from .document import Document

#: Progress steps this module takes.
STEPS = 2
#: The rotor in the air: 4 blades of 0.4572 m (18 in) chord, lift from the
#: attachment, a = 5.73, c_d0 = 0.01, sea level.
BLADES, CHORD = 4, 0.4572
#: Collectives of the studies (deg).
COLLECTIVE = np.linspace(0.0, 12.0, 13)
CASES = ("I", "II", "III")
#: δ3 (deg) and lag-snubber offsets h (m; Table 1: 0.0508) of the coupling study.
DELTA3 = (0.0, 30.0, 45.0)
SNUBBER_H = (0.0508, -0.0508, 0.2032)


def aerodynamics() -> Aerodynamics:
    return Aerodynamics(blades=BLADES, chord=CHORD)


def lag_damping(rotor, air=None, collective=COLLECTIVE, rpm=RPM):
    """The first lag mode's damping ratio over ``collective`` in hover, and
    the sweep."""
    s = rotor.hover_stability(
        rpm=rpm, collective_deg=collective, aerodynamics=air or aerodynamics()
    )
    k = next(i for i, n in enumerate(s.kind) if n.startswith("lag"))
    return s.damping_ratio[:, k], s


def cases_study(modes):
    """Per case: Lock number, solidity, C_T and coning at 8 deg, and the lag
    damping over collective with the Table 1 damper and without it."""
    air = aerodynamics()
    out = {}
    for name in CASES:
        rotor = case(name, modes)
        with_damper, s = lag_damping(rotor, air)
        without, s0 = lag_damping(case(name, modes, c_xi=0.0), air)
        i8 = int(np.argmin(abs(COLLECTIVE - 8.0)))
        out[name] = dict(
            gamma=air.lock_number(rotor.blade),
            sigma=air.solidity(rotor.blade),
            ct8=float(s.equilibrium["thrust_coefficient"][i8]),
            coning8=float(s.equilibrium["coning_deg"][i8]),
            lag8=float(s.equilibrium["lag_deg"][i8]),
            damper=with_damper,
            no_damper=without,
            boundary=s0.crossings(next(i for i, n in enumerate(s0.kind) if n.startswith("lag"))),
        )
    return out


def couplings_study(modes):
    """Lag damping over collective without the damper: δ3 of the pitch link,
    and the lag snubber's offset h (its α2 = lever/h)."""
    air = aerodynamics()
    d3 = {
        n: [lag_damping(case(n, modes, c_xi=0.0, delta3_deg=d), air)[0] for d in DELTA3]
        for n in CASES
    }
    sn = {
        n: [
            lag_damping(case(n, modes, c_xi=0.0, **{"lag_snubber.h": h}), air)[0] for h in SNUBBER_H
        ]
        for n in CASES
    }
    return d3, sn


def _draw_cases(res):
    def draw(plt):
        fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.0))
        for name, r in res.items():
            (line,) = axes[0].plot(COLLECTIVE, r["damper"], marker="o", ms=3, label=f"Case {name}")
            axes[1].plot(
                COLLECTIVE,
                r["no_damper"],
                marker="o",
                ms=3,
                color=line.get_color(),
                label=f"Case {name}",
            )
        for ax, t in zip(
            axes, ("with the lag damper (Table 1)", "without the lag damper"), strict=True
        ):
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_xlabel("collective (deg)")
            ax.set_ylabel("lag 1 damping ratio")
            ax.set_title(f"hover at {RPM:g} rpm, {t}", fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        return fig

    return draw


def _draw_couplings(d3, sn):
    def draw(plt):
        fig, axes = plt.subplots(2, 3, figsize=(12.0, 6.6), sharex=True)
        for j, name in enumerate(CASES):
            for z, d in zip(d3[name], DELTA3, strict=True):
                axes[0, j].plot(COLLECTIVE, z, marker="o", ms=3, label=f"δ3 = {d:g}°")
            for z, h in zip(sn[name], SNUBBER_H, strict=True):
                axes[1, j].plot(COLLECTIVE, z, marker="o", ms=3, label=f"snubber h = {h:g} m")
            for i in range(2):
                ax = axes[i, j]
                ax.axhline(0.0, color="k", lw=0.8)
                ax.grid(alpha=0.3)
                ax.legend(fontsize=7)
                ax.set_title(f"Case {name}, no lag damper", fontsize=9)
                ax.set_ylabel("lag 1 damping ratio")
            axes[1, j].set_xlabel("collective (deg)")
        fig.tight_layout()
        return fig

    return draw


def add_sections(out: Output, doc: Document, prog) -> None:
    res = cases_study(out.modes)
    prog.step("hover: cases")
    header = ["collective_deg"] + [f"case_{n}_{k}" for n in CASES for k in ("damper", "no_damper")]
    rows = [
        [float(c)] + [float(res[n][k][i]) for n in CASES for k in ("damper", "no_damper")]
        for i, c in enumerate(COLLECTIVE)
    ]
    name = out.csv("hover_lag_damping.csv", header, rows)
    fig = out.figure("hover_lag_damping.png", _draw_cases(res))
    table = [
        [
            "case",
            "γ",
            "σ",
            "C_T at 8°",
            "coning at 8° (deg)",
            "lag at 8° (deg)",
            "ζ lag, 0° / 12°, damper",
            "ζ lag, 0° / 12°, no damper",
        ]
    ]
    for n, r in res.items():
        table.append(
            [
                n,
                fmt(r["gamma"]),
                fmt(r["sigma"]),
                fmt(r["ct8"]),
                fmt(r["coning8"]),
                fmt(r["lag8"]),
                f"{fmt(r['damper'][0])} / {fmt(r['damper'][-1])}",
                f"{fmt(r['no_damper'][0])} / {fmt(r['no_damper'][-1])}",
            ]
        )
    doc.section(
        "Beyond the paper: the three cases in hover",
        [
            f"The paper's cases in the air (docs/theory.md §9): {BLADES} blades of {CHORD} m "
            "chord, "
            "lift from the attachment to the tip, a = 5.73, c_d0 = 0.01, sea level, "
            f"{RPM:g} rpm, uniform momentum inflow; the lag damping of the linearized modes about "
            "the steady hover state, with Table 1's lag damper and without it."
        ],
        fig,
        [name],
        table=(table[0], table[1:]),
    )
    d3, sn = couplings_study(out.modes)
    prog.step("hover: couplings")
    header = (
        ["collective_deg"]
        + [f"case_{n}_delta3_{d:g}" for n in CASES for d in DELTA3]
        + [f"case_{n}_h_{h:g}" for n in CASES for h in SNUBBER_H]
    )
    rows = [
        [float(c)]
        + [float(d3[n][j][i]) for n in CASES for j in range(len(DELTA3))]
        + [float(sn[n][j][i]) for n in CASES for j in range(len(SNUBBER_H))]
        for i, c in enumerate(COLLECTIVE)
    ]
    name = out.csv("hover_couplings.csv", header, rows)
    fig = out.figure("hover_couplings.png", _draw_couplings(d3, sn))
    doc.section(
        "Beyond the paper: δ3 and α2 in hover",
        [
            "Without the lag damper, the first lag mode's damping over collective for the pitch "
            f"link's δ3 = {', '.join(f'{d:g}' for d in DELTA3)} deg (top) and the lag snubber's "
            f"offset h = {', '.join(f'{h:g}' for h in SNUBBER_H)} m (bottom; its pitch-lag "
            "coupling α2 = lever/h with a rigid snubber, Eq. 12b: a negative h reverses it)."
        ],
        fig,
        [name],
    )
