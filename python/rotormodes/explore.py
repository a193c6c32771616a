"""An interactive design explorer: ``rotormodes explore FILE.toml`` (a local
web page) and ``rotor.explore()`` (the same in a notebook).

A slider for every design parameter of the rotor (each retention
parameter as ``Retention.params`` names it, the operating collective and
coning, the rotor speed) and, updated on every change: the Campbell diagram
(per rev, the per-rev lines with the blade-count line emphasized, the
operating speed), the damping panel, the mode table at the operating speed,
the achieved δ3 and α2 (``Rotor.effective_delta3_ratio``,
``effective_alpha2_ratio``), the divergence speed and, with a hub, the
ground-resonance margin (docs/explore.md).

The page is built with Panel on Bokeh (``pip install 'rotormodes[plot]'``):
a maintained framework for data apps, served by a local Bokeh server whose
widgets call back into Python, so the solver runs in this process with no
hand-written JavaScript. :class:`Explorer` holds the design and computes;
:func:`app` lays out the page around one.
"""

from __future__ import annotations

import math
import pathlib
import time
from dataclasses import dataclass

import numpy as np

from . import _core

#: Parameter names (the last part, after ``part.``) drawn on a log slider:
#: rates and stiffnesses, which designs move by factors, not by amounts.
LOG_PREFIXES = ("k", "c", "ei", "gj", "ea", "i_", "inertia")
#: Dimensionless shares drawn on a linear slider from 0.
RATIOS = ("loss_factor", "eta", "eps_xi", "eps")


@dataclass
class Parameter:
    """One slider: ``name`` (as ``Rotor.with_params`` takes it, or
    ``rpm``, ``collective_deg``, ``coning_deg``), its current ``value``,
    the range ``lo`` to ``hi`` and whether the slider is on a ``log``
    scale; ``options`` are a log slider's values (``steps`` of them, evenly
    spaced in the logarithm, the design's own value among them)."""

    name: str
    value: float
    lo: float
    hi: float
    log: bool
    options: list[float] | None = None

    def index(self, value=None) -> int:
        """The option nearest ``value`` (default the current value)."""
        v = self.value if value is None else value
        opts = np.asarray(self.options)
        if v <= 0:
            return int(np.argmin(opts))
        with np.errstate(divide="ignore"):
            return int(np.argmin(np.abs(np.log(np.where(opts > 0, opts, np.nan)) - math.log(v))))


def _short(name: str) -> str:
    return name.rsplit(".", 1)[-1].split("[", 1)[0]


#: Units (from the elements' declarations) of rates and stiffnesses.
LOG_UNITS = ("N/m", "N·m/rad", "N·s/m", "N·m·s/rad", "N·m²", "N")


