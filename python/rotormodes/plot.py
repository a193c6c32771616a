"""Figures of the result objects: Campbell and Coleman diagrams, sweeps and
mode shapes (matplotlib; ``pip install 'rotormodes[plot]'``).

The result types' ``plot`` methods (:meth:`rotormodes.Campbell.plot`,
:meth:`rotormodes.Sweep.plot`, :meth:`rotormodes.ground_resonance.Coleman.plot`,
``Modes.plot_shapes``, ``HoverSweep.plot``) call the functions here, which may also be called
directly with the result as first argument.

The figures are made for a design review:

- the legend (one entry per curve) stands outside the axes, right of them,
  and the damping panel has its own legend;
- the labels drawn inside the axes (per-rev lines, the operating speed, the
  hub frequencies) are placed where no curve and no other label covers
  them: each is tried at points along the line it names, and the first
  place whose text box (as the renderer measures it) crosses no curve and
  overlaps no other text is kept;
- a Campbell diagram of a rotor with an operating speed is drawn in per-rev
  units by default (``units=None``): on a rad/s axis the low modes (lag 1
  at 0.2-0.7/rev, flap 1 near 1/rev) are squashed at the bottom below the
  higher flap and torsion modes, while per rev they spread over the axis
  and their distance to the harmonics, which is what placement is about,
  reads off directly. Without an operating speed the default stays rad/s;
- veerings, where two curves exchange names between two speeds (the
  tracking follows the branches, so the mode character swaps between the
  curves), are marked with a diamond between the two speeds and listed in
  the legend;
- a sweep over values spaced evenly on a log scale (a stiffness or a
  damper rate over decades) is drawn on a log axis.
"""

from __future__ import annotations

import numpy as np

from . import _core
from ._plot_hover import hover_sweep as hover_sweep  # HoverSweep.plot

UNITS = ("rad/s", "Hz", "per_rev")

_LABEL = {"fontsize": 7, "color": "0.3"}
_BOX = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85}


def pyplot():
    """matplotlib.pyplot, on the Agg backend unless an inline or
    interactive one is in use."""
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


def axes(ax, damping, size=(8, 7)):
    """The frequency axes and, with ``damping``, the panel below it: new
    ones, or those given (a pair when ``damping``)."""
    if ax is None:
        plt = pyplot()
        if damping:
            _, (ax, axd) = plt.subplots(
                2, 1, figsize=size, sharex=True, gridspec_kw={"height_ratios": [2, 1]}
            )
            return ax, axd
        _, ax = plt.subplots(figsize=(size[0], size[1] * 5 / 7))
        return ax, None
    return (ax[0], ax[1]) if damping else (ax, None)


def check_units(units) -> None:
    """``InputError`` unless ``units`` is one of :data:`UNITS`."""
    if units not in UNITS:
        raise _core.InputError(
            f"invalid value for `units`: {units!r} (one of {', '.join(map(repr, UNITS))})"
        )


def _renderer(fig):
    try:
        return fig.canvas.get_renderer()
    except AttributeError:  # pragma: no cover - non-Agg canvases
        return fig._get_renderer()


def _line_paths(lines):
    """Each line's visible stretches in display coordinates (split at NaN)."""
    from matplotlib.path import Path

    paths = []
    for ln in lines:
        xy = np.asarray(ln.get_xydata(), dtype=float)
        if xy.size == 0:
            continue
        pts = ln.get_transform().transform(xy)
        ok = np.all(np.isfinite(pts), axis=1)
        start = None
        for i, good in enumerate(np.append(ok, False)):
            if good and start is None:
                start = i
            elif not good and start is not None:
                if i - start >= 2:
                    paths.append(Path(pts[start:i]))
                elif i - start == 1:
                    paths.append(Path(np.repeat(pts[start:i], 2, axis=0)))
                start = None
    return paths


def crosses(bbox, paths) -> bool:
    """Whether any of ``paths`` (display coordinates) passes through ``bbox``."""
    return any(p.intersects_bbox(bbox, filled=False) for p in paths)


#: Where a label may stand relative to its anchor, in order of preference:
#: (offset in points, horizontal and vertical alignment).
SIDES = (
    ((-3, 2), "right", "bottom"),
    ((3, -2), "left", "top"),
    ((-3, -2), "right", "top"),
    ((3, 2), "left", "bottom"),
)


