"""``rotormodes ground-resonance FILE --blades N --hub HUB.toml``: N identical
blades on a hub moving in x and y (docs/ground-resonance.md): the Coleman
diagram over rotor speed, the unstable speed bands and, with
``--required-damping``, the smallest lag damper rate that removes them."""

from __future__ import annotations

import json
import math
import sys

from ._output import fixed as _fixed
from ._output import write_csv


def add_parser(sub, add_source, add_operating, add_values) -> None:
    """Registers the ``ground-resonance`` subcommand."""
    g = sub.add_parser(
        "ground-resonance",
        help="coupled rotor-hub stability (ground resonance)",
        description="N identical blades on a hub moving in x and y (the hub in a TOML "
        "[hub] table, docs/input-format.md): fixed-frame modes tracked over rotor speed "
        "(a Coleman diagram), the unstable speed bands, and optionally the lag damper "
        "rate that removes them (docs/theory.md, Ground resonance).",
    )
    add_source(g)
    g.add_argument("--blades", type=int, required=True, help="number of blades (at least 3)")
    g.add_argument(
        "--hub", required=True, help="TOML file with a [hub] table: m_x, m_y, k_x, k_y, c_x, c_y"
    )
    add_values(g, "--rpm", "0:400:81", "speeds")
    g.add_argument(
        "--blade-modes", type=int, default=1, help="rotating lag modes per blade (default 1)"
    )
    add_operating(g, rpm=False)
    g.add_argument("--plot", help="write the Coleman diagram to this PNG")
    g.add_argument("--csv", help="write the tracked modes to this CSV")
    g.add_argument(
        "--required-damping",
        nargs="?",
        const="",
        metavar="PARAM",
        help="also find the smallest lag damper rate (retention parameter PARAM; without "
        "one, the rotor's lag damping element: a lag_damper's c_xi, an in-plane point "
        "damper's c, a lag_snubber's c or an angular damper's c on xi, named in the "
        "output) that keeps every mode stable over the --rpm range",
    )
    g.add_argument(
        "--margin",
        type=float,
        default=0.0,
        help="damping-ratio margin for --required-damping (default 0)",
    )


def _json_grid(a) -> list:
    """A 2-D array as nested lists, NaN as null (JSON has no NaN), no -0."""
    return [[None if not math.isfinite(x) else float(x) + 0.0 for x in row] for row in a]


def run(args, rotor, op) -> None:
    """``rotor`` and its operating point ``op`` (collective, coning) from the
    input; the hub from ``--hub``."""
    from .ground_resonance import GroundResonance, load_hub

    hub = load_hub(args.hub)
    gr = GroundResonance(
        rotor,
        args.blades,
        hub,
        args.blade_modes,
        collective_deg=op["collective_deg"],
        coning_deg=op["coning_deg"],
        method=args.method,
    )
    c = gr.coleman(args.rpm)
    need = None
    if args.required_damping is not None:
        need = gr.required_lag_damping(
            (float(args.rpm[0]), float(args.rpm[-1])),
            margin=args.margin,
            parameter=args.required_damping or None,
        )
    if args.csv:
        write_csv(args.csv, *c.rows())
    if args.plot:
        ax = c.plot(title=f"Coleman diagram, {gr.blades} blades")
        ax.figure.savefig(args.plot, dpi=120, bbox_inches="tight")
    if args.json:
        out = {
            **op,
            "blades": gr.blades,
            "blade_modes": gr.blade_modes,
            "hub": gr.hub,
            "hub_masses_kg": list(gr.hub_masses),
            "hub_frequencies_rad_s": list(gr.hub_frequencies),
            "rpm": c.rpm.tolist(),
            "label": c.labels,
            "kind": c.kind,
            "frequency_rad_s": _json_grid(c.frequency),
            "damping_ratio": _json_grid(c.damping_ratio),
            "real_part": _json_grid(c.real_part),
            "unstable_bands": c.bands,
        }
        if need is not None:
            out["required_damping"] = {
                "parameter": need.parameter,
                "element": need.element,
                "unit": need.unit,
                "value": need.value,
                "angular_rate_n_m_s_rad": need.angular_rate,
                "margin": need.margin,
                "worst_damping_ratio": need.worst_damping_ratio,
                "worst_rpm": need.worst_rpm,
                "worst_mode": need.worst_label,
            }
        json.dump(out, sys.stdout, indent=1)
        print()
        return
    mx, my = gr.hub_masses
    wx, wy = gr.hub_frequencies
    print(
        f"{gr.blades} blades, {gr.blade_modes} lag mode(s) each; hub with the blades' mass "
        "(root hardware and flexbeams included): "
        f"M_x = {mx:.1f} kg, M_y = {my:.1f} kg; uncoupled hub frequencies "
        f"{wx:.3f}, {wy:.3f} rad/s"
    )
    if c.bands:
        print("unstable bands:")
        for b in c.bands:
            lo = f"{b['lo']:.2f}" + (" (range start)" if b["open_lo"] else "")
            hi = f"{b['hi']:.2f}" + (" (range end)" if b["open_hi"] else "")
            print(
                f"  {lo} to {hi} rpm: {', '.join(b['modes'])}, largest growth rate "
                f"{b['max_real_part']:.4f} 1/s at {b['worst_rpm']:.2f} rpm"
            )
    else:
        print(f"stable from {c.rpm[0]:g} to {c.rpm[-1]:g} rpm")
    if need is not None:
        unit = f" {need.unit}" if need.unit else ""
        what = f"{need.element}; " if need.element else ""
        print(
            f"required lag damping: {need.parameter} = {need.value:.6g}{unit} "
            f"({what}{need.angular_rate:.6g} N.m.s/rad on the lag angle) for a damping ratio of at "
            f"least {need.margin:g} from {c.rpm[0]:g} to {c.rpm[-1]:g} rpm; least damped there: "
            f"{need.worst_label} at {need.worst_rpm:.2f} rpm"
        )
    if not args.csv:
        n = len(c.labels)
        print("fixed-frame frequency Im(lambda) (rad/s) and damping ratio")
        print("  rpm  " + "  ".join(f"{k:>18}" for k in c.labels))
        for i, r in enumerate(c.rpm):
            cells = [
                f"{_fixed(c.frequency[i, j], 3):>10} {_fixed(c.damping_ratio[i, j], 4):>7}"
                for j in range(n)
            ]
            print(f"{r:5.0f}  " + "  ".join(cells))
