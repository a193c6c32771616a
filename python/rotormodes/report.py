"""The paper report written by ``rotormodes paper``."""

from __future__ import annotations

import csv
import pathlib

from . import paper

RPM = 286.0


def _write_csv(path: pathlib.Path, header, rows) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_paper_report(out, modes=(4, 4, 2)) -> pathlib.Path:
    """Writes the report into directory ``out``; returns the index page."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    lines = ["# rotormodes: the paper's cases", ""]
    for name in paper.CASES:
        m = paper.case(name, modes=modes).modes(rpm=RPM)
        rows = [
            (i + 1, k, f"{w:.6f}", f"{w / m.omega:.6f}", f"{z:.6e}")
            for i, (k, w, z) in enumerate(zip(m.kind, m.frequency, m.damping_ratio, strict=True))
        ]
        fname = f"case_{name}_modes_{int(RPM)}rpm.csv"
        _write_csv(
            out / fname, ["mode", "kind", "frequency_rad_s", "per_rev", "damping_ratio"], rows
        )
        lines += [
            f"## Case {name} at {RPM:g} rpm",
            "",
            "```",
            m.table().rstrip(),
            "```",
            f"CSV: [{fname}]({fname})",
            "",
        ]
    index = out / "index.md"
    index.write_text("\n".join(lines) + "\n")
    return index
