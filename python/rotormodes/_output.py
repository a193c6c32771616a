"""What the package writes besides numbers: CSV files, table cells and
progress bars.

One CSV writer (``rotormodes campbell/sweep --csv`` and the paper report),
one fixed-point cell format (the command line's tables) and one progress bar
(the report and :func:`rotormodes.distributed.sweep`).
"""

from __future__ import annotations

import csv
import sys

from tqdm import tqdm


def write_csv(path, header, rows) -> None:
    """Writes ``header`` and then ``rows`` (iterables of cells) to the CSV
    file ``path``; ``None`` cells are written empty."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def fixed(x: float, digits: int) -> str:
    """``x`` with ``digits`` decimals, never a negative zero."""
    t = f"{x:.{digits}f}"
    return t[1:] if t.startswith("-") and not t.strip("-0.") else t


class Progress:
    """A progress bar on stderr showing done/total, rate and time left;
    silent when ``show`` is false or stderr is not a terminal."""

    def __init__(self, total: int, desc: str, unit: str, show: bool = True):
        self._bar = tqdm(
            total=total,
            desc=desc,
            unit=unit,
            file=sys.stderr,
            disable=not (show and sys.stderr.isatty()),
            dynamic_ncols=True,
        )

    def step(self, note: str | None = None) -> None:
        """Counts one unit done; ``note`` names what was just done."""
        if note is not None:
            self._bar.set_postfix_str(note, refresh=False)
        self._bar.update(1)

    def close(self) -> None:
        """Ends the bar (it stays on the terminal with the elapsed time)."""
        self._bar.close()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
