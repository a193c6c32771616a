"""The ``rotormodes`` command line."""

from __future__ import annotations

import argparse
import sys

from . import paper


def _modes_arg(text: str) -> tuple[int, int, int]:
    parts = [int(p) for p in text.replace(" ", "").split(",")]
    if len(parts) != 3:
        raise argparse.ArgumentTypeError("expected LAG,FLAP,TORSION, e.g. 4,4,2")
    return tuple(parts)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="rotormodes",
        description="In-vacuo modes of rotor blades on their root retention systems.",
    )
    sub = p.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("paper", help="rerun the paper's studies and write a report")
    rep.add_argument("--out", required=True, help="directory for the report (created)")
    rep.add_argument(
        "--modes",
        type=_modes_arg,
        default=(4, 4, 2),
        help="cantilever modes per family LAG,FLAP,TORSION (default 4,4,2)",
    )
    m = sub.add_parser("modes", help="modes of a paper case at one rotor speed")
    m.add_argument("--case", choices=paper.CASES, default="I", help="paper case (default I)")
    m.add_argument("--rpm", type=float, default=286.0, help="rotor speed, rpm (default 286)")
    m.add_argument(
        "--modes",
        type=_modes_arg,
        default=(4, 4, 2),
        help="cantilever modes per family LAG,FLAP,TORSION (default 4,4,2)",
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from . import _core

    try:
        if args.command == "paper":
            from .report import write_paper_report

            index = write_paper_report(args.out, modes=args.modes)
            print(f"report written: {index}")
        elif args.command == "modes":
            rotor = paper.case(args.case, modes=args.modes)
            print(rotor.modes(rpm=args.rpm).table(), end="")
    except (_core.InputError, _core.InputTypeError, _core.SolverError) as e:
        print(f"rotormodes: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
