"""The results of tracked solves: :class:`Campbell` (``Rotor.campbell``) and
:class:`Sweep` (``Rotor.sweep``), typed results of the Rust core holding
numpy arrays; their plots are in :mod:`rotormodes.plot`, their HTML tables
in ``rotormodes._html``. Here: the note that collects a diagram's name
changes and the warnings helper of the package's Python results.
"""

from __future__ import annotations

import warnings

from . import plot as _plot
from ._core import Campbell, Sweep

__all__ = ["Campbell", "Sweep"]

UNITS = _plot.UNITS


def _warn(messages) -> None:
    from ._keywords import stacklevel

    for m in messages:
        warnings.warn(m, stacklevel=stacklevel())


def collected(messages, along="diagram") -> str:
    """The name-change notes of a tracked diagram as one message (the
    first line a count, then one note a line)."""
    n = len(messages)
    head = f"{n} curve{'s' if n != 1 else ''} change name along the {along}"
    head += " (each keeps its name at the reference speed):"
    return "\n  ".join([head, *messages])
