"""Result containers for tracked solves (Campbell diagrams, sweeps).

They hold the arrays the Rust core computed and add plotting and export;
nothing numerical is done here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _pyplot():
    try:
        import matplotlib

        if matplotlib.get_backend().lower() not in (
            "agg",
            "module://matplotlib_inline.backend_inline",
        ):
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the install
        raise ImportError("plotting needs matplotlib: pip install 'rotormodes[plot]'") from e
    return plt


@dataclass(frozen=True)
class Campbell:
    """Frequencies and damping of tracked modes over rotor speed.

    ``frequency``, ``damping_ratio`` and ``real_part`` are arrays
    (rpm x mode): natural frequency ``|λ|`` in rad/s (0 where the mode has
    become a real root, e.g. past a divergence), ``-Re λ/|λ|`` and ``Re λ``
    (1/s). ``kind`` names each curve (its name at the first speed);
    ``kind_at`` gives the name at every speed.
    """

    rpm: np.ndarray
    frequency: np.ndarray
    damping_ratio: np.ndarray
    real_part: np.ndarray
    kind: list[str]
    kind_at: list[list[str]] = field(repr=False)

    @property
    def omega(self) -> np.ndarray:
        """Rotor speeds (rad/s)."""
        return self.rpm * np.pi / 30.0

    @property
    def frequency_hz(self) -> np.ndarray:
        """Natural frequencies (Hz)."""
        return self.frequency / (2 * np.pi)

    def to_pandas(self):
        """A long-format DataFrame: rpm, mode, kind, frequency, damping_ratio."""
        import pandas as pd

        rows = [
            (r, j, self.kind[j], self.frequency[i, j], self.damping_ratio[i, j])
            for i, r in enumerate(self.rpm)
            for j in range(len(self.kind))
        ]
        return pd.DataFrame(
            rows, columns=["rpm", "mode", "kind", "frequency_rad_s", "damping_ratio"]
        )

    def rows(self):
        """Header and rows for a CSV: one row per rpm."""
        header = ["rpm"] + [f"{k} (rad/s)" for k in self.kind] + [f"{k} zeta" for k in self.kind]
        body = [
            [float(r), *map(float, self.frequency[i]), *map(float, self.damping_ratio[i])]
            for i, r in enumerate(self.rpm)
        ]
        return header, body

    def plot(self, ax=None, per_rev=(1, 2, 3, 4, 5, 6), title=None):
        """A Campbell diagram in the style of the paper's Fig. 10: tracked
        curves labelled with their mode names, and per-rev lines."""
        plt = _pyplot()
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        for j, name in enumerate(self.kind):
            ax.plot(self.rpm, self.frequency[:, j], lw=1.8, label=name)
        top = float(np.nanmax(self.frequency)) * 1.05 if self.frequency.size else 1.0
        for n in per_rev:
            line = n * self.omega
            ax.plot(self.rpm, line, color="0.6", lw=0.8, ls="--")
            k = np.searchsorted(line, top)
            if 0 < k < len(self.rpm):
                ax.annotate(f"{n}/rev", (self.rpm[k - 1], line[k - 1]), fontsize=7, color="0.4")
            elif k >= len(self.rpm) and len(self.rpm):
                ax.annotate(f"{n}/rev", (self.rpm[-1], line[-1]), fontsize=7, color="0.4")
        ax.set_ylim(0, top)
        ax.set_xlim(self.rpm.min(), self.rpm.max())
        ax.set_xlabel("rotor speed (rpm)")
        ax.set_ylabel("natural frequency (rad/s)")
        if title:
            ax.set_title(title)
        ax.legend(fontsize=8, ncol=2)
        ax.grid(alpha=0.3)
        return ax


@dataclass(frozen=True)
class Sweep:
    """Tracked modes over one parameter (arrays value x mode) or a grid of
    two (``values2`` x ``values`` x mode, the first parameter fastest)."""

    parameter: str
    values: np.ndarray
    frequency: np.ndarray
    damping_ratio: np.ndarray
    real_part: np.ndarray
    kind: list[str]
    kind_at: list[list[str]] = field(repr=False)
    parameter2: str | None = None
    values2: np.ndarray | None = None
    rpm_base: float = 0.0

    def __post_init__(self):
        if self.values2 is not None:
            shape = (len(self.values2), len(self.values), -1)
            for name in ("frequency", "damping_ratio", "real_part"):
                object.__setattr__(self, name, getattr(self, name).reshape(shape))

    def to_pandas(self):
        """A long-format DataFrame: parameter value(s), mode, kind, frequency, damping."""
        import pandas as pd

        rows = []
        if self.values2 is None:
            for i, v in enumerate(self.values):
                for j, k in enumerate(self.kind):
                    rows.append((v, j, k, self.frequency[i, j], self.damping_ratio[i, j]))
            cols = [self.parameter, "mode", "kind", "frequency_rad_s", "damping_ratio"]
        else:
            for i2, v2 in enumerate(self.values2):
                for i, v in enumerate(self.values):
                    for j, k in enumerate(self.kind):
                        f, z = self.frequency[i2, i, j], self.damping_ratio[i2, i, j]
                        rows.append((v, v2, j, k, f, z))
            cols = [
                self.parameter,
                self.parameter2,
                "mode",
                "kind",
                "frequency_rad_s",
                "damping_ratio",
            ]
        return pd.DataFrame(rows, columns=cols)

    def plot(self, ax=None, quantity="frequency"):
        """Each tracked mode's frequency (or ``quantity="damping_ratio"``)
        against the (first) parameter."""
        plt = _pyplot()
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        data = getattr(self, quantity)
        if data.ndim == 3:
            data = data[0]
        for j, name in enumerate(self.kind):
            ax.plot(self.values, data[:, j], lw=1.8, label=name)
        ax.set_xlabel(self.parameter)
        ax.set_ylabel("natural frequency (rad/s)" if quantity == "frequency" else "damping ratio")
        ax.legend(fontsize=8, ncol=2)
        ax.grid(alpha=0.3)
        return ax