def place_label(ax, text, anchors, avoid_lines, placed, sides=SIDES, **kw):
    """An annotation of ``text`` at the first of ``anchors`` (data
    coordinates, in order of preference) and ``sides`` (offset, alignment)
    where its box lies inside the axes, crosses none of ``avoid_lines`` and
    overlaps none of the boxes in ``placed`` (which it is appended to); at
    the least-bad place when none is free. Returns the annotation (None
    without anchors)."""
    if len(anchors) == 0:
        return None
    fig = ax.figure
    renderer = _renderer(fig)
    paths = _line_paths(avoid_lines)
    axbox = ax.get_window_extent(renderer)
    style = {**_LABEL, "bbox": _BOX, **kw}
    best, best_score, best_box = None, None, None
    for x, y in anchors:
        for offset, ha, va in sides:
            t = ax.annotate(
                text, (x, y), xytext=offset, textcoords="offset points", ha=ha, va=va, **style
            )
            box = t.get_window_extent(renderer).expanded(1.05, 1.1)
            inside = (
                box.x0 >= axbox.x0
                and box.x1 <= axbox.x1
                and box.y0 >= axbox.y0
                and box.y1 <= axbox.y1
            )
            score = (
                (not inside) * 4 + crosses(box, paths) * 2 + any(box.overlaps(b) for b in placed)
            )
            if score == 0:
                if best is not None:
                    best.remove()
                placed.append(box)
                return t
            if best_score is None or score < best_score:
                if best is not None:
                    best.remove()
                best, best_score, best_box = t, score, box
            else:
                t.remove()
    placed.append(best_box)
    return best


def _legend(ax, handles=None, title=None):
    kw = {"fontsize": 8, "loc": "upper left", "bbox_to_anchor": (1.01, 1.0), "borderaxespad": 0}
    if handles is not None:
        kw["handles"] = handles
    if title:
        kw["title"], kw["title_fontsize"] = title, 8
    return ax.legend(**kw)


def log_spaced(values) -> bool:
    """Whether ``values`` are positive, spread over more than a decade and
    evenly spaced in their logarithm (to 1 %) rather than linearly."""
    v = np.asarray(values, dtype=float)
    if v.size < 3 or not np.all(np.isfinite(v)) or np.any(v <= 0):
        return False
    if v.max() / v.min() < 10:
        return False
    d = np.diff(np.log(v))
    return bool(np.allclose(d, d[0], rtol=1e-2)) and not np.allclose(
        np.diff(v), v[1] - v[0], rtol=1e-2
    )


def veerings(kind_at, rpm, frequency):
    """The veerings of a tracked diagram: the steps ``i-1 → i`` over which
    two curves ``j``, ``k`` exchange names (``kind_at[i-1][j] ==
    kind_at[i][k]`` and ``kind_at[i-1][k] == kind_at[i][j]``, both
    oscillatory). Returns ``(x, j, k, w_j, w_k)``: the midpoint of the step
    and the two curves' mean frequencies over it (rad/s)."""
    out = []
    for i in range(1, len(kind_at)):
        a, b = kind_at[i - 1], kind_at[i]
        n = len(a)
        for j in range(n):
            for k in range(j + 1, n):
                if a[j] == b[j] or "real" in (a[j], a[k], b[j], b[k]):
                    continue
                if a[j] == b[k] and a[k] == b[j]:
                    x = 0.5 * (rpm[i - 1] + rpm[i])
                    wj = 0.5 * (frequency[i - 1, j] + frequency[i, j])
                    wk = 0.5 * (frequency[i - 1, k] + frequency[i, k])
                    out.append((float(x), j, k, float(wj), float(wk)))
    return out


def _scale(rpm, w, units):
    om = np.asarray(rpm, dtype=float) * np.pi / 30.0
    w = np.asarray(w, dtype=float)
    if units == "Hz":
        return w / (2 * np.pi)
    if units == "per_rev":
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(om > 0, w / om, np.nan)
    return w


