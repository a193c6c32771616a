"""The ``rotormodes`` command line.

``rotormodes paper --out DIR`` reruns the paper's studies and writes a
report; ``modes``, ``campbell``, ``sweep`` and ``divergence`` work on an input
file (TOML, see docs/input-format.md) or a built-in paper case
(``--case I``); ``ground-resonance`` puts N such blades on a hub (a ``[hub]``
table); ``sensitivities`` and ``solve-for`` are the design studies
(``cli_study``). Exit codes: 0 done, 2 bad input (a message, no traceback).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings

import numpy as np

from . import _core, cli_explore, cli_ground_resonance, cli_hover, cli_study, paper
from ._output import fixed as _fixed
from ._output import write_csv as _write_csv
from .io import DESIGN_EXAMPLES, load, load_example


class CliError(Exception):
    """A usage error reported as one line."""


def _modes_arg(text: str) -> tuple[int, int, int]:
    try:
        parts = tuple(int(p) for p in text.replace(" ", "").split(","))
    except ValueError:
        parts = ()
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"expected LAG,FLAP,TORSION (e.g. 4,4,2), got {text!r}")
    return parts


def parse_values(text: str) -> np.ndarray:
    """``a,b,c`` (a list), ``start:stop:count`` (inclusive, like
    numpy.linspace) or ``log:start:stop:count`` (geometric)."""
    try:
        if text.startswith("log:"):
            a, b, n = text[4:].split(":")
            return np.geomspace(float(a), float(b), int(n))
        if ":" in text:
            a, b, n = text.split(":")
            return np.linspace(float(a), float(b), int(n))
        return np.array([float(x) for x in text.split(",") if x.strip()])
    except ValueError as e:
        raise argparse.ArgumentTypeError(
            f"expected a,b,c or start:stop:count or log:start:stop:count, got {text!r}"
        ) from e


def _add_values(p: argparse.ArgumentParser, flag: str, default: str, what: str) -> None:
    """An option taking several values (``start:stop:count``, inclusive, or
    ``a,b,c``; default ``default``): ``what`` they are, in its help."""
    p.add_argument(
        flag,
        type=parse_values,
        default=parse_values(default),
        help=f"{what}: start:stop:count (inclusive) or a,b,c (default {default})",
    )


def _add_source(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", nargs="?", help="input file (TOML); or use --case")
    p.add_argument("--case", choices=paper.CASES, help="a built-in paper case instead of FILE")
    p.add_argument(
        "--modes", type=_modes_arg, help="override the cantilever modes LAG,FLAP,TORSION"
    )
    p.add_argument(
        "--method",
        choices=("lagrange", "descriptor", "pseudo"),
        default="lagrange",
        help="constraint formulation (default lagrange)",
    )
    p.add_argument("--json", action="store_true", help="machine-readable output on stdout")


def _add_operating(p: argparse.ArgumentParser, rpm: bool = True) -> None:
    if rpm:
        p.add_argument(
            "--rpm", type=float, help="rotor speed, rpm (default: the file's [operating])"
        )
    p.add_argument("--collective-deg", type=float, help="collective pitch, degrees")
    p.add_argument("--coning-deg", type=float, help="coning (precone), degrees")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="rotormodes",
        description="In-vacuo modes of helicopter rotor blades on their root retention systems.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    rep = sub.add_parser(
        "paper",
        help="rerun the paper's studies and write a report",
        description="Rerun the paper's studies on its three cases and write "
        "figures (PNG), curves (CSV) and index.html/index.md to DIR.",
    )
    rep.add_argument("--out", required=True, help="directory for the report (created)")
    rep.add_argument(
        "--modes",
        type=_modes_arg,
        default=(4, 4, 2),
        help="cantilever modes per family LAG,FLAP,TORSION (default 4,4,2, as the paper)",
    )

    m = sub.add_parser(
        "modes",
        help="modes at one operating point",
        description="Frequencies, damping ratios and mode names at one speed.",
    )
    _add_source(m)
    _add_operating(m)
    m.add_argument(
        "--n-modes",
        type=int,
        help="print only the lowest N modes (default: the converged ones; --json: all)",
    )
    m.add_argument(
        "--all",
        action="store_true",
        help="print every mode the basis gives, converged or not (marked *)",
    )
    m.add_argument(
        "--check",
        action="store_true",
        help="check the eigen-residual and print the basis error estimate of the lowest modes",
    )

    c = sub.add_parser(
        "campbell",
        help="Campbell diagram over rotor speed",
        description="Modes tracked over rotor speed (by shape correlation).",
    )
    _add_source(c)
    _add_values(c, "--rpm", "0:400:41", "speeds")
    _add_operating(c, rpm=False)
    c.add_argument("--n-modes", type=int, default=8, help="modes to track (default 8)")
    c.add_argument("--plot", help="write the diagram to this PNG")
    c.add_argument(
        "--units",
        choices=("rad/s", "Hz", "per_rev"),
        default=None,
        help="plot units (default per_rev with an operating speed, else rad/s)",
    )
    c.add_argument("--damping", action="store_true", help="add a damping-ratio panel to the plot")
    c.add_argument(
        "--blades", type=int, help="blade count: its per-rev line is emphasized in the plot"
    )
    c.add_argument(
        "--operating-rpm",
        type=float,
        help="speed at which curves are chosen and named (default: the file's "
        "[operating] rpm, else the highest speed)",
    )
    c.add_argument("--csv", help="write the curves to this CSV")

    s = sub.add_parser(
        "sweep",
        help="sweep a retention or operating parameter",
        description="Modes tracked over the values of one parameter: any "
        "retention parameter by name (k_c, delta3_deg, h, k_xi, k_y, ...; "
        "part.param for any part; a table's scale such as flexbeam.ei_lag_scale or "
        "blade.ei_flap_scale; blade.point_masses[k].mass) or rpm, collective_deg, coning_deg.",
    )
    _add_source(s)
    s.add_argument("--param", required=True, help="parameter name, e.g. k_c or delta3_deg")
    s.add_argument(
        "--values",
        required=True,
        type=parse_values,
        help="a,b,c or start:stop:count or log:start:stop:count",
    )
    _add_operating(s)
    s.add_argument("--n-modes", type=int, default=8, help="modes to track (default 8)")
    s.add_argument("--plot", help="write the curves to this PNG")
    s.add_argument("--csv", help="write the curves to this CSV")
    s.add_argument(
        "--store",
        metavar="DIR",
        help="run the sweep as a study kept in this Zarr store (rotormodes.distributed."
        "sweep: the lowest --n-modes of each solve, untracked); each finished chunk is "
        "written as it completes, and running again computes only the missing chunks",
    )
    s.add_argument(
        "--resume",
        action="store_true",
        help="continue the study in --store DIR (which must exist and hold the same study)",
    )
    s.add_argument(
        "--chunk-size", type=int, default=2000, help="solves per stored chunk (default 2000)"
    )

    d = sub.add_parser(
        "divergence",
        help="centrifugal divergence speed",
        description="The speed where the stiffness turns singular (found "
        "directly), beside the rigid-blade value of paper Eq. 15.",
    )
    _add_source(d)
    _add_operating(d, rpm=False)

    cli_ground_resonance.add_parser(sub, _add_source, _add_operating, _add_values)

    cli_hover.add_parser(sub, _add_source, _add_values)
    cli_explore.add_parser(sub)
    cli_study.add_parsers(sub, _add_source, _add_operating)

    e = sub.add_parser(
        "example",
        help="print a paper case (or a design example) as an input file",
        description="Print a built-in paper case's or design example's input file (TOML).",
    )
    e.add_argument("name", choices=[*paper.CASES, *DESIGN_EXAMPLES])
    return p


def _rotor(args):
    if args.file and args.case:
        raise CliError("give FILE or --case, not both")
    if args.case:
        rotor = load_example(args.case)
    elif args.file:
        rotor = load(args.file)
    else:
        raise CliError("an input FILE or --case NAME is required")
    if args.modes:
        rotor = rotor.with_modes(args.modes)
    return rotor


def _op(args, rotor, need_rpm=True):
    o = rotor.operating
    given = getattr(args, "rpm", None)
    if need_rpm and hasattr(args, "rpm") and given is None and not rotor.has_operating:
        raise CliError(
            "no rotor speed: the input has no [operating] section; give --rpm "
            "(or add [operating] rpm = ... to the file)"
        )
    out = {
        "collective_deg": o["collective_deg"]
        if args.collective_deg is None
        else args.collective_deg,
        "coning_deg": o["coning_deg"] if args.coning_deg is None else args.coning_deg,
    }
    if hasattr(args, "rpm") and not isinstance(args.rpm, np.ndarray):
        out["rpm"] = o["rpm"] if args.rpm is None else args.rpm
    return out


def _print_tracked(label: str, kinds, rows, x_format: str) -> None:
    """A tracked result's rows (x, frequencies..., damping ratios...) as a
    table: each curve's frequency (rad/s) beside its damping ratio."""
    n = len(kinds)
    width = len(format(0.0, x_format))
    print(f"{label:>{width}}  " + "  ".join(f"{k:>18}" for k in kinds))
    for r in rows:
        cells = [
            f"{_fixed(f, 3):>10} {_fixed(z, 4):>7}"
            for f, z in zip(r[1 : n + 1], r[n + 1 :], strict=True)
        ]
        print(f"{r[0]:{x_format}}  " + "  ".join(cells))


