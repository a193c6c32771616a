"""The explorer's page: the Panel layout around an
:class:`~rotormodes.explore.Explorer` (sliders and entries for the design
parameters, the Campbell and damping plots, the mode table and the summary,
refreshed on every change), served by :func:`serve` or shown in a notebook
by ``rotor.explore()``. Re-exported by :mod:`rotormodes.explore`."""

from __future__ import annotations

import pathlib
from typing import TYPE_CHECKING

import numpy as np

from . import _core

if TYPE_CHECKING:
    from .explore import Explorer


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


def notebook(rotor, hub=None, blades=None, **kw):
    """``Rotor.explore``: the design explorer of ``rotor`` in a notebook
    (sliders for every design parameter and the figures and tables they
    update, docs/explore.md), with ``hub``, ``blades`` and the other
    keywords ``kw`` of :class:`rotormodes.explore.Explorer`. Returns the
    Panel layout (shown by Jupyter)."""
    import panel as pn

    from .explore import Explorer

    pn.extension()
    return app(Explorer(rotor, hub=hub, blades=blades, **kw))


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

    from .explore import Explorer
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
