"""``rotormodes hover FILE --collective 0:12:13 --plot lag_damping.png``:
hover stability over collective (docs/hover.md). The input file needs an
``[aerodynamics]`` table (docs/input-format.md); ``--case I`` flies a paper
case with the rotor of docs/hover.md (4 blades, 0.4572 m chord)."""

from __future__ import annotations

import json
import math

from . import _core


def add_parser(sub, add_source, add_values) -> None:
    h = sub.add_parser(
        "hover",
        help="hover aeroelastic stability over collective",
        description="Steady hover state and the damping of the linearized modes over "
        "collective (the file's [aerodynamics] table; docs/hover.md).",
    )
    add_source(h)
    h.add_argument("--rpm", type=float, help="rotor speed, rpm (default: the file's [operating])")
    add_values(h, "--collective", "0:12:13", "collectives (deg)")
    h.add_argument(
        "--precone-deg",
        type=float,
        help="precone (deg; default the file's [operating] coning, else 0)",
    )
    h.add_argument("--n-modes", type=int, default=6, help="modes to follow (default 6)")
    h.add_argument("--plot", metavar="PNG", help="draw the lag damping against collective")


def run(args, rotor, text, error) -> None:
    """``rotor`` loaded from the file whose ``text`` holds ``[aerodynamics]``."""
    air = _core.Aerodynamics.from_toml(text) if text is not None else None
    if air is None and getattr(args, "case", None):
        # A paper case in the air as docs/hover.md states it: 4 blades of
        # 0.4572 m chord (the report's rotor).
        from .report.hover import aerodynamics

        air = aerodynamics()
    if air is None:
        raise error("hover needs an [aerodynamics] table in the input file (docs/input-format.md)")
    rpm = args.rpm
    if rpm is None:
        if not rotor.has_operating:
            raise error("no rotor speed: give --rpm or an [operating] rpm in the file")
        rpm = rotor.operating["rpm"]
    s = rotor.hover_stability(
        rpm=rpm,
        collective_deg=args.collective,
        aerodynamics=air,
        n_modes=args.n_modes,
        precone_deg=args.precone_deg,
    )
    eq = s.equilibrium
    if args.json:
        out = {
            "rpm": rpm,
            "collective_deg": [float(x) for x in s.collective_deg],
            "kind": s.kind,
            "frequency": [[_num(x) for x in r] for r in s.frequency],
            "damping_ratio": [[_num(x) for x in r] for r in s.damping_ratio],
            "stable": [bool(x) for x in s.stable],
            "equilibrium": {k: [float(x) for x in v] for k, v in eq.items()},
            "boundary": {s.kind[k]: s.crossings(k) for k in range(len(s.kind))},
        }
        print(json.dumps(out, indent=1))
    else:
        print(f"hover at {rpm:g} rpm: damping ratio of each mode over collective")
        print(
            f"{'coll':>6} {'coning':>7} {'lag':>7} {'C_T':>9}  "
            + " ".join(f"{k:>10}" for k in s.kind)
        )
        for i, c in enumerate(s.collective_deg):
            zs = " ".join(f"{_cell(z):>10}" for z in s.damping_ratio[i])
            print(
                f"{c:6.2f} {eq['coning_deg'][i]:7.3f} {eq['lag_deg'][i]:7.3f} "
                f"{eq['thrust_coefficient'][i]:9.5f}  {zs}" + ("" if s.stable[i] else "  unstable")
            )
        for k, name in enumerate(s.kind):
            for c in s.crossings(k):
                print(f"stability boundary: {name} crosses zero damping at {c:.3f} deg")
    if args.plot:
        s.plot(path=args.plot, title=f"hover at {rpm:g} rpm")


def _num(x):
    return None if not math.isfinite(x) else float(x)


def _cell(z) -> str:
    return "-" if not math.isfinite(z) else f"{z:.5f}"