def _finite(x):
    return None if x is None or not math.isfinite(x) else float(x)


def _cmd_modes(args) -> None:
    rotor = _rotor(args)
    op = _op(args, rotor)
    m = rotor.modes(
        op["rpm"], op["collective_deg"], op["coning_deg"], method=args.method, check=args.check
    )
    n = len(m) if args.n_modes is None else args.n_modes
    if n < 1:
        raise CliError(f"invalid value for `--n-modes`: {n} (at least 1)")
    acc = None
    if args.check:
        acc = rotor.blade.accuracy(
            op["rpm"],
            n_modes=min(n, len(m), 6),
            retention=rotor.retention,
            collective_deg=op["collective_deg"],
            coning_deg=op["coning_deg"],
        )
    if args.json:
        sl = slice(0, n)
        json.dump(
            {
                **op,
                "frequency_rad_s": m.frequency[sl].tolist(),
                "frequency_hz": m.frequency_hz[sl].tolist(),
                "per_rev": None if m.per_rev is None else m.per_rev[sl].tolist(),
                "damping_ratio": (m.damping_ratio[sl] + 0.0).tolist(),
                "kind": m.kind[sl],
                "label": m.labels[sl],
                "converged": m.converged[sl].tolist(),
                "real_roots": (m.real_roots + 0.0).tolist(),
                "stable": m.stable[sl].tolist(),
                "is_stable": m.is_stable,
                "divergent_directions": m.divergent_directions,
                "warnings": m.warnings,
                **(
                    {}
                    if acc is None
                    else {
                        "basis": rotor.blade.basis,
                        "frequency_error_estimate": acc["frequency_error"].tolist(),
                        "damping_error_estimate": acc["damping_error"].tolist(),
                        "basis_warnings": acc["warnings"],
                    }
                ),
            },
            sys.stdout,
            indent=1,
        )
        print()
    else:
        print(m.table(n_modes=args.n_modes, all_modes=args.all), end="")
        if acc is not None:
            print(
                f"basis {rotor.blade.basis} {acc['modes']}: estimated error of the lowest "
                f"{len(acc['frequency'])} modes against {acc['richer']}: frequency "
                f"{acc['worst_frequency_error']:.1e} (relative), damping ratio "
                f"{acc['worst_damping_error']:.1e} (absolute)"
            )
    for w in [] if acc is None else acc["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    if not m.is_stable:
        print("note: unstable (see the table's `unstable` lines)", file=sys.stderr)


def _cmd_campbell(args) -> None:
    rotor = _rotor(args)
    op = _op(args, rotor)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = rotor.campbell(
            args.rpm,
            n_modes=args.n_modes,
            collective_deg=op["collective_deg"],
            coning_deg=op["coning_deg"],
            method=args.method,
            operating_rpm=args.operating_rpm,
        )
    if c.warnings:
        from .results import collected

        print(f"note: {collected(c.warnings)}", file=sys.stderr)
    if args.csv:
        _write_csv(args.csv, *c.rows())
    if args.plot:
        ax = c.plot(
            title="Campbell diagram", units=args.units, damping=args.damping, blades=args.blades
        )
        ax.figure.savefig(args.plot, dpi=120, bbox_inches="tight")
    if args.json:
        json.dump(
            {
                "rpm": c.rpm.tolist(),
                "reference_rpm": c.reference_rpm,
                "kind": c.kind,
                "label": c.labels,
                "kind_at": c.kind_at,
                "frequency_rad_s": c.frequency.tolist(),
                "damping_ratio": (c.damping_ratio + 0.0).tolist(),
                "real_part": (c.real_part + 0.0).tolist(),
                "warnings": c.warnings,
            },
            sys.stdout,
            indent=1,
        )
        print()
    elif not args.csv:
        print(f"frequency (rad/s) and damping ratio; curves named at {c.reference_rpm:g} rpm")
        _print_tracked("rpm", c.kind, c.rows()[1], "5.0f")


def _sweep_study(args) -> None:
    """``sweep --store DIR [--resume]``: the sweep as a study kept in a Zarr store."""
    if not args.store:
        raise CliError("--resume needs --store DIR")
    if args.csv or args.plot or args.json:
        raise CliError("--store keeps the results in DIR; --csv, --plot and --json need no --store")
    from . import distributed

    rotor = _rotor(args)
    op = _op(args, rotor, need_rpm=args.param != "rpm")
    grid = {args.param: args.values}
    rpm = op.get("rpm")
    if args.param == "rpm":
        grid, rpm = {}, args.values
    for name in ("collective_deg", "coning_deg"):
        if op[name] != 0.0 and name not in grid:
            grid[name] = [op[name]]
    ds = distributed.sweep(
        rotor,
        grid,
        rpm=rpm,
        n_modes=args.n_modes,
        method=args.method,
        chunk_size=args.chunk_size,
        store=args.store,
        resume=True if args.resume else None,
    )
    n, before = ds.attrs["chunks"], ds.attrs["chunks_stored"]
    print(
        f"study in {args.store}: {n} chunks ({before} found stored, {n - before} computed), "
        f"frequency and damping ratio of {ds.frequency.size // args.n_modes} solves"
    )


def _cmd_sweep(args) -> None:
    if args.store or args.resume:
        _sweep_study(args)
        return
    rotor = _rotor(args)
    op = _op(args, rotor, need_rpm=args.param != "rpm")
    s = rotor.sweep(
        args.param,
        args.values,
        rpm=op["rpm"],
        n_modes=args.n_modes,
        collective_deg=op["collective_deg"],
        coning_deg=op["coning_deg"],
        method=args.method,
    )
    header, rows = s.rows()
    if args.csv:
        _write_csv(args.csv, header, rows)
    if args.plot:
        ax = s.plot()
        ax.figure.savefig(args.plot, dpi=120, bbox_inches="tight")
    if args.json:
        json.dump(
            {
                "parameter": args.param,
                "values": s.values.tolist(),
                "kind": s.kind,
                "frequency_rad_s": s.frequency.tolist(),
                "damping_ratio": (s.damping_ratio + 0.0).tolist(),
            },
            sys.stdout,
            indent=1,
        )
        print()
    elif not args.csv:
        print("frequency (rad/s) and damping ratio")
        _print_tracked(args.param, s.kind, rows, "12.5g")


def _cmd_divergence(args) -> None:
    rotor = _rotor(args)
    op = _op(args, rotor)
    d = rotor.divergence(collective_deg=op["collective_deg"], coning_deg=op["coning_deg"])
    if args.json:
        json.dump(
            {
                "divergence_rpm": _finite(d["rpm"]),
                "rigid_eq15_rpm": _finite(d["rigid_rpm"]),
                "neutral_directions": d["neutral"],
                "searched_to_rpm": _finite(d["searched_to_rpm"]),
            },
            sys.stdout,
            indent=1,
        )
        print()
        return
    rpm = d["rpm"]
    if rpm is None and d["searched_to_rpm"] is not None:
        print(
            f"divergence: none up to {d['searched_to_rpm']:.0f} rpm, beyond which a flexbeam "
            "acts as a string (outside the model)"
        )
    elif rpm is None:
        print("divergence: none (the stiffness stays positive at every speed)")
    elif rpm == 0.0:
        print("divergence: statically unstable at any speed")
    else:
        print(f"divergence: {rpm:.2f} rpm ({rpm * math.pi / 30:.3f} rad/s)")
    rigid = d["rigid_rpm"]
    print("rigid blade, paper Eq. 15: " + ("none" if rigid is None else f"{rigid:.2f} rpm"))
    if d["neutral"]:
        print(f"neutral directions (no stiffness at any speed): {d['neutral']}")


def _cmd_ground_resonance(args) -> None:
    rotor = _rotor(args)
    cli_ground_resonance.run(args, rotor, _op(args, rotor))


def _cmd_hover(args) -> None:
    rotor = _rotor(args)
    text = open(args.file).read() if args.file else None
    cli_hover.run(args, rotor, text, CliError)


def _cmd_study(args) -> None:
    rotor = _rotor(args)
    cli_study.run(args, rotor, _op(args, rotor), CliError)


def _cmd_paper(args) -> None:
    from .report import write_paper_report

    index = write_paper_report(args.out, modes=args.modes)
    print(f"report written: {index}")


def _warning_line(message, category, filename, lineno, file=None, line=None):
    """Warnings on the command line: one line each, no source location."""
    print(f"rotormodes: warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    with warnings.catch_warnings():
        warnings.showwarning = _warning_line
        return _run(args)


def _run(args) -> int:
    try:
        if args.command == "example":
            from .io import example_text

            print(example_text(args.name), end="")
            return 0
        if args.command == "explore":
            cli_explore.run(args, CliError)
            return 0
        {
            "modes": _cmd_modes,
            "campbell": _cmd_campbell,
            "sweep": _cmd_sweep,
            "divergence": _cmd_divergence,
            "paper": _cmd_paper,
            "ground-resonance": _cmd_ground_resonance,
            "hover": _cmd_hover,
            "sensitivities": _cmd_study,
            "solve-for": _cmd_study,
        }[args.command](args)
    except (_core.InputError, _core.InputTypeError, _core.SolverError, CliError, OSError) as e:
        print(f"rotormodes: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
