"""Result containers for tracked solves (Campbell diagrams, sweeps).

The Rust core computes and tracks (``Rotor.campbell``, ``Rotor.sweep``);
the arrays it returns are wrapped here and given plots
(:mod:`rotormodes.plot`), HTML tables and exports. Nothing numerical is
done here.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from . import _html
from . import plot as _plot

UNITS = ("rad/s", "Hz", "per_rev")


def _pyplot():
    return _plot.pyplot()


def _axes(ax, damping):
    """The frequency axes and, with ``damping``, the panel below it
    (:func:`rotormodes.plot.axes`)."""
    return _plot.axes(ax, damping)


def _check_units(units: str) -> None:
    _plot.check_units(units)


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


@dataclass(frozen=True)
class Campbell:
    """Frequencies and damping of tracked modes over rotor speed.

    ``frequency``, ``damping_ratio`` and ``real_part`` are arrays
    (rpm x curve): natural frequency ``|λ|`` in rad/s (0 where the curve is
    a real root: a zero root at rest, an overdamped stretch, past a
    divergence), ``-Re λ/|λ|`` and ``Re λ`` (1/s, kept on real roots).
    The curves are the lowest modes at the reference speed ``reference_rpm``
    (the operating speed where one is given, else the highest), including
    modes that are real roots over part of the range. ``kind`` names each
    curve by its name at the reference speed; ``kind_at`` gives the name at
    every speed ("real" on a real root); ``labels`` adds the kinetic-energy
    shares where no family holds 60 %; ``energy_fractions`` (rpm x curve x 3:
    lag, flap, torsion) are those shares at every speed.

    ``reference`` is the index of the reference speed in ``rpm``;
    ``operating_rpm`` the operating speed the plot marks (rpm, None when
    none); ``warnings`` the tracking's notes (a curve whose name changes);
    ``refinements`` the extra solves made where the step was refined at a
    veering.
    """

    rpm: np.ndarray
    frequency: np.ndarray
    damping_ratio: np.ndarray
    real_part: np.ndarray
    kind: list[str]
    kind_at: list[list[str]] = field(repr=False)
    energy_fractions: np.ndarray = field(default=None, repr=False)
    labels: list[str] = field(default=None, repr=False)
    reference: int = 0
    operating_rpm: float | None = None
    warnings: list[str] = field(default_factory=list, repr=False)
    refinements: int = 0
    # (rotor, collective_deg, coning_deg, method) when made by Rotor.campbell:
    # lets `placement` refine crossings by solving.
    _source: tuple | None = field(default=None, repr=False, compare=False)

    def placement(self, per_rev=range(1, 7), rpm_band=None, margin=0.1, refine=True):
        """Frequency placement (docs/theory.md §5): the crossings of each
        curve with the per-rev lines ``n Ω`` (``per_rev``) inside
        ``rpm_band`` (``(lo, hi)`` rpm; default the whole diagram), and the
        stretches where a curve is within ``margin`` of a line,
        ``|ω/(nΩ) − 1| < margin``. Crossings are interpolated between the
        diagram's speeds, then (``refine``, for a diagram made by
        ``Rotor.campbell``) refined by solves to 1e-10. Returns a
        :class:`rotormodes.placement.Placement`; ``plot(placement=...)``
        marks it."""
        from .placement import placement

        return placement(self, per_rev=per_rev, rpm_band=rpm_band, margin=margin, refine=refine)

    @property
    def omega(self) -> np.ndarray:
        """Rotor speeds (rad/s)."""
        return self.rpm * np.pi / 30.0

    @property
    def reference_rpm(self) -> float:
        """The speed (rpm) at which the curves were chosen and named."""
        return float(self.rpm[self.reference])

    @property
    def frequency_hz(self) -> np.ndarray:
        """Natural frequencies (Hz)."""
        return self.frequency / (2 * np.pi)

    @property
    def per_rev(self) -> np.ndarray:
        """Natural frequencies per rev (NaN at 0 rpm, where per rev is undefined)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            om = np.where(self.omega > 0, self.omega, np.nan)
        return self.frequency / om[:, None]

    def to_pandas(self):
        """A long-format DataFrame: rpm, mode, kind, frequency, damping_ratio,
        real_part, kind_at (the name at that speed)."""
        import pandas as pd

        rows = [
            (
                r,
                j,
                self.kind[j],
                self.frequency[i, j],
                self.damping_ratio[i, j],
                self.real_part[i, j],
                self.kind_at[i][j],
            )
            for i, r in enumerate(self.rpm)
            for j in range(len(self.kind))
        ]
        return pd.DataFrame(
            rows,
            columns=[
                "rpm",
                "mode",
                "kind",
                "frequency_rad_s",
                "damping_ratio",
                "real_part",
                "kind_at",
            ],
        )

    def rows(self):
        """Header and rows for a CSV: one row per rpm."""
        header = ["rpm"] + [f"{k} (rad/s)" for k in self.kind] + [f"{k} zeta" for k in self.kind]
        body = [
            [float(r), *map(float, self.frequency[i]), *map(float, self.damping_ratio[i])]
            for i, r in enumerate(self.rpm)
        ]
        return header, body

    def plot(
        self,
        ax=None,
        per_rev=(1, 2, 3, 4, 5, 6),
        title=None,
        units=None,
        operating_rpm=None,
        damping=False,
        placement=None,
        blades=None,
        mark_veerings=True,
    ):
        """A Campbell diagram in the style of the paper's Fig. 10
        (:func:`rotormodes.plot.campbell`).

        ``units``: "rad/s", "Hz" or "per_rev" (per-rev lines become
        horizontal); the default (None) is "per_rev" for a diagram with an
        operating speed, where it separates the low modes, else "rad/s".
        ``per_rev``: the multiples of the rotor speed drawn as lines, each
        labelled inside the axes where no curve covers the label;
        ``blades``: the blade count, whose line is emphasized; ``title``: the
        axes title (default none). The legend (curve labels) stands outside
        the axes, and the operating speed (``operating_rpm``, default the
        rotor's operating speed) is marked. ``mark_veerings``: diamonds
        where two curves exchange names (a veering). ``damping=True`` adds
        a second panel below with the damping ratios and its own legend;
        ``damping="real_part"`` shows the real parts ``Re λ`` (1/s) there
        instead, continuous through real-root stretches. With ``damping``,
        ``ax`` may be a pair of axes. ``placement``: a result of
        :meth:`placement` (or ``True`` for ``self.placement()``) marks its
        crossings (circles), its stretches within the margin (a wide pale
        band along the curve) and its rpm band (shaded). Returns the
        frequency axes (the damping panel is ``ax.figure.axes[1]``).
        """
        return _plot.campbell(
            self,
            ax=ax,
            per_rev=per_rev,
            title=title,
            units=units,
            operating_rpm=operating_rpm,
            damping=damping,
            placement=placement,
            blades=blades,
            mark_veerings=mark_veerings,
        )

    def _mark_placement(self, ax, placement, units, lines) -> None:
        """Markers of a placement result on the frequency axes."""
        _plot._mark_placement(self, ax, placement, units, lines)

    def _repr_html_(self) -> str:
        """The Campbell data as an HTML table (:func:`rotormodes._html.campbell`)."""
        return _html.campbell(self)