def campbell(
    c,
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
    """A Campbell diagram of ``c`` (a :class:`rotormodes.Campbell`); the
    arguments are :meth:`rotormodes.Campbell.plot`'s. Returns the frequency
    axes."""
    if blades is not None:
        if isinstance(blades, bool) or not isinstance(blades, (int, np.integer)):
            err = _core.InputTypeError(f"`blades` must be a whole number of blades, got {blades!r}")
            err.field, err.value = "blades", repr(blades)
            raise err
        if blades < 1:
            err = _core.InputError(f"`blades` = {blades}: a rotor has at least one blade")
            err.field, err.value = "blades", str(blades)
            raise err
        # The blade-count line is drawn even beyond the default 1-6/rev.
        per_rev = tuple(sorted(set(per_rev) | {int(blades)}))
    op = c.operating_rpm if operating_rpm is None else operating_rpm
    if units is None:
        units = "per_rev" if op else "rad/s"
    check_units(units)
    if damping not in (False, True, "ratio", "real_part"):
        raise _core.InputError(
            f"invalid value for `damping`: {damping!r} (False, True, 'ratio' or 'real_part')"
        )
    ax, axd = axes(ax, damping)
    rpm = np.asarray(c.rpm, dtype=float)
    data = {"rad/s": c.frequency, "Hz": c.frequency_hz, "per_rev": c.per_rev}[units]
    data = np.where(c.frequency > 0, data, np.nan)  # real roots are no frequency
    labels = c.labels or c.kind
    lines = []
    for j, name in enumerate(labels):
        (line,) = ax.plot(rpm, data[:, j], lw=1.8, label=name, zorder=3)
        lines.append(line)
    finite = data[np.isfinite(data)]
    top = float(finite.max()) * 1.08 if finite.size else 1.0
    if units == "per_rev":
        # per rev grows without bound towards rest: show the harmonics
        top = (max(per_rev) + 1.0) if per_rev else min(top, 10.0)
    lo, hi = float(np.min(rpm)), float(np.max(rpm))
    ax.set_ylim(0, top)
    ax.set_xlim(lo, hi)
    per_rev_lines = []
    for n in per_rev:
        if units == "per_rev":
            xs, ys = np.linspace(lo, hi, 200), np.full(200, float(n))
        else:
            xs = np.linspace(lo, hi, 200)
            ys = _scale(xs, n * xs * np.pi / 30.0, "rad/s")
            ys = ys / (2 * np.pi) if units == "Hz" else ys
        main = blades is not None and n == blades
        (pl,) = ax.plot(
            xs,
            ys,
            color="0.25" if main else "0.6",
            lw=1.4 if main else 0.8,
            ls="-" if main else "--",
            zorder=1,
            gid=f"per-rev-{n}",
        )
        per_rev_lines.append((n, pl, xs, ys))
    if op is not None and lo <= op <= hi:
        for a in (ax, axd):
            if a is not None:
                a.axvline(op, color="k", lw=0.9, ls=":", zorder=0)
    veer = veerings(c.kind_at, rpm, c.frequency) if mark_veerings else []
    if placement is True:
        placement = c.placement()
    if placement is not None:
        _mark_placement(c, ax, placement, units, lines)
    handles = list(lines)
    if veer:
        xs = np.array([v[0] for v in veer] * 2)
        ws = np.array([v[3] for v in veer] + [v[4] for v in veer])
        (vm,) = ax.plot(
            xs,
            _scale(xs, ws, units),
            ls="none",
            marker="D",
            ms=6,
            mfc="none",
            mec="k",
            mew=1.2,
            zorder=5,
            label="veering (names exchanged)",
            gid="veerings",
        )
        handles.append(vm)
    ax.set_ylabel(
        {
            "rad/s": "natural frequency (rad/s)",
            "Hz": "natural frequency (Hz)",
            "per_rev": "natural frequency (per rev)",
        }[units]
    )
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    if axd is not None:
        if damping == "real_part":
            values, dlabel = c.real_part, "real part Re λ (1/s)"
        else:
            real = c.frequency == 0
            values, dlabel = np.where(real, np.nan, c.damping_ratio), "damping ratio"
        dl = []
        for j, line in enumerate(lines):
            (d,) = axd.plot(rpm, values[:, j], lw=1.5, color=line.get_color(), label=labels[j])
            dl.append(d)
        axd.axhline(0.0, color="k", lw=0.6)
        axd.set_ylabel(dlabel)
        axd.set_xlabel("rotor speed (rpm)")
        axd.grid(alpha=0.3)
        _legend(axd, dl, title="damping ratio" if damping != "real_part" else "Re λ")
    else:
        ax.set_xlabel("rotor speed (rpm)")
    _legend(ax, handles)
    # labels last, on the final layout: none covered by a curve or a label
    placed = []
    avoid = [*lines, *([handles[-1]] if veer else [])]
    if op is not None and lo <= op <= hi:
        anchors = [(op, top * f) for f in np.linspace(0.97, 0.05, 24)]
        place_label(
            ax,
            f"operating {op:g} rpm",
            anchors,
            avoid + [pl for _, pl, _, _ in per_rev_lines],
            placed,
            sides=(((3, 0), "left", "top"), ((-3, 0), "right", "top")),
            color="k",
            gid="operating-label",
        )
    for n, _pl, xs, ys in per_rev_lines:
        inside = np.nonzero((ys <= top * 0.98) & (ys > 0))[0]
        if inside.size == 0:
            continue
        idx = inside[::-1][:: max(1, inside.size // 30)]
        text = f"{n}/rev" + (f" ({n} blades)" if blades is not None and n == blades else "")
        place_label(
            ax,
            text,
            [(xs[k], ys[k]) for k in idx],
            avoid + [p for m, p, _, _ in per_rev_lines if m != n],
            placed,
            gid=f"per-rev-label-{n}",
        )
    return ax


def _mark_placement(c, ax, placement, units, lines) -> None:
    """Markers of a placement result on the frequency axes."""
    blo, bhi = placement.rpm_band
    ax.axvspan(blo, bhi, color="tab:orange", alpha=0.06, zorder=0, gid="placement-band")
    order = np.argsort(c.rpm)
    rpm = c.rpm[order]
    for m in placement.near:
        xs = np.concatenate(([m.rpm_lo], rpm[(rpm > m.rpm_lo) & (rpm < m.rpm_hi)], [m.rpm_hi]))
        ws = np.interp(xs, rpm, c.frequency[order, m.curve])
        ax.plot(
            xs,
            _scale(xs, ws, units),
            lw=7,
            alpha=0.25,
            solid_capstyle="butt",
            color=lines[m.curve].get_color(),
            zorder=1,
            gid="placement-near",
        )
    if placement.crossings:
        xs = np.array([x.rpm for x in placement.crossings])
        ws = np.array([x.frequency for x in placement.crossings])
        ax.plot(
            xs,
            _scale(xs, ws, units),
            ls="none",
            marker="o",
            ms=7,
            mfc="none",
            mec="tab:red",
            mew=1.5,
            zorder=4,
            gid="placement-crossings",
        )


def sweep(s, ax=None, quantity="frequency", damping=None, log=None):
    """The tracked curves of ``s`` (a :class:`rotormodes.Sweep`); the
    arguments are :meth:`rotormodes.Sweep.plot`'s. Returns the upper axes."""
    if quantity not in ("frequency", "damping_ratio"):
        raise _core.InputError(
            f"invalid value for `quantity`: {quantity!r} ('frequency' or 'damping_ratio')"
        )
    if damping is None:
        damping = ax is None and quantity == "frequency"
    ax, axd = axes(ax, damping)
    values = np.asarray(s.values, dtype=float)
    if log is None:
        log = log_spaced(values)
    labels = s.labels or s.kind

    def first(a):
        return a if a.ndim == 2 else a[0]

    freq = np.where(first(s.frequency) > 0, first(s.frequency), np.nan)
    zeta = np.where(first(s.frequency) > 0, first(s.damping_ratio), np.nan)
    data = freq if quantity == "frequency" else zeta
    lines = []
    for j, name in enumerate(labels):
        (line,) = ax.plot(values, data[:, j], lw=1.8, label=name, marker=".", ms=4)
        lines.append(line)
    ax.set_ylabel("natural frequency (rad/s)" if quantity == "frequency" else "damping ratio")
    ax.grid(alpha=0.3, which="both" if log else "major")
    if log:
        ax.set_xscale("log")
    _legend(ax, lines)
    xlabel = s.parameter + (" (log scale)" if log else "")
    if axd is not None:
        dl = []
        for j, line in enumerate(lines):
            (d,) = axd.plot(values, zeta[:, j], lw=1.5, color=line.get_color(), label=labels[j])
            dl.append(d)
        axd.axhline(0.0, color="k", lw=0.6)
        axd.set_ylabel("damping ratio")
        axd.set_xlabel(xlabel)
        axd.grid(alpha=0.3, which="both" if log else "major")
        if log:
            axd.set_xscale("log")
        _legend(axd, dl, title="damping ratio")
    else:
        ax.set_xlabel(xlabel)
    return ax


def coleman(c, ax=None, damping=True, title=None, images=True, hub_lines=True, max_frequency=None):
    """A Coleman diagram of ``c`` (a
    :class:`rotormodes.ground_resonance.Coleman`); the arguments are its
    ``plot``'s. Returns the frequency axes."""
    ax, axd = axes(ax, damping)
    rpm = np.asarray(c.rpm, dtype=float)
    lo, hi = float(np.min(rpm)), float(np.max(rpm))
    for b in c.bands:
        for a in (ax, axd):
            if a is not None:
                a.axvspan(b["lo"], b["hi"], color="tab:red", alpha=0.12, lw=0)
    lines = []
    for j, name in enumerate(c.labels):
        (line,) = ax.plot(rpm, c.frequency[:, j], lw=1.8, label=name, zorder=3)
        lines.append(line)
    extra = []
    if images:
        reg, prog = c.images()
        for k in range(c.rotating.shape[1]):
            lab = "" if c.rotating.shape[1] == 1 else f" {k + 1}"
            (a,) = ax.plot(rpm, reg[:, k], color="0.4", ls="--", lw=0.9, label=f"|ω{lab} − Ω|")
            (b,) = ax.plot(rpm, prog[:, k], color="0.4", ls="-.", lw=0.9, label=f"ω{lab} + Ω")
            extra += [a, b]
    if max_frequency is None:
        coupled = [j for j, h in enumerate(c.harmonic) if h == 1]
        data = c.frequency[:, coupled] if coupled else c.frequency
        finite = data[np.isfinite(data)]
        max_frequency = float(finite.max()) * 1.08 if finite.size else 1.0
    ax.set_ylim(0, max_frequency)
    ax.set_xlim(lo, hi)
    ax.set_ylabel("fixed-frame frequency Im λ (rad/s)")
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    hub = []
    if hub_lines:
        for w, name in zip(c.hub_frequencies, ("x", "y"), strict=True):
            hub.append((w, name, ax.axhline(w, color="0.55", ls=":", lw=0.9)))
    if axd is not None:
        dl = []
        for j, line in enumerate(lines):
            (d,) = axd.plot(
                rpm, c.real_part[:, j], lw=1.5, color=line.get_color(), label=c.labels[j]
            )
            dl.append(d)
        axd.axhline(0.0, color="k", lw=0.6)
        axd.set_ylabel("real part Re λ (1/s)")
        axd.set_xlabel("rotor speed (rpm)")
        axd.grid(alpha=0.3)
        _legend(axd, dl, title="Re λ")
    else:
        ax.set_xlabel("rotor speed (rpm)")
    _legend(ax, [*lines, *extra])
    # hub labels: one for equal frequencies, each placed clear of the curves
    placed = []
    groups = []
    for w, name, hl in hub:
        for g in groups:
            if abs(g[0] - w) <= 1e-9 * max(1.0, abs(w)):
                g[1].append(name)
                break
        else:
            groups.append([w, [name], hl])
    for w, names, _ in groups:
        if not 0 < w < max_frequency:
            continue
        xs = np.linspace(hi, lo, 25)
        place_label(
            ax,
            f"hub {', '.join(names)}",
            [(x, w) for x in xs],
            [*lines, *extra],
            placed,
            gid="hub-label",
        )
    return ax


def shapes(m, modes=None, stations=60, fig=None):
    """Complex mode shapes of ``m`` (a :class:`rotormodes.Modes`); the
    arguments are ``Modes.plot_shapes``'s. Returns the figure."""
    plt = pyplot()
    names = m.kind
    if modes is None:
        modes = list(range(min(3, len(m))))
    idx = []
    for k in modes:
        if isinstance(k, str):
            if k not in names:
                raise _core.InputError(
                    f"invalid value for `modes`: {k!r} (one of {', '.join(names)})"
                )
            idx.append(names.index(k))
        else:
            if not 0 <= int(k) < len(m):
                raise _core.InputError(f"invalid value for `modes`: {k} (an index below {len(m)})")
            idx.append(int(k))
    span = np.linspace(0.0, m.blade_length, int(stations))
    v, w, phi = m.shape(span)
    if fig is None:
        fig = plt.figure(figsize=(8, 7))
    axs = fig.subplots(3, 1, sharex=True)
    comps = [(v, "v, in-plane (m)", 1.0), (w, "w, out-of-plane (m)", 1.0)]
    comps.append((phi, "φ, torsion (deg)", 180.0 / np.pi))
    labels = m.labels
    for ax, (arr, ylabel, k) in zip(axs, comps, strict=True):
        for n, i in enumerate(idx):
            color = f"C{n}"
            ax.plot(span, k * arr[i].imag, "-", color=color, label=f"{labels[i]} imag")
            ax.plot(span, k * arr[i].real, "--", color=color, label=f"{labels[i]} real")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axs[0].set_title(
        ", ".join(f"{labels[i]}: {m.frequency[i]:.2f} rad/s" for i in idx) + f" ({m.rpm:.0f} rpm)",
        fontsize=9,
    )
    axs[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    axs[-1].set_xlabel("span from the attachment (m)")
    return fig
