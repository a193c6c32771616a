"""Energy by part: which retention element (or the blade) each mode loads,
and which damper dissipates its energy (docs/theory.md §5, "Energy by part").

The shares are computed by the Rust core (``Modes.energy_by_part``); this
module's class holds them and gives them tables and exports.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _core

BLADE_COLUMNS = ("blade (elastic)", "blade (centrifugal)")


@dataclass(frozen=True)
class EnergyByPart:
    """Strain-energy and dissipation shares of each mode (rows, the order of
    ``Modes``) over ``parts`` (columns: the retention's parts in its order,
    then ``"blade (elastic)"`` and ``"blade (centrifugal)"``).

    ``strain``: share of the mode's time-averaged strain energy (each row
    sums to 1; the centrifugal share is negative where in-plane softening
    outweighs the stiffening). ``viscous`` and ``structural``: shares of the
    energy dissipated per cycle by viscous rates and by loss factors
    (together they sum to 1 over a row, or are all 0 where the mode
    dissipates nothing). ``predicted_damping_ratio``: the energy method's
    damping ratio; ``damping_ratio`` the solve's, beside it. Constraint rows
    (infinite stiffnesses, hinges, clamps) store no energy. ``kind`` and
    ``frequency`` (rad/s) name the rows as ``Modes`` does; ``has_dampers``
    says whether any part dissipates.
    """

    parts: list[str]
    kind: list[str]
    frequency: np.ndarray
    damping_ratio: np.ndarray
    strain: np.ndarray
    viscous: np.ndarray = field(repr=False)
    structural: np.ndarray = field(repr=False)
    predicted_damping_ratio: np.ndarray = field(repr=False)
    has_dampers: bool = False

    @property
    def dissipation(self) -> np.ndarray:
        """Share of the dissipation per part (``viscous + structural``)."""
        return self.viscous + self.structural

    def share(self, mode, part: str) -> float:
        """The strain-energy share of ``part`` in ``mode`` (index or name)."""
        i = self.kind.index(mode) if isinstance(mode, str) else int(mode)
        if part not in self.parts:
            raise _core.InputError(
                f"invalid value for `part`: {part!r} (one of {', '.join(self.parts)})"
            )
        return float(self.strain[i, self.parts.index(part)])

    def _columns(self, n_modes):
        return range(len(self.kind) if n_modes is None else min(n_modes, len(self.kind)))

    def table(self, n_modes: int | None = 6) -> str:
        """Strain-energy shares (%) by part, one column per mode (the lowest
        ``n_modes``, all when None), then the dissipation shares and the
        energy method's damping ratio beside the solve's."""
        cols = list(self._columns(n_modes))
        width = max([len(p) for p in self.parts] + [24])
        head = " " * width + "".join(f"{self.kind[i]:>12}" for i in cols)
        lines = ["strain energy (%)", head]
        for j, p in enumerate(self.parts):
            lines.append(
                f"{p:<{width}}" + "".join(f"{100 * self.strain[i, j]:12.2f}" for i in cols)
            )
        dampers = [j for j in range(len(self.parts)) if np.any(self.dissipation[:, j] != 0.0)]
        if not self.has_dampers:
            lines.append("dissipation: no damper in the retention")
        else:
            lines += ["dissipation per cycle (%)", head]
            for j in dampers:
                for name, arr in (("viscous", self.viscous), ("structural", self.structural)):
                    if np.any(arr[:, j] != 0.0):
                        label = f"{self.parts[j]} ({name})"
                        lines.append(
                            f"{label:<{width}}" + "".join(f"{100 * arr[i, j]:12.2f}" for i in cols)
                        )
        rows = (
            ("damping ratio (solve)", self.damping_ratio),
            ("damping ratio (energy)", self.predicted_damping_ratio),
        )
        for label, arr in rows:
            lines.append(f"{label:<{width}}" + "".join(f"{arr[i]:12.3e}" for i in cols))
        return "\n".join(lines) + "\n"

    def to_pandas(self):
        """A long-format DataFrame: mode, kind, part, strain, viscous,
        structural, dissipation (shares, 0 to 1)."""
        import pandas as pd

        rows = [
            (
                i,
                self.kind[i],
                p,
                self.strain[i, j],
                self.viscous[i, j],
                self.structural[i, j],
                self.dissipation[i, j],
            )
            for i in range(len(self.kind))
            for j, p in enumerate(self.parts)
        ]
        cols = ["mode", "kind", "part", "strain", "viscous", "structural", "dissipation"]
        return pd.DataFrame(rows, columns=cols)

    def _repr_html_(self) -> str:
        from ._html import table

        cols = list(self._columns(None))
        header = ["part", *(self.kind[i] for i in cols)]
        rows = [
            [p, *(f"{100 * self.strain[i, j]:.2f} %" for i in cols)]
            for j, p in enumerate(self.parts)
        ]
        rows.append(["damping ratio (solve)", *(f"{self.damping_ratio[i]:.3e}" for i in cols)])
        rows.append(
            ["damping ratio (energy)", *(f"{self.predicted_damping_ratio[i]:.3e}" for i in cols)]
        )
        notes = [] if self.has_dampers else ["no damper in the retention: nothing dissipates"]
        return table("Strain energy by part", header, rows, notes)