def parameter_range(name: str, value: float, steps: int = 41, unit: str | None = None) -> Parameter:
    """The slider of a retention parameter ``name`` at ``value``, by its SI
    ``unit`` (``Retention.param_units``, the element's declaration; by the
    name when None): the rule of docs/explore.md — rates and stiffnesses
    (N/m, N·m/rad, N·s/m, N·m², N; names ``k…``, ``c…``, ``ei…``, ``gj…``)
    on a log scale over two decades around the value (from 1 to 10⁶ with 0
    first when the value is 0); masses and inertias (kg…) never below 0
    (two decades around the value, or 0 to 10 kg / 1 kg·m² from 0); angles
    (deg) ±30° around the value; dimensionless shares from 0 to twice the
    value (at least 1); anything else (positions, lengths) from 0 to twice
    the value, or ±(abs(v) + 0.1) around it when the value is negative or
    may change sign."""
    short = _short(name)
    v = float(value)
    if unit is not None and unit.startswith("kg"):
        if v > 0:
            opts = np.geomspace(v / 10, v * 10, steps)
            opts[steps // 2] = v
            return Parameter(name, v, float(opts[0]), float(opts[-1]), True, opts.tolist())
        return Parameter(name, v, 0.0, 10.0 if unit == "kg" else 1.0, False)
    if unit is not None:
        log = unit in LOG_UNITS
        if unit == "deg":
            short = "_deg"
        elif unit == "1" and short not in SKIPPED:
            return Parameter(name, v, 0.0, max(1.0, 2 * v), False)
    else:
        log = short.startswith(LOG_PREFIXES) and short not in RATIOS
    if log:
        if v > 0:
            opts = np.geomspace(v / 10, v * 10, steps)
            opts[steps // 2] = v
            return Parameter(name, v, float(opts[0]), float(opts[-1]), True, opts.tolist())
        opts = np.concatenate(([0.0], np.geomspace(1.0, 1e6, steps - 1)))
        return Parameter(name, v, 0.0, 1e6, True, opts.tolist())
    if short.endswith("_deg"):
        return Parameter(name, v, v - 30.0, v + 30.0, False)
    if short in RATIOS:
        return Parameter(name, v, 0.0, max(1.0, 2 * v), False)
    if v > 0:
        return Parameter(name, v, 0.0, 2 * v, False)
    return Parameter(name, v, v - abs(v) - 0.1, v + abs(v) + 0.1, False)


#: Parameters the explorer leaves out: the components of a point element's
#: direction (a unit vector, not a rate or a place).
SKIPPED = ("dx", "dy", "dz")


def design_parameters(rotor) -> dict[str, float]:
    """The retention's design parameters the explorer offers, by name as
    ``Rotor.with_params`` takes them: each part's ``part.param``, and a short
    name only where no part's parameter has it (the short names of a rotor
    with one part of a kind are aliases of the qualified ones); rigid
    (infinite) values and directions (``dx``, ``dy``, ``dz``) left out."""
    params = rotor.retention.params
    qualified = {n.split(".", 1)[1] for n in params if "." in n}
    out = {}
    for name, value in params.items():
        short = _short(name)
        if "." not in name and name in qualified:
            continue
        if not math.isfinite(value) or short in SKIPPED:
            continue
        out[name] = float(value)
    return out


def _blades_from(path) -> int | None:
    """The blade count of a file's ``[aerodynamics]`` table, if any."""
    if path is None:
        return None
    try:
        import tomllib
    except ImportError:  # pragma: no cover - Python 3.10
        return None
    try:
        data = tomllib.loads(pathlib.Path(path).read_text())
    except (OSError, ValueError):
        return None
    b = data.get("aerodynamics", {}).get("blades")
    return int(b) if isinstance(b, int) else None


class Explorer:
    """The design the explorer shows and what it computes for it.

    ``rotor``: the starting design (its ``[operating]`` point, else 300 rpm
    and 0°); ``hub``: a hub dict or TOML path (``[hub]``) for the
    ground-resonance margin, with ``blades`` blades (default the file's
    ``[aerodynamics]`` blade count, else 4); ``rpm_max``: the Campbell
    diagram's top speed (default 1.4 × the operating speed) over
    ``n_speeds`` speeds; ``n_modes`` curves. The divergence speed and the
    ground resonance, which do not depend on the rotor speed, are kept while
    only the rotor speed changes."""

    def __init__(
        self, rotor, hub=None, blades=None, rpm_max=None, n_speeds=17, n_modes=6, source=None
    ):
        from .ground_resonance import load_hub

        self.base = rotor
        self.source = source
        op = rotor.operating
        rpm = float(op["rpm"]) if op["rpm"] else 300.0
        if isinstance(hub, (str, pathlib.Path)):
            hub = load_hub(hub)
        self.hub = hub
        self.blades = blades if blades is not None else (_blades_from(source) or 4)
        if self.blades < 1:
            raise _core.InputError(f"invalid value for `blades`: {self.blades} (at least 1)")
        if hub is not None and self.blades < 3:
            raise _core.InputError(
                f"invalid value for `blades`: {self.blades} (ground resonance needs at least 3)"
            )
        self.rpm_max = float(rpm_max) if rpm_max else 1.4 * rpm
        self.n_speeds = int(n_speeds)
        self.n_modes = int(n_modes)
        self.parameters: dict[str, Parameter] = {}
        units = rotor.retention.param_units
        for name, value in design_parameters(rotor).items():
            self.parameters[name] = parameter_range(name, value, unit=units.get(name))
        self.parameters["rpm"] = Parameter("rpm", rpm, 0.3 * rpm, self.rpm_max, False)
        coll, con = float(op["collective_deg"]), float(op["coning_deg"])
        self.parameters["collective_deg"] = Parameter(
            "collective_deg", coll, min(-5.0, coll - 10), max(15.0, coll + 10), False
        )
        self.parameters["coning_deg"] = Parameter(
            "coning_deg", con, min(-3.0, con - 5), max(8.0, con + 5), False
        )
        self.last_seconds = float("nan")
        self._cache: dict = {}

    @property
    def values(self) -> dict[str, float]:
        """The current value of every slider."""
        return {n: p.value for n, p in self.parameters.items()}

    def set(self, name: str, value: float) -> None:
        """Sets one parameter (an unknown name is an ``InputError``)."""
        if name not in self.parameters:
            raise _core.InputError(
                f"invalid value for `name`: {name!r} (one of {', '.join(self.parameters)})"
            )
        self.parameters[name].value = float(value)

    def rotor(self):
        """The current design (the retention's parameters applied)."""
        changed = {
            n: p.value
            for n, p in self.parameters.items()
            if n not in ("rpm", "collective_deg", "coning_deg")
            and p.value != self.base.retention.params[n]
        }
        return self.base.with_params(**changed) if changed else self.base

    @property
    def operating(self) -> dict[str, float]:
        """The current operating point: rpm, collective_deg, coning_deg."""
        return {n: self.parameters[n].value for n in ("rpm", "collective_deg", "coning_deg")}

    def compute(self) -> dict:
        """Everything the page shows for the current design: ``campbell``
        (:class:`rotormodes.Campbell` over 0 to ``rpm_max``), ``modes``
        (``Rotor.modes`` at the operating point), ``rows`` (the mode table),
        ``delta3`` and ``alpha2`` (achieved ratios, None where undefined),
        ``divergence_rpm`` (None when none), ``ground_resonance`` (with a
        hub: the least damping ratio of the coupled modes over the diagram's
        speeds, where and which, and the unstable bands) and ``seconds``
        (the time this took)."""
        import warnings

        t0 = time.perf_counter()
        rotor = self.rotor()
        op = self.operating
        kw = {"collective_deg": op["collective_deg"], "coning_deg": op["coning_deg"]}
        speeds = np.linspace(0.0, self.rpm_max, self.n_speeds)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            campbell = rotor.campbell(
                speeds, n_modes=self.n_modes, operating_rpm=op["rpm"], threads=1, **kw
            )
            modes = rotor.modes(rpm=op["rpm"], **kw)
            delta3 = rotor.effective_delta3_ratio(op["rpm"], **kw)
            alpha2 = rotor.effective_alpha2_ratio(op["rpm"], **kw)
            # what does not depend on the rotor speed is kept while only it moves
            key = (
                tuple(sorted(rotor.retention.params.items())),
                kw["collective_deg"],
                kw["coning_deg"],
            )
            if self._cache.get("key") != key:
                self._cache = {"key": key, "divergence_rpm": rotor.divergence_rpm(**kw)}
            div = self._cache["divergence_rpm"]
        out = {
            "campbell": campbell,
            "modes": modes,
            "rows": mode_rows(modes, self.n_modes),
            "delta3": delta3,
            "alpha2": alpha2,
            "divergence_rpm": div,
            "ground_resonance": None,
        }
        if self.hub is not None:
            if "ground_resonance" not in self._cache:
                self._cache["ground_resonance"] = self._ground_resonance(rotor, speeds, kw)
            out["ground_resonance"] = self._cache["ground_resonance"]
        self.last_seconds = out["seconds"] = time.perf_counter() - t0
        return out

    def _ground_resonance(self, rotor, speeds, kw) -> dict:
        from .ground_resonance import GroundResonance

        gr = GroundResonance(rotor, self.blades, self.hub, **kw)
        c = gr.coleman(speeds[speeds > 0])
        zeta = np.where(np.isfinite(c.damping_ratio), c.damping_ratio, np.inf)
        i, j = np.unravel_index(int(np.argmin(zeta)), zeta.shape)
        return {
            "least_damping_ratio": float(c.damping_ratio[i, j]),
            "rpm": float(c.rpm[i]),
            "mode": c.labels[j],
            "bands": c.bands,
            "coleman": c,
        }

    def to_toml(self) -> str:
        """The current design as an input file (docs/input-format.md): the
        rotor's TOML with the retention's parameters and the ``[operating]``
        point set here, followed by the source file's tables the rotor does
        not hold (``[aerodynamics]``: the blade count and the hover inputs),
        as written there."""
        text = self.rotor().to_toml()
        op = self.operating
        table = (
            "[operating]\n"
            f"rpm = {op['rpm']!r}\n"
            f"collective_deg = {op['collective_deg']!r}\n"
            f"coning_deg = {op['coning_deg']!r}\n"
        )
        lines, out, skip = text.splitlines(keepends=True), [], False
        for line in lines:
            s = line.strip()
            if s.startswith("["):
                skip = s == "[operating]"
            if not skip:
                out.append(line)
        body = "".join(out).rstrip("\n")
        kept = _other_tables(
            self.source, {_top(s) for s in map(str.strip, lines) if s.startswith("[")}
        )
        return f"{body}\n\n{table}" + (f"\n{kept}" if kept else "")

    def save(self, path) -> pathlib.Path:
        """Writes :meth:`to_toml` to ``path``; returns the path."""
        path = pathlib.Path(path)
        path.write_text(self.to_toml())
        return path


def mode_rows(modes, n=None) -> list[dict]:
    """The explorer's mode table: per mode its name, frequency (rad/s,
    three decimals), per rev (three decimals), damping ratio (four
    decimals) and stability."""
    per_rev = modes.per_rev
    rows = []
    for i in range(len(modes) if n is None else min(n, len(modes))):
        rows.append(
            {
                "mode": modes.labels[i],
                "frequency (rad/s)": f"{modes.frequency[i]:.3f}",
                "per rev": "—" if per_rev is None else f"{per_rev[i]:.3f}",
                "damping ratio": f"{modes.damping_ratio[i] + 0.0:.4f}".replace("-0.0000", "0.0000"),
                "stability": "stable" if modes.stable[i] else "UNSTABLE",
            }
        )
    return rows


def _rows_html(rows) -> str:
    from html import escape

    if not rows:
        return "<p>no modes</p>"
    head = "".join(f"<th>{escape(k)}</th>" for k in rows[0])
    body = "".join(
        "<tr>" + "".join(f"<td>{escape(str(v))}</td>" for v in r.values()) + "</tr>" for r in rows
    )
    return (
        '<table id="rotormodes-modes" class="rotormodes-modes" border="1" '
        'style="border-collapse:collapse;font-size:13px">'
        f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
    )


def _fmt_ratio(x) -> str:
    return "undefined" if x is None or not np.isfinite(x) else f"{x:.4f}"


def _summary_html(ex: Explorer, out: dict) -> str:
    from html import escape

    op = ex.operating
    div = out["divergence_rpm"]
    items = [
        f"operating point: {op['rpm']:.1f} rpm, collective {op['collective_deg']:.2f}°, "
        f"coning {op['coning_deg']:.2f}°",
        f"achieved δ3 (tan δ3, effective): {_fmt_ratio(out['delta3'])}",
        f"achieved α2 (effective): {_fmt_ratio(out['alpha2'])}",
        "divergence speed: " + ("none" if div is None else f"{div:.1f} rpm"),
    ]
    g = out["ground_resonance"]
    if g is not None:
        bands = ", ".join(f"{b['lo']:.0f}-{b['hi']:.0f} rpm" for b in g["bands"]) or "none"
        items.append(
            f"ground resonance ({ex.blades} blades): least damping ratio "
            f"{g['least_damping_ratio']:.4f} ({g['mode']} at {g['rpm']:.0f} rpm); "
            f"unstable bands: {bands}"
        )
    items.append(f"computed in {1000 * out['seconds']:.0f} ms")
    lis = "".join(f"<li>{escape(s)}</li>" for s in items)
    return f'<ul id="rotormodes-summary">{lis}</ul>'


def _campbell_data(ex: Explorer, out: dict):
    c = out["campbell"]
    rpm = np.asarray(c.rpm, dtype=float)
    per_rev = np.where(c.frequency > 0, c.per_rev, np.nan)
    zeta = np.where(c.frequency > 0, c.damping_ratio, np.nan)
    curves = []
    for j, name in enumerate(c.labels or c.kind):
        curves.append(
            (name, {"rpm": rpm.tolist(), "y": per_rev[:, j].tolist(), "z": zeta[:, j].tolist()})
        )
    return curves


def app(explorer: Explorer, save_path=None):
    """The explorer's page (a Panel layout) around ``explorer``; ``save_path``:
    where "Save" writes the design (default ``STEM-explored.toml`` in the
    working directory, ``STEM`` the source file's name, else
    ``explored.toml``)."""
    import warnings

    with warnings.catch_warnings():
        # Panel 1.9 announces renamed widget arguments (`name` → `label`)
        # that older Panels do not take: the old ones are used
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        return _app(explorer, save_path)


def _app(explorer: Explorer, save_path=None):
    """The page (see :func:`app`)."""
    try:
        import panel as pn
        from bokeh.models import Legend, LegendItem, Span
        from bokeh.palettes import Category10_10
        from bokeh.plotting import figure
    except ImportError as e:  # pragma: no cover - depends on the install
        raise ImportError("the explorer needs Panel: pip install 'rotormodes[plot]'") from e

    ex = explorer
    if save_path is None:
        src = pathlib.Path(ex.source) if ex.source else None
        save_path = pathlib.Path(f"{src.stem}-explored.toml" if src else "explored.toml")
    out = ex.compute()
    op_rpm = ex.operating["rpm"]
    top = 7.0
    fc = figure(
        height=380,
        width=640,
        x_range=(0, ex.rpm_max),
        y_range=(0, top),
        title="Campbell diagram (per rev)",
        x_axis_label="rotor speed (rpm)",
        y_axis_label="natural frequency (per rev)",
        tools="pan,box_zoom,reset,save",
    )
    fd = figure(
        height=220,
        width=640,
        x_range=fc.x_range,
        title="damping ratio",
        x_axis_label="rotor speed (rpm)",
        y_axis_label="damping ratio",
        tools="pan,box_zoom,reset,save",
    )
    for n in range(1, 7):
        main = n == ex.blades
        fc.line(
            [0, ex.rpm_max],
            [n, n],
            color="#333333" if main else "#999999",
            line_width=2.5 if main else 1,
            line_dash="solid" if main else "dashed",
        )
        fc.text(
            [ex.rpm_max * 0.995],
            [n],
            text=[f"{n}/rev" + (f" ({ex.blades} blades)" if main else "")],
            text_align="right",
            text_baseline="bottom",
            text_font_size="9pt",
            text_color="#333333" if main else "#777777",
        )
    curves = _campbell_data(ex, out)
    sources, items, ditems = [], [], []
    from bokeh.models import ColumnDataSource

    for j, (name, data) in enumerate(curves):
        src = ColumnDataSource(data)
        color = Category10_10[j % 10]
        r = fc.line("rpm", "y", source=src, color=color, line_width=2)
        d = fd.line("rpm", "z", source=src, color=color, line_width=2)
        sources.append(src)
        items.append(LegendItem(label=name, renderers=[r]))
        ditems.append(LegendItem(label=name, renderers=[d]))
    fc.add_layout(Legend(items=items, label_text_font_size="9pt"), "right")
    fd.add_layout(Legend(items=ditems, label_text_font_size="9pt"), "right")
    spans = [Span(location=op_rpm, dimension="height", line_dash="dotted") for _ in range(2)]
    fc.add_layout(spans[0])
    fd.add_layout(spans[1])
    zero = Span(location=0.0, dimension="width", line_color="black", line_width=1)
    fd.add_layout(zero)

    table = pn.pane.HTML(_rows_html(out["rows"]), name="modes")
    summary = pn.pane.HTML(_summary_html(ex, out), name="summary")
    status = pn.pane.HTML("", name="status")

    def refresh(*_):
        try:
            res = ex.compute()
        except _core.InputError as e:
            status.object = f'<p id="rotormodes-status" style="color:#b00">{e}</p>'
            return
        status.object = ""
        for (name, data), src, it, dit in zip(
            _campbell_data(ex, res), sources, items, ditems, strict=False
        ):
            src.data = data
            it.label = {"value": name}
            dit.label = {"value": name}
        for s in spans:
            s.location = ex.operating["rpm"]
        table.object = _rows_html(res["rows"])
        summary.object = _summary_html(ex, res)

    widgets = []
    busy = set()  # the widgets being set from the other one of their pair

    for name, p in ex.parameters.items():
        if p.log:
            opts = {f"{v:.4g}": v for v in p.options}
            w = pn.widgets.DiscreteSlider(
                name=name,
                options=opts,
                value=p.options[p.index()],
                css_classes=["rotormodes-param"],
            )
            # an entry for any value, the slider showing the nearest step
            entry = pn.widgets.FloatInput(
                value=p.value, width=120, css_classes=["rotormodes-entry"], name=""
            )

            def slid(event, name=name, entry=entry):
                if name in busy:
                    return
                ex.set(name, event.new)
                busy.add(name)
                entry.value = event.new
                busy.discard(name)
                refresh()

            def typed(event, name=name, w=w, p=p):
                if name in busy or event.new is None:
                    return
                ex.set(name, event.new)
                busy.add(name)
                w.value = p.options[p.index(event.new)]
                busy.discard(name)
                refresh()

            w.param.watch(slid, "value")
            entry.param.watch(typed, "value")
            widgets.append(pn.Row(w, entry))
            continue
        step = (p.hi - p.lo) / 200
        w = pn.widgets.EditableFloatSlider(
            name=name,
            start=p.lo,
            end=p.hi,
            step=step,
            value=p.value,
            css_classes=["rotormodes-param"],
        )

        def changed(event, name=name):
            ex.set(name, event.new)
            refresh()

        w.param.watch(changed, "value")
        widgets.append(w)

    saved = pn.pane.HTML("", name="saved")

    def do_save(_):
        path = ex.save(save_path)
        saved.object = f'<p id="rotormodes-saved">saved: {path}</p>'

    save = pn.widgets.Button(name="Save", button_type="primary")
    save.on_click(do_save)
    download = pn.widgets.FileDownload(
        callback=lambda: __import__("io").StringIO(ex.to_toml()),
        filename="design.toml",
        label="Download TOML",
    )
    controls = pn.Column(
        pn.pane.Markdown("### Design parameters"), *widgets, save, saved, download, width=420
    )
    plots = pn.Column(
        pn.pane.Bokeh(fc), pn.pane.Bokeh(fd), status, summary, pn.pane.Markdown("### Modes"), table
    )
    page = pn.Row(controls, plots)
    page._rotormodes_explorer = ex  # the tests' and notebooks' handle on the state
    return page


def _explore(self, hub=None, blades=None, **kw):
    """The design explorer in a notebook: sliders for every design parameter
    and the Campbell diagram, damping, mode table, achieved δ3/α2,
    divergence speed and (with ``hub``: a hub dict or a TOML file's path)
    the ground-resonance margin of ``blades`` blades, updated on every
    change (docs/explore.md). ``kw``: the other keywords of
    :class:`rotormodes.explore.Explorer` (``rpm_max``, ``n_speeds``,
    ``n_modes``). Returns the Panel layout (shown by Jupyter)."""
    import panel as pn

    pn.extension()
    return app(Explorer(self, hub=hub, blades=blades, **kw))


def serve(
    path,
    port=0,
    open_browser=True,
    hub=None,
    blades=None,
    show=print,
):
    """``rotormodes explore FILE``: serves the explorer of the input file
    ``path`` on ``port`` (0: any free port) until interrupted."""
    import panel as pn

    from .io import load

    rotor = load(path)
    ex = Explorer(rotor, hub=hub, blades=blades, source=path)

    def page():
        return app(Explorer(rotor, hub=hub, blades=ex.blades, source=path))

    server = pn.serve(
        {"/": page},
        port=port,
        show=open_browser,
        threaded=False,
        start=False,
        title="rotormodes explorer",
    )
    show(f"rotormodes explorer: http://localhost:{server.port}/ (Ctrl-C stops)", flush=True)
    try:
        server.io_loop.start()
    except KeyboardInterrupt:  # pragma: no cover - interactive
        pass


_core.Rotor.explore = _explore


def _top(header: str) -> str:
    """The top-level table of a TOML header line (``[[retention]]`` →
    ``retention``, ``[blade.uniform]`` → ``blade``)."""
    return header.strip("[] \t").split(".")[0].strip()


def _other_tables(source, skip: set[str]) -> str:
    """The text of the tables of the file ``source`` (None: none) whose
    top-level name is not in ``skip``, in the file's order."""
    if not source:
        return ""
    out, keep = [], False
    for line in pathlib.Path(source).read_text().splitlines(keepends=True):
        s = line.strip()
        if s.startswith("["):
            keep = _top(s.split("#")[0]) not in skip
        if keep:
            out.append(line)
    return "".join(out).strip("\n") + "\n" if out else ""
