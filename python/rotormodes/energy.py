"""Energy by part: which retention element (or the blade) each mode loads,
and which damper dissipates its energy (docs/theory.md §5, "Energy by part").

The shares are computed by the Rust core and returned typed
(``Modes.energy_by_part``, an :class:`EnergyByPart`); this module writes
their text table and long table.
"""

from __future__ import annotations

import numpy as np

from ._core import EnergyByPart as EnergyByPart  # typed in Rust (Modes.energy_by_part)

BLADE_COLUMNS = ("blade (elastic)", "blade (centrifugal)")


def _columns(e, n_modes):
    return range(len(e.kind) if n_modes is None else min(n_modes, len(e.kind)))


def table(e, n_modes: int | None = 6) -> str:
    """Strain-energy shares (%) by part, one column per mode (the lowest
    ``n_modes``, all when None), then the dissipation shares and the
    energy method's damping ratio beside the solve's."""
    cols = list(_columns(e, n_modes))
    width = max([len(p) for p in e.parts] + [24])
    head = " " * width + "".join(f"{e.kind[i]:>12}" for i in cols)
    lines = ["strain energy (%)", head]
    for j, p in enumerate(e.parts):
        lines.append(f"{p:<{width}}" + "".join(f"{100 * e.strain[i, j]:12.2f}" for i in cols))
    dampers = [j for j in range(len(e.parts)) if np.any(e.dissipation[:, j] != 0.0)]
    if not e.has_dampers:
        lines.append("dissipation: no damper in the retention")
    else:
        lines += ["dissipation per cycle (%)", head]
        for j in dampers:
            for name, arr in (("viscous", e.viscous), ("structural", e.structural)):
                if np.any(arr[:, j] != 0.0):
                    label = f"{e.parts[j]} ({name})"
                    lines.append(
                        f"{label:<{width}}" + "".join(f"{100 * arr[i, j]:12.2f}" for i in cols)
                    )
    rows = (
        ("damping ratio (solve)", e.damping_ratio),
        ("damping ratio (energy)", e.predicted_damping_ratio),
    )
    for label, arr in rows:
        lines.append(f"{label:<{width}}" + "".join(f"{arr[i]:12.3e}" for i in cols))
    return "\n".join(lines) + "\n"


def to_pandas(e):
    """A long-format DataFrame: mode, kind, part, strain, viscous,
    structural, dissipation (shares, 0 to 1)."""
    import pandas as pd

    rows = [
        (
            i,
            e.kind[i],
            p,
            e.strain[i, j],
            e.viscous[i, j],
            e.structural[i, j],
            e.dissipation[i, j],
        )
        for i in range(len(e.kind))
        for j, p in enumerate(e.parts)
    ]
    cols = ["mode", "kind", "part", "strain", "viscous", "structural", "dissipation"]
    return pd.DataFrame(rows, columns=cols)
