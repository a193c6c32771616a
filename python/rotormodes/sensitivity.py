"""Design sensitivities (docs/theory.md §8): the Rust core differentiates
(``Rotor.sensitivities``, ``Rotor.hover_sensitivities``) and solves for
targets (``Rotor.solve_for``, a :class:`Solved` typed in Rust); the
:class:`Sensitivities` here hold its arrays and give them tables and exports."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import _core
from ._core import Solved as Solved  # rotormodes.Solved: typed in Rust
from ._html import fmt as _fmt
from ._html import table as _html_table


class Normalized(NamedTuple):
    """Normalized sensitivities (modes x parameters)."""

    frequency: np.ndarray
    """``(p/ω) dω/dp``: percent change of the natural frequency per percent
    change of the parameter."""
    damping_ratio: np.ndarray
    """``(p/100) dζ/dp``: change of the damping ratio (absolute, e.g. 0.01 is
    one point of critical damping) per percent change of the parameter."""


@dataclass(frozen=True)
class Sensitivities:
    """First derivatives of every mode at one operating point with respect
    to named parameters, from one solve (analytic, docs/theory.md §8).

    Arrays are modes x parameters, the modes in the order of
    ``Rotor.modes`` at the same operating point. ``d_eigenvalue`` is
    ``dλ/dp`` (complex, rad/s per unit of the parameter), ``d_frequency``
    ``dω/dp`` of the natural frequency ``ω = |λ|`` (rad/s per unit),
    ``d_damping_ratio`` ``dζ/dp`` of ``ζ = -Re λ/|λ|`` (per unit). Units of
    a parameter are SI, rpm for ``rpm`` and degrees where the name says
    ``_deg``. Entries where the derivative is not defined (a repeated
    eigenvalue, a mode at its exceptional point, the rate of a rigid
    element) are NaN with ``valid`` False and ``reasons`` saying why.

    Also: ``values`` (each parameter's value, in its unit), ``kind`` (the
    modes' names), ``eigenvalues`` (``λ``, rad/s), ``warnings`` (the masked
    entries and other notes), ``residual`` (the largest normwise backward
    error of the right and left eigenvectors), the operating point ``rpm``,
    ``collective_deg``, ``coning_deg``, ``normalized_frequency``,
    ``normalized_damping_ratio`` (as :meth:`normalized` returns them), and
    ``converged`` (each mode within the basis's reach, as
    ``Modes.converged``; :meth:`table` shows those by default).
    """

    parameters: list[str]
    values: np.ndarray
    kind: list[str]
    eigenvalues: np.ndarray
    d_eigenvalue: np.ndarray
    d_frequency: np.ndarray
    d_damping_ratio: np.ndarray
    valid: np.ndarray
    reasons: list[list[str | None]] = field(repr=False)
    warnings: list[str] = field(default_factory=list, repr=False)
    residual: float = 0.0
    rpm: float = 0.0
    collective_deg: float = 0.0
    coning_deg: float = 0.0
    normalized_frequency: np.ndarray = field(default=None, repr=False)
    normalized_damping_ratio: np.ndarray = field(default=None, repr=False)
    converged: np.ndarray = field(default=None, repr=False)
    _table: str = field(default="", repr=False)

    def normalized(self) -> Normalized:
        """``(p/ω) dω/dp`` (percent of frequency per percent of the
        parameter) and ``(p/100) dζ/dp`` (change of the damping ratio per
        percent of the parameter); 0 for a parameter whose value is 0."""
        return Normalized(self.normalized_frequency, self.normalized_damping_ratio)

    def table(self, n_modes: int | None = None, all_modes: bool = False) -> str:
        """A printable table, one row per mode and parameter: ``dω/dp``,
        ``dζ/dp`` and the normalized ``%ω per %p``, ``Δζ per %p``. The lowest
        ``n_modes`` modes; when None, the converged ones (``converged``: within
        the basis's reach, a line says how many are left out), every mode with
        ``all_modes=True``. Columns are as wide as the longest name."""
        n = len(self.kind)
        if all_modes:
            count = n
        elif n_modes is not None:
            if isinstance(n_modes, bool) or not isinstance(n_modes, (int, np.integer)):
                raise _core.InputTypeError(f"`n_modes`: expected an integer, got {n_modes!r}")
            if n_modes < 1:
                raise _core.InputError(f"invalid value for `n_modes`: {n_modes} (at least 1)")
            count = min(int(n_modes), n)
        else:
            conv = np.ones(n, bool) if self.converged is None else np.asarray(self.converged)
            count = n if conv.all() else int(np.argmin(conv))
        wk = max([10, *(len(k) for k in self.kind[:count])])
        wp = max([9, *(len(p) for p in self.parameters)])
        head = (
            f" #  {'mode':<{wk}} {'parameter':<{wp}} {'dω/dp':>14} {'dζ/dp':>14} "
            f"{'%ω per %p':>12} {'Δζ per %p':>12}"
        )
        lines = [head]
        for i in range(count):
            for j, p in enumerate(self.parameters):
                why = self.reasons[i][j]
                if why is not None and not self.valid[i, j]:
                    row = f"  masked: {why}"
                else:
                    row = (
                        f"{self.d_frequency[i, j]:14.6e} {self.d_damping_ratio[i, j]:14.6e} "
                        f"{self.normalized_frequency[i, j]:12.6f} "
                        f"{self.normalized_damping_ratio[i, j]:12.3e}"
                    )
                lines.append(f"{i + 1:2}  {self.kind[i]:<{wk}} {p:<{wp}} {row}")
        if n_modes is None and not all_modes and count < n:
            lines.append(
                f"{n - count} mode(s) above the basis's highest retained frequency "
                "(not converged) not shown (all_modes=True or --all shows them)"
            )
        return "\n".join(lines) + "\n"

    def to_pandas(self):
        """A long-format DataFrame: one row per mode and parameter."""
        import pandas as pd

        rows = [
            (
                i,
                k,
                p,
                self.values[j],
                self.d_eigenvalue[i, j],
                self.d_frequency[i, j],
                self.d_damping_ratio[i, j],
                self.normalized_frequency[i, j],
                self.normalized_damping_ratio[i, j],
                bool(self.valid[i, j]),
                self.reasons[i][j],
            )
            for i, k in enumerate(self.kind)
            for j, p in enumerate(self.parameters)
        ]
        cols = [
            "mode",
            "kind",
            "parameter",
            "value",
            "d_eigenvalue",
            "d_frequency",
            "d_damping_ratio",
            "normalized_frequency",
            "normalized_damping_ratio",
            "valid",
            "reason",
        ]
        return pd.DataFrame(rows, columns=cols)

    def _repr_html_(self) -> str:
        """Normalized sensitivities as HTML: per mode, ``%ω per %p`` and
        ``Δζ per %p`` of each parameter ("—" where masked)."""
        header = ["#", "mode"]
        for p in self.parameters:
            header += [f"{p}: %ω/%p", f"{p}: Δζ/%p"]
        rows = []
        for i, k in enumerate(self.kind):
            row = [i + 1, k]
            for j in range(len(self.parameters)):
                row += [
                    _fmt(self.normalized_frequency[i, j], ".4f"),
                    _fmt(self.normalized_damping_ratio[i, j], ".2e"),
                ]
            rows.append(row)
        caption = f"Sensitivities at {self.rpm:g} rpm"
        return _html_table(caption, header, rows, self.warnings)


def _pair(field, value):
    """``(lo, hi)`` from a pair of numbers, or an ``InputTypeError`` naming ``field``."""
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise _core.InputTypeError(f"`{field}`: expected a (lo, hi) pair, got {value!r}") from None
    if isinstance(value, str) or not all(_is_number(x) for x in (lo, hi)):
        raise _core.InputTypeError(f"`{field}`: expected a (lo, hi) pair of numbers, got {value!r}")
    return (float(lo), float(hi))


def _is_number(x):
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool)
