"""Design sensitivities (docs/theory.md §8): the Rust core differentiates
(``Rotor.sensitivities``, ``Rotor.hover_sensitivities``: a
:class:`Sensitivities`) and solves for targets (``Rotor.solve_for``: a
:class:`Solved`), both typed in Rust; this module writes the
sensitivities' text table and long table."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _core
from ._core import Sensitivities as Sensitivities  # typed in Rust
from ._core import Solved as Solved  # typed in Rust


class Normalized(NamedTuple):
    """Normalized sensitivities (modes x parameters)."""

    frequency: np.ndarray
    """``(p/ω) dω/dp``: percent change of the natural frequency per percent
    change of the parameter."""
    damping_ratio: np.ndarray
    """``(p/100) dζ/dp``: change of the damping ratio (absolute, e.g. 0.01 is
    one point of critical damping) per percent change of the parameter."""


def table(s, n_modes: int | None = None, all_modes: bool = False) -> str:
    """``Sensitivities.table``: a printable table, one row per mode and
    parameter: ``dω/dp``, ``dζ/dp`` and the normalized ``%ω per %p``,
    ``Δζ per %p``. The lowest
    ``n_modes`` modes; when None, the converged ones (``converged``: within
    the basis's reach, a line says how many are left out), every mode with
    ``all_modes=True``. Columns are as wide as the longest name."""
    n = len(s.kind)
    if all_modes:
        count = n
    elif n_modes is not None:
        if isinstance(n_modes, bool) or not isinstance(n_modes, (int, np.integer)):
            raise _core.InputTypeError(f"`n_modes`: expected an integer, got {n_modes!r}")
        if n_modes < 1:
            raise _core.InputError(f"invalid value for `n_modes`: {n_modes} (at least 1)")
        count = min(int(n_modes), n)
    else:
        conv = np.ones(n, bool) if s.converged is None else np.asarray(s.converged)
        count = n if conv.all() else int(np.argmin(conv))
    wk = max([10, *(len(k) for k in s.kind[:count])])
    wp = max([9, *(len(p) for p in s.parameters)])
    head = (
        f" #  {'mode':<{wk}} {'parameter':<{wp}} {'dω/dp':>14} {'dζ/dp':>14} "
        f"{'%ω per %p':>12} {'Δζ per %p':>12}"
    )
    lines = [head]
    for i in range(count):
        for j, p in enumerate(s.parameters):
            why = s.reasons[i][j]
            if why is not None and not s.valid[i, j]:
                row = f"  masked: {why}"
            else:
                row = (
                    f"{s.d_frequency[i, j]:14.6e} {s.d_damping_ratio[i, j]:14.6e} "
                    f"{s.normalized_frequency[i, j]:12.6f} "
                    f"{s.normalized_damping_ratio[i, j]:12.3e}"
                )
            lines.append(f"{i + 1:2}  {s.kind[i]:<{wk}} {p:<{wp}} {row}")
    if n_modes is None and not all_modes and count < n:
        lines.append(
            f"{n - count} mode(s) above the basis's highest retained frequency "
            "(not converged) not shown (all_modes=True or --all shows them)"
        )
    return "\n".join(lines) + "\n"


def to_pandas(s):
    """``Sensitivities.to_pandas``: a long-format DataFrame, one row per
    mode and parameter."""
    import pandas as pd

    rows = [
        (
            i,
            k,
            p,
            s.values[j],
            s.d_eigenvalue[i, j],
            s.d_frequency[i, j],
            s.d_damping_ratio[i, j],
            s.normalized_frequency[i, j],
            s.normalized_damping_ratio[i, j],
            bool(s.valid[i, j]),
            s.reasons[i][j],
        )
        for i, k in enumerate(s.kind)
        for j, p in enumerate(s.parameters)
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