@dataclass(frozen=True)
class Sweep:
    """Tracked modes over one parameter (arrays value x mode) or a grid of
    two (``values2`` x ``values`` x mode, the first parameter fastest).
    The curves are the lowest modes at the first value, named there
    (``kind``); ``kind_at`` gives every point's names.

    ``parameter`` / ``values`` and ``parameter2`` / ``values2`` (None for
    one parameter) are the swept names and values (in the parameter's SI
    unit, deg for ``_deg``, rpm for ``rpm``); ``frequency`` (rad/s),
    ``damping_ratio`` and ``real_part`` (``Re λ``, 1/s) the tracked curves;
    ``rpm_base`` the rotor speed (rpm) where ``rpm`` is not swept;
    ``energy_fractions`` (point x curve x 3: lag, flap, torsion) and
    ``labels`` as in :class:`Campbell`; ``reference`` the index of the value
    the curves are chosen at; ``warnings`` the tracking's notes;
    ``refinements`` the extra solves made at veerings."""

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
    energy_fractions: np.ndarray = field(default=None, repr=False)
    labels: list[str] = field(default=None, repr=False)
    reference: int = 0
    warnings: list[str] = field(default_factory=list, repr=False)
    refinements: int = 0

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

    def rows(self):
        """Header and rows for a CSV (one-parameter sweeps): one row per value,
        frequencies then damping ratios."""
        header = [self.parameter] + [f"{k} (rad/s)" for k in self.kind]
        header += [f"{k} zeta" for k in self.kind]
        freq = self.frequency if self.frequency.ndim == 2 else self.frequency[0]
        zeta = self.damping_ratio if self.damping_ratio.ndim == 2 else self.damping_ratio[0]
        body = [
            [float(v), *map(float, freq[i]), *map(float, zeta[i])]
            for i, v in enumerate(self.values)
        ]
        return header, body

    def plot(self, ax=None, quantity="frequency", damping=None, log=None):
        """Each tracked mode's frequency (rad/s; or ``quantity="damping_ratio"``)
        against the (first) parameter (:func:`rotormodes.plot.sweep`), on
        ``ax`` (a new figure when None). ``damping`` adds a damping-ratio
        panel below with its own legend (default: with a new figure of
        frequencies; ``ax`` is then a pair of axes if given); ``log``: a log
        axis for the parameter (default: when the values are log-spaced over
        more than a decade). Returns the (upper) axes."""
        return _plot.sweep(self, ax=ax, quantity=quantity, damping=damping, log=log)

    def _repr_html_(self) -> str:
        """The sweep as an HTML table (:func:`rotormodes._html.sweep`)."""
        return _html.sweep(self)
