"""``rotormodes sensitivities`` and ``rotormodes solve-for``: the design
studies of :meth:`Rotor.sensitivities` and :meth:`Rotor.solve_for`
(docs/sensitivities.md) on an input file or a paper case.

``rotormodes sensitivities FILE --rpm R --param k_c,snubber_damper.k`` prints
each mode's derivatives with respect to each parameter; ``rotormodes
solve-for FILE --param P --mode "lag 1" --damping-ratio 0.03 --bounds A:B``
finds the value of ``P`` that puts the mode at the target. Both take
``--json`` (stdout) and ``--csv PATH``.
"""

from __future__ import annotations

import json
import math
import sys

from ._output import write_csv


def _names(text: str) -> list[str]:
    return [p.strip() for p in text.split(",") if p.strip()]


def _bounds(text: str) -> tuple[float, float]:
    import argparse

    try:
        lo, hi = (float(x) for x in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LO:HI (e.g. 0:5e5), got {text!r}") from None
    return lo, hi


def add_parsers(sub, add_source, add_operating) -> None:
    """Registers the ``sensitivities`` and ``solve-for`` subcommands."""
    s = sub.add_parser(
        "sensitivities",
        help="design sensitivities of every mode at one operating point",
        description="First derivatives of each mode's frequency and damping ratio with "
        "respect to named parameters (any retention parameter, part.param for any part, "
        "a table's scale such as flexbeam.ei_lag_scale or blade.mass_scale, "
        "blade.point_masses[k].mass, rpm, collective_deg, coning_deg), analytic from one "
        "solve (docs/sensitivities.md).",
    )
    add_source(s)
    add_operating(s)
    s.add_argument(
        "--param",
        required=True,
        action="append",
        type=_names,
        help="parameter names, comma-separated or the option repeated (e.g. k_c,delta3_deg)",
    )
    s.add_argument("--n-modes", type=int, help="the lowest N modes (default: the converged ones)")
    s.add_argument(
        "--all", action="store_true", help="every mode, converged or not (default: converged)"
    )
    s.add_argument("--csv", help="write one row per mode and parameter to this CSV")

    f = sub.add_parser(
        "solve-for",
        help="the parameter value that puts a mode at a target",
        description="The value of one parameter, within --bounds, at which the named mode "
        "has the given frequency (rad/s), per-rev frequency or damping ratio (Newton on the "
        "analytic derivative, bracketed; docs/sensitivities.md).",
    )
    add_source(f)
    add_operating(f)
    f.add_argument("--param", required=True, help="the parameter to vary, e.g. k_c")
    f.add_argument("--mode", default="lag 1", help="the mode's name (default 'lag 1')")
    target = f.add_mutually_exclusive_group(required=True)
    target.add_argument("--frequency", type=float, help="target natural frequency (rad/s)")
    target.add_argument("--per-rev", type=float, help="target frequency per rev")
    target.add_argument("--damping-ratio", type=float, help="target damping ratio")
    f.add_argument("--bounds", required=True, type=_bounds, help="LO:HI of the parameter")
    f.add_argument("--csv", help="write the result (one row) to this CSV")


def _finite(x):
    x = float(x)
    return x + 0.0 if math.isfinite(x) else None


def _sensitivities(args, rotor, op, error) -> None:
    params = [p for group in args.param for p in group]
    if not params:
        raise error("--param: no parameter names given")
    if args.n_modes is not None and args.n_modes < 1:
        raise error(f"invalid value for `--n-modes`: {args.n_modes} (at least 1)")
    s = rotor.sensitivities(
        op["rpm"],
        params,
        collective_deg=op["collective_deg"],
        coning_deg=op["coning_deg"],
        method=args.method,
    )
    n = len(s.kind)
    if args.all:
        count = n
    elif args.n_modes is not None:
        count = min(args.n_modes, n)
    else:
        conv = s.converged
        count = n if conv.all() else int(conv.argmin())
    freq = abs(s.eigenvalues)
    rows = [
        (
            i + 1,
            s.kind[i],
            p,
            _finite(s.values[j]),
            _finite(freq[i]),
            _finite(s.d_frequency[i, j]),
            _finite(s.d_damping_ratio[i, j]),
            _finite(s.normalized_frequency[i, j]),
            _finite(s.normalized_damping_ratio[i, j]),
            bool(s.valid[i, j]),
            s.reasons[i][j],
        )
        for i in range(count)
        for j, p in enumerate(s.parameters)
    ]
    header = [
        "mode",
        "kind",
        "parameter",
        "value",
        "frequency_rad_s",
        "d_frequency",
        "d_damping_ratio",
        "normalized_frequency",
        "normalized_damping_ratio",
        "valid",
        "reason",
    ]
    if args.csv:
        write_csv(args.csv, header, rows)
    if args.json:
        json.dump(
            {
                **op,
                "parameters": s.parameters,
                "values": [_finite(v) for v in s.values],
                "kind": s.kind[:count],
                "frequency_rad_s": [_finite(x) for x in freq[:count]],
                "damping_ratio": [_finite(-lam.real / abs(lam)) for lam in s.eigenvalues[:count]],
                "converged": s.converged[:count].tolist(),
                "rows": [dict(zip(header, r, strict=True)) for r in rows],
                "warnings": s.warnings,
            },
            sys.stdout,
            indent=1,
        )
        print()
    elif not args.csv:
        print(
            f"sensitivities at {op['rpm']:g} rpm, collective {op['collective_deg']:g} deg, "
            f"coning {op['coning_deg']:g} deg; normalized: % of ω and Δζ per % of the parameter"
        )
        print(s.table(n_modes=args.n_modes, all_modes=args.all), end="")


def _solve_for(args, rotor, op, error) -> None:
    targets = {
        "frequency": args.frequency,
        "per_rev": args.per_rev,
        "damping_ratio": args.damping_ratio,
    }
    target = {k: v for k, v in targets.items() if v is not None}
    r = rotor.solve_for(
        args.param,
        args.mode,
        rpm=op["rpm"],
        bounds=args.bounds,
        collective_deg=op["collective_deg"],
        coning_deg=op["coning_deg"],
        method=args.method,
        **target,
    )
    header = [
        "parameter",
        "value",
        "mode",
        "quantity",
        "target",
        "achieved",
        "iterations",
        "solves",
        "bisections",
    ]
    row = [getattr(r, h) for h in header]
    if args.csv:
        write_csv(args.csv, header, [row])
    if args.json:
        json.dump({**op, **dict(zip(header, row, strict=True))}, sys.stdout, indent=1)
        print()
    elif not args.csv:
        unit = {"frequency": " rad/s", "per_rev": " per rev", "damping_ratio": ""}[r.quantity]
        print(
            f"{r.parameter} = {r.value:.10g}: {r.mode} {r.quantity} {r.achieved:.10g}{unit} "
            f"(target {r.target:g}) at {op['rpm']:g} rpm; {r.iterations} iterations "
            f"({r.bisections} bisections), {r.solves} solves"
        )


def run(args, rotor, op, error) -> None:
    """Runs ``args.command`` (``sensitivities`` or ``solve-for``) on
    ``rotor`` at the operating point ``op`` (rpm, collective_deg, coning_deg);
    usage errors raise ``error``."""
    if args.command == "sensitivities":
        _sensitivities(args, rotor, op, error)
    else:
        _solve_for(args, rotor, op, error)
