"""Result containers for tracked solves (Campbell diagrams, sweeps) and the
plotting methods of the core result types.

The Rust core computes and tracks; the arrays it returns are wrapped here
and given plots and exports. Nothing numerical is done here.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from . import _core

UNITS = ("rad/s", "Hz", "per_rev")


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


def _axes(ax, damping):
    """The frequency axes and, with ``damping``, the panel below it: new
    ones, or those given (a pair when ``damping``)."""
    if ax is None:
        plt = _pyplot()
        if damping:
            _, (ax, axd) = plt.subplots(
                2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]}
            )
            return ax, axd
        _, ax = plt.subplots(figsize=(8, 5))
        return ax, None
    return (ax[0], ax[1]) if damping else (ax, None)


def _check_units(units: str) -> None:
    if units not in UNITS:
        raise _core.InputError(
            f"invalid value for `units`: {units!r} (one of {', '.join(map(repr, UNITS))})"
        )


def _warn(messages) -> None:
    from ._keywords import stacklevel

    for m in messages:
        warnings.warn(m, stacklevel=stacklevel())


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
        units="rad/s",
        operating_rpm=None,
        damping=False,
        placement=None,
    ):
        """A Campbell diagram in the style of the paper's Fig. 10.

        ``units``: "rad/s", "Hz" or "per_rev" (per-rev lines become
        horizontal); ``per_rev``: the multiples of the rotor speed drawn as
        lines; ``title``: the axes title (default none). Per-rev lines are
        labelled inside the axes, the legend (curve labels) stands outside
        them, and the operating speed
        (``operating_rpm``, default the rotor's operating speed) is marked.
        ``damping=True`` adds a second panel below with the damping ratios;
        ``damping="real_part"`` shows the real parts ``Re λ`` (1/s) there
        instead, continuous through real-root stretches. With ``damping``,
        ``ax`` may be a pair of axes. ``placement``: a result of
        :meth:`placement` (or ``True`` for ``self.placement()``) marks its
        crossings (circles), its stretches within the margin (a wide pale
        band along the curve) and its rpm band (shaded). Returns the
        frequency axes (the damping panel is ``ax.figure.axes[1]``).
        """
        _check_units(units)
        if damping not in (False, True, "ratio", "real_part"):
            raise _core.InputError(
                f"invalid value for `damping`: {damping!r} (False, True, 'ratio' or 'real_part')"
            )
        ax, axd = _axes(ax, damping)
        scale = {"rad/s": self.frequency, "Hz": self.frequency_hz, "per_rev": self.per_rev}
        data = scale[units]
        labels = self.labels or self.kind
        lines = []
        for j, name in enumerate(labels):
            (line,) = ax.plot(self.rpm, data[:, j], lw=1.8, label=name)
            lines.append(line)
        finite = data[np.isfinite(data)]
        top = float(finite.max()) * 1.08 if finite.size else 1.0
        if units == "per_rev":
            # per rev grows without bound towards rest: show the harmonics
            top = (max(per_rev) + 1.0) if per_rev else min(top, 10.0)
        lo, hi = float(np.min(self.rpm)), float(np.max(self.rpm))
        for n in per_rev:
            if units == "per_rev":
                xs, ys = np.array([lo, hi]), np.array([n, n], dtype=float)
            else:
                xs = np.linspace(lo, hi, 200)
                ys = n * xs * np.pi / 30.0 / (2 * np.pi if units == "Hz" else 1.0)
            ax.plot(xs, ys, color="0.6", lw=0.8, ls="--", zorder=0)
            inside = np.nonzero(ys <= top)[0]
            if inside.size == 0 or (units != "per_rev" and ys[inside[-1]] <= 0):
                continue
            k = inside[-1]
            ax.annotate(
                f"{n}/rev",
                (xs[k], ys[k]),
                xytext=(-3, 2),
                textcoords="offset points",
                ha="right",
                va="bottom",
                fontsize=7,
                color="0.35",
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
            )
        op = self.operating_rpm if operating_rpm is None else operating_rpm
        if op is not None and lo <= op <= hi:
            for a in (ax, axd):
                if a is not None:
                    a.axvline(op, color="k", lw=0.9, ls=":", zorder=0)
            ax.annotate(
                f"operating {op:g} rpm",
                (op, top),
                xytext=(3, -3),
                textcoords="offset points",
                ha="left",
                va="top",
                fontsize=7,
            )
        if placement is True:
            placement = self.placement()
        if placement is not None:
            self._mark_placement(ax, placement, units, lines)
        ax.set_ylim(0, top)
        ax.set_xlim(lo, hi)
        ylabel = {
            "rad/s": "natural frequency (rad/s)",
            "Hz": "natural frequency (Hz)",
            "per_rev": "natural frequency (per rev)",
        }[units]
        ax.set_ylabel(ylabel)
        if title:
            ax.set_title(title)
        ax.legend(
            handles=lines, fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0
        )
        ax.grid(alpha=0.3)
        if axd is not None:
            if damping == "real_part":
                values, dlabel = self.real_part, "real part Re λ (1/s)"
            else:
                real = self.frequency == 0
                values, dlabel = np.where(real, np.nan, self.damping_ratio), "damping ratio"
            for j, line in enumerate(lines):
                axd.plot(self.rpm, values[:, j], lw=1.5, color=line.get_color())
            axd.axhline(0.0, color="k", lw=0.6)
            axd.set_ylabel(dlabel)
            axd.set_xlabel("rotor speed (rpm)")
            axd.grid(alpha=0.3)
        else:
            ax.set_xlabel("rotor speed (rpm)")
        return ax

    def _mark_placement(self, ax, placement, units, lines) -> None:
        """Markers of a placement result on the frequency axes."""

        def scaled(rpm, w):
            om = np.asarray(rpm, dtype=float) * np.pi / 30.0
            w = np.asarray(w, dtype=float)
            if units == "Hz":
                return w / (2 * np.pi)
            if units == "per_rev":
                with np.errstate(divide="ignore", invalid="ignore"):
                    return np.where(om > 0, w / om, np.nan)
            return w

        blo, bhi = placement.rpm_band
        ax.axvspan(blo, bhi, color="tab:orange", alpha=0.06, zorder=0, gid="placement-band")
        order = np.argsort(self.rpm)
        rpm = self.rpm[order]
        for m in placement.near:
            xs = np.concatenate(([m.rpm_lo], rpm[(rpm > m.rpm_lo) & (rpm < m.rpm_hi)], [m.rpm_hi]))
            ws = np.interp(xs, rpm, self.frequency[order, m.curve])
            ax.plot(
                xs,
                scaled(xs, ws),
                lw=7,
                alpha=0.25,
                solid_capstyle="butt",
                color=lines[m.curve].get_color(),
                zorder=1,
                gid="placement-near",
            )
        if placement.crossings:
            xs = np.array([c.rpm for c in placement.crossings])
            ws = np.array([c.frequency for c in placement.crossings])
            ax.plot(
                xs,
                scaled(xs, ws),
                ls="none",
                marker="o",
                ms=7,
                mfc="none",
                mec="tab:red",
                mew=1.5,
                zorder=4,
                gid="placement-crossings",
            )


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

    def plot(self, ax=None, quantity="frequency"):
        """Each tracked mode's frequency (rad/s; or ``quantity="damping_ratio"``)
        against the (first) parameter, on ``ax`` (a new figure when None).
        Returns the axes."""
        plt = _pyplot()
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        data = getattr(self, quantity)
        if data.ndim == 3:
            data = data[0]
        for j, name in enumerate(self.labels or self.kind):
            ax.plot(self.values, data[:, j], lw=1.8, label=name)
        ax.set_xlabel(self.parameter)
        ax.set_ylabel("natural frequency (rad/s)" if quantity == "frequency" else "damping ratio")
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
        ax.grid(alpha=0.3)
        return ax


def _campbell(
    self,
    rpm,
    n_modes=8,
    collective_deg=None,
    coning_deg=None,
    method="lagrange",
    threads=None,
    operating_rpm=None,
) -> Campbell:
    """Campbell diagram: ``n_modes`` modes tracked over ``rpm`` (array) by
    mass-weighted MAC, the step refined locally at veerings. The curves are
    the lowest modes at ``operating_rpm`` (default: the rotor's operating
    speed when it has one, else the highest speed), kept over the whole
    range even where they are real roots (frequency 0: a rigid mode at rest,
    an overdamped mode, a divergence). Warns for curves whose name changes.

    ``rpm`` in rpm; ``collective_deg``, ``coning_deg`` collective pitch and
    coning (deg; default the rotor's stored operating point, else 0);
    ``method`` as in :meth:`Rotor.modes`;
    ``threads=None`` uses all cores. Returns a :class:`Campbell`.
    """
    data = self._campbell(
        rpm,
        n_modes=n_modes,
        collective_deg=collective_deg,
        coning_deg=coning_deg,
        method=method,
        threads=threads,
        operating_rpm=operating_rpm,
    )
    op = operating_rpm if operating_rpm is not None else self.operating["rpm"]
    c = Campbell(
        **data,
        operating_rpm=float(op) if op and op > 0 else None,
        _source=(self, collective_deg, coning_deg, method),
    )
    _warn(c.warnings)
    return c


def _sweep(
    self,
    parameter,
    values,
    rpm=None,
    n_modes=8,
    parameter2=None,
    values2=None,
    collective_deg=None,
    coning_deg=None,
    method="lagrange",
) -> Sweep:
    """Sweep over a named parameter (any retention parameter, ``rpm``,
    ``collective_deg``, ``coning_deg``), optionally on a grid with a second
    one; modes tracked like the Campbell diagram (the curves are the lowest
    modes at the first value). Returns a :class:`Sweep`.

    ``values`` (and ``values2`` of ``parameter2``) in the parameter's SI unit
    (deg for ``_deg``, rpm for ``rpm``); ``rpm``: the rotor speed where
    ``rpm`` is not swept (default the rotor's operating speed, else 0);
    ``n_modes`` curves; ``collective_deg``, ``coning_deg`` (deg; default the
    rotor's stored operating point, else 0);
    ``method`` as in :meth:`Rotor.modes`."""
    data = self._sweep(
        parameter,
        values,
        rpm=rpm,
        n_modes=n_modes,
        parameter2=parameter2,
        values2=values2,
        collective_deg=collective_deg,
        coning_deg=coning_deg,
        method=method,
    )
    s = Sweep(**data)
    _warn(s.warnings)
    return s


def _plot_shapes(self, modes=None, stations=60, fig=None):
    """Complex mode shapes in the style of the paper's Fig. 6: ``v`` and
    ``w`` (m) and ``φ`` (deg) along the span from the attachment, real parts
    dashed and imaginary parts solid, one panel per component. ``modes``:
    indices or names ("lag 1"); default the first three; ``stations``: the
    number of points along the span; ``fig``: a matplotlib figure to draw
    in (a new one when None). Returns the figure.
    """
    plt = _pyplot()
    names = self.kind
    if modes is None:
        modes = list(range(min(3, len(self))))
    idx = []
    for m in modes:
        if isinstance(m, str):
            if m not in names:
                raise _core.InputError(
                    f"invalid value for `modes`: {m!r} (one of {', '.join(names)})"
                )
            idx.append(names.index(m))
        else:
            if not 0 <= int(m) < len(self):
                raise _core.InputError(
                    f"invalid value for `modes`: {m} (an index below {len(self)})"
                )
            idx.append(int(m))
    span = np.linspace(0.0, self.blade_length, int(stations))
    v, w, phi = self.shape(span)
    if fig is None:
        fig = plt.figure(figsize=(8, 7))
    axes = fig.subplots(3, 1, sharex=True)
    comps = [(v, "v, in-plane (m)", 1.0), (w, "w, out-of-plane (m)", 1.0)]
    comps.append((phi, "φ, torsion (deg)", 180.0 / np.pi))
    labels = self.labels
    for ax, (arr, ylabel, k) in zip(axes, comps, strict=True):
        for n, i in enumerate(idx):
            color = f"C{n}"
            ax.plot(span, k * arr[i].imag, "-", color=color, label=f"{labels[i]} imag")
            ax.plot(span, k * arr[i].real, "--", color=color, label=f"{labels[i]} real")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].set_title(
        ", ".join(f"{labels[i]}: {self.frequency[i]:.2f} rad/s" for i in idx)
        + f" ({self.rpm:.0f} rpm)",
        fontsize=9,
    )
    axes[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    axes[-1].set_xlabel("span from the attachment (m)")
    return fig


def _html_table(caption, header, rows, notes=()) -> str:
    """An HTML table (escaped text) for notebooks' rich display."""
    from html import escape

    head = "".join(f"<th>{escape(str(h))}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{escape(str(c))}</td>" for c in row) + "</tr>" for row in rows
    )
    tail = "".join(f"<p><small>{escape(n)}</small></p>" for n in notes)
    return (
        f"<table><caption>{escape(caption)}</caption><thead><tr>{head}</tr></thead>"
        f"<tbody>{body}</tbody></table>{tail}"
    )


def _fmt(x, spec=".4f") -> str:
    return "—" if not np.isfinite(x) else format(float(x), spec)


def _modes_html(self) -> str:
    """The mode table as HTML (Jupyter's rich display): name, natural
    frequency (rad/s, Hz), per rev, damping ratio, converged."""
    per_rev = self.per_rev
    rows = [
        (
            i + 1,
            self.labels[i],
            _fmt(self.frequency[i]),
            _fmt(self.frequency_hz[i]),
            "—" if per_rev is None else _fmt(per_rev[i], ".3f"),
            _fmt(self.damping_ratio[i], ".3e"),
            "yes" if self.converged[i] else "no (add modes)",
        )
        for i in range(len(self))
    ]
    caption = (
        f"Modes at {self.rpm:g} rpm ({self.omega:.3f} rad/s), collective "
        f"{self.collective_deg:g} deg, coning {self.coning_deg:g} deg"
    )
    header = ["#", "mode", "frequency (rad/s)", "frequency (Hz)", "per rev", "damping ratio"]
    notes = list(self.warnings)
    if self.n_zero_roots:
        notes.append(f"{self.n_zero_roots} zero root(s) not listed")
    return _html_table(caption, [*header, "converged"], rows, notes)


def _tracked_html(caption, name, values, frequency, damping, kind, warnings_) -> str:
    header = [name] + [f"{k} (rad/s)" for k in kind] + [f"{k} ζ" for k in kind]
    rows = [
        [_fmt(v, "g"), *(_fmt(f) for f in frequency[i]), *(_fmt(z, ".3e") for z in damping[i])]
        for i, v in enumerate(values)
    ]
    return _html_table(caption, header, rows, warnings_)


def _campbell_html(self) -> str:
    """The Campbell data as an HTML table: one row per rotor speed (rpm),
    each curve's natural frequency (rad/s) and damping ratio."""
    caption = f"Campbell diagram: {len(self.kind)} curves over {len(self.rpm)} speeds"
    return _tracked_html(
        caption,
        "rpm",
        self.rpm,
        self.frequency,
        self.damping_ratio,
        self.kind,
        self.warnings,
    )


def _sweep_html(self) -> str:
    """The sweep as an HTML table: one row per parameter value, each curve's
    natural frequency (rad/s) and damping ratio (the first ``values2`` row
    of a two-parameter grid, whose size the caption gives)."""
    freq = self.frequency if self.frequency.ndim == 2 else self.frequency[0]
    zeta = self.damping_ratio if self.damping_ratio.ndim == 2 else self.damping_ratio[0]
    caption = f"Sweep of {self.parameter}"
    if self.values2 is not None:
        caption += f" at {self.parameter2} = {self.values2[0]:g} (of {len(self.values2)} values)"
    return _tracked_html(caption, self.parameter, self.values, freq, zeta, self.kind, self.warnings)


Campbell._repr_html_ = _campbell_html  # type: ignore[attr-defined]
Sweep._repr_html_ = _sweep_html  # type: ignore[attr-defined]

# The core's types take their Python-side methods here (the bindings only
# convert; the wrapping and plotting live in Python).
_core.Rotor.campbell = _campbell
_core.Rotor.sweep = _sweep
_core.Modes.plot_shapes = _plot_shapes
_core.Modes._repr_html_ = _modes_html
