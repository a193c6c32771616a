"""Figures a design review can use: image tests over every figure kind
(Campbell in each unit, with and without the damping panel; sweeps on a
linear and a log axis; Coleman; mode shapes) on the paper's
Cases I-III and the bearingless example.

The checks measure the drawn figure with matplotlib's renderer (the text
boxes of ``Text.get_window_extent``, the lines' paths in display
coordinates), not the plotting code's own bookkeeping:

- no text's box overlaps another's (titles, axis and tick labels,
  annotations, legend texts);
- no curve (a labelled line: a mode) passes through a label inside the
  axes (per-rev, operating-speed and hub labels);
- every legend lies outside every axes;
- the damping panel has its own legend.

The veering marker is checked against the modes' own solves: where the
lower branch's lag energy share crosses one half.
"""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import pytest

import rotormodes as rm
from rotormodes import plot
from rotormodes.io import load_example

plt = pytest.importorskip("matplotlib.pyplot")


def _quiet(f, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*a, **k)


def _in_view(axis, tick):
    lo, hi = sorted(axis.get_view_interval())
    loc = tick.get_loc()
    return lo - 1e-9 * max(1.0, abs(lo)) <= loc <= hi + 1e-9 * max(1.0, abs(hi))


def texts(fig):
    """``(name, Text)`` of every text the figure draws."""
    out = []
    for t in fig.texts:
        out.append(("figure", t))
    for ax in fig.axes:
        out += [("title", ax.title), ("xlabel", ax.xaxis.label), ("ylabel", ax.yaxis.label)]
        for axis in (ax.xaxis, ax.yaxis):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                if _in_view(axis, tick):
                    out += [("tick", tick.label1), ("tick", tick.label2)]
        out += [("annotation", t) for t in ax.texts]
        leg = ax.get_legend()
        if leg is not None:
            out += [("legend", t) for t in leg.get_texts()]
            out.append(("legend title", leg.get_title()))
    return [(n, t) for n, t in out if t.get_visible() and t.get_text().strip()]


def check(fig):
    """Fail when text overlaps text, a curve covers a label, or a legend
    covers an axes."""
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [(n, t, t.get_window_extent(r)) for n, t in texts(fig)]
    for (n1, t1, b1), (n2, t2, b2) in itertools.combinations(boxes, 2):
        # boxes that merely touch (a shared edge pixel) are not an overlap
        inter = b1.intersection(b1, b2) if b1.overlaps(b2) else None
        if inter is not None and inter.width > 0.5 and inter.height > 0.5:
            pytest.fail(f"{n1} {t1.get_text()!r} overlaps {n2} {t2.get_text()!r}")
    for ax in fig.axes:
        curves = [ln for ln in ax.lines if not ln.get_label().startswith("_")]
        paths = plot._line_paths(curves)
        for t in ax.texts:
            if t.get_visible() and plot.crosses(t.get_window_extent(r), paths):
                pytest.fail(f"a curve covers the label {t.get_text()!r}")
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is None:
            continue
        lb = leg.get_window_extent(r)
        for other in fig.axes:
            ob = other.get_window_extent(r)
            if lb.overlaps(ob) and lb.intersection(lb, ob).width > 0.5:
                pytest.fail(f"the legend of {ax.get_ylabel()!r} covers {other.get_ylabel()!r}")


ROTORS = {
    "I": lambda: rm.paper.case("I"),
    "II": lambda: load_example("II"),
    "III": lambda: load_example("III"),
    "bearingless": lambda: load_example("bearingless"),
}


@pytest.fixture(scope="module", params=sorted(ROTORS))
def campbell(request):
    rotor = ROTORS[request.param]()
    op = rotor.operating["rpm"] or 300.0
    c = _quiet(rotor.campbell, np.linspace(0, 1.4 * op, 29), n_modes=6, operating_rpm=op)
    return request.param, rotor, c


@pytest.mark.parametrize("units", [None, "rad/s", "Hz"])
@pytest.mark.parametrize("damping", [False, True])
def test_campbell_figures(campbell, units, damping):
    name, rotor, c = campbell
    ax = c.plot(units=units, damping=damping, blades=4, title=f"Case {name}")
    fig = ax.figure
    check(fig)
    # per rev by default: the operating speed is set, so the low modes spread
    want = "per rev" if units is None else units
    assert want in ax.get_ylabel()
    # every per-rev line in view has its label
    labels = {t.get_gid() for t in ax.texts}
    top = ax.get_ylim()[1]
    for n in range(1, 7):
        line = next(ln for ln in ax.lines if ln.get_gid() == f"per-rev-{n}")
        if np.nanmax(line.get_ydata()) > 0.05 * top:
            assert f"per-rev-label-{n}" in labels, n
    assert "operating-label" in labels
    # the blade-count line is emphasized
    lw = {ln.get_gid(): ln.get_linewidth() for ln in ax.lines if ln.get_gid()}
    assert lw["per-rev-4"] > lw["per-rev-3"]
    if damping:
        leg = fig.axes[1].get_legend()
        assert leg is not None
        assert [t.get_text() for t in leg.get_texts()] == c.labels
    plt.close(fig)


def test_blade_count_checked_and_its_line_drawn_past_six(campbell):
    _, _, c = campbell
    ax = c.plot(blades=7)
    lw = {ln.get_gid(): ln.get_linewidth() for ln in ax.lines if ln.get_gid()}
    assert lw["per-rev-7"] > lw["per-rev-6"]
    plt.close(ax.figure)
    for bad, cls in ((0, rm.InputError), (-2, rm.InputError), ("x", rm.InputTypeError)):
        with pytest.raises(cls, match="blades") as e:
            c.plot(blades=bad)
        assert e.value.field == "blades"
    with pytest.raises(rm.InputTypeError, match="blades"):
        c.plot(blades=2.5)
    plt.close("all")


def test_veering_marked_where_the_branches_exchange_character():
    from test_campbell import _twisted_blade

    rotor = rm.Rotor(_twisted_blade())
    fine_rpm = np.linspace(60, 150, 181)
    share = np.array([rotor.modes(rpm=r).energy_fractions[0, 0] for r in fine_rpm])
    # the reference: where the lower branch's lag share crosses one half
    k = int(np.nonzero(share > 0.5)[0][0])
    cross = np.interp(0.5, share[k - 1 : k + 1], fine_rpm[k - 1 : k + 1])
    c = _quiet(rotor.campbell, np.linspace(60, 150, 10), n_modes=2)
    ax = c.plot(units="rad/s")
    marks = [ln for ln in ax.lines if ln.get_gid() == "veerings"]
    assert marks, c.kind_at
    xs = marks[0].get_xdata()
    step = 10.0  # the diagram's spacing
    assert np.all(np.abs(xs - cross) <= step), (xs, cross)
    assert "veering" in [t.get_text() for t in ax.get_legend().get_texts()][-1]
    check(ax.figure)
    plt.close(ax.figure)


def test_one_collected_warning_for_name_changes():
    rotor = load_example("II")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        c = rotor.campbell(np.linspace(0, 400, 21), n_modes=6)
    names = [x for x in w if "change" in str(x.message)]
    assert len(c.warnings) >= 2 and len(names) == 1
    msg = str(names[0].message)
    assert msg.startswith(f"{len(c.warnings)} curves change name")
    assert all(n in msg for n in c.warnings)


@pytest.mark.parametrize("case", ["II", "bearingless"])
def test_sweep_figures_log_axis_and_damping_panel(case):
    rotor = load_example(case)
    name = "lag_snubber.k_sxi" if case == "II" else "snubber_damper.k"
    base = float(rotor.retention.params[name])
    values = np.geomspace(base / 10, base * 10, 9)
    s = _quiet(rotor.sweep, name, values, n_modes=5)
    ax = s.plot()
    fig = ax.figure
    assert ax.get_xscale() == "log" and len(fig.axes) == 2
    assert fig.axes[1].get_ylabel() == "damping ratio" and fig.axes[1].get_legend()
    check(fig)
    plt.close(fig)
    lin = _quiet(rotor.sweep, name, np.linspace(base / 2, base * 2, 7), n_modes=5)
    ax = lin.plot()
    assert ax.get_xscale() == "linear"
    check(ax.figure)
    plt.close(ax.figure)


def test_log_spacing_rule():
    assert plot.log_spaced(np.geomspace(1e3, 1e6, 7))
    assert not plot.log_spaced(np.linspace(1e3, 1e6, 7))
    assert not plot.log_spaced(np.geomspace(1.0, 5.0, 7))  # under a decade
    assert not plot.log_spaced([-1.0, 1.0, 10.0])


def test_coleman_figure_hub_labels_apart():
    from rotormodes.ground_resonance import worked_example

    ex = worked_example(modes=(4, 4, 2), rpm=np.linspace(0, 400, 41))
    for c in (ex["without"], ex["table1"]):
        ax = c.plot(title="Coleman")
        fig = ax.figure
        hub = [t for t in ax.texts if t.get_gid() == "hub-label"]
        assert hub
        check(fig)
        assert fig.axes[1].get_legend() is not None
        plt.close(fig)


@pytest.mark.parametrize("case", ["II", "bearingless"])
def test_shape_figures(case):
    rotor = load_example(case)
    m = rotor.modes(rpm=rotor.operating["rpm"] or 300.0)
    fig = m.plot_shapes()
    check(fig)
    plt.close(fig)


def _cli(*args):
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", *args], capture_output=True, text=True
    )


def test_cli_sweep_prints_the_table_with_plot_on_a_log_axis(tmp_path):
    png = tmp_path / "s.png"
    p = _cli(
        "sweep", "--case", "II", "--param", "lag_snubber.k_sxi",
        "--values", "log:1e4:1e6:5", "--n-modes", "3", "--plot", str(png),
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    assert png.stat().st_size > 10_000
    lines = p.stdout.splitlines()
    assert lines[0] == "frequency (rad/s) and damping ratio"
    rotor = load_example("II")
    s = _quiet(rotor.sweep, "lag_snubber.k_sxi", np.geomspace(1e4, 1e6, 5), n_modes=3)
    assert plot.log_spaced(s.values)
    # the printed lag 1 frequencies are the sweep's
    body = [ln.split() for ln in lines[2:] if ln.strip()]
    assert len(body) == 5
    got = np.array([float(r[1]) for r in body])
    np.testing.assert_allclose(got, s.frequency[:, 0], rtol=1e-4)


def test_cli_campbell_one_collected_note(tmp_path):
    png = tmp_path / "c.png"
    p = _cli(
        "campbell", "--case", "II", "--rpm", "0:400:21", "--n-modes", "6",
        "--plot", str(png), "--blades", "4",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    assert p.stderr.count("note:") == 1 and "curves change name" in p.stderr
    assert "curves named at" in p.stdout  # the table, with --plot too


def test_hover_damping_figure():
    rotor = load_example("bearingless")
    air = rm.Aerodynamics(blades=4, chord=0.3, root_cutout=1.0)
    s = _quiet(rotor.hover_stability, 400.0, np.linspace(0.0, 12.0, 5), air)
    ax = s.plot(title="hover, 400 rpm")
    check(ax.figure)
    plt.close(ax.figure)
