"""The example notebooks (examples/*.ipynb) are kept with their outputs
(the docs site renders them as saved), run top to bottom, and are current:
re-executed, each cell's text outputs (standard output, the plain-text and
HTML results) are the saved ones, numbers to 1e-6 relative, and each cell
draws as many figures. Warnings (standard error) carry the kernel's
temporary file names and are not compared."""

import html.parser
import pathlib
import re

import numpy as np
import pytest

import rotormodes as rm

nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed")
nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed")
pytest.importorskip("ipykernel", reason="ipykernel is not installed")

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
NOTEBOOKS = sorted(EXAMPLES.glob("*.ipynb"))
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def test_the_three_studies_are_there():
    names = {p.stem for p in NOTEBOOKS}
    assert {
        "articulated_design_study",
        "bearingless_root_study",
        "bearingless_design_study",
    } <= names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_saved_with_its_outputs(path):
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    # run in order, top to bottom, once
    assert [c.execution_count for c in code] == list(range(1, len(code) + 1)), path.name
    assert not any(o.output_type == "error" for c in code for o in c.outputs)
    assert sum("image/png" in o.get("data", {}) for c in code for o in c.outputs) >= 2


def text_outputs(cell):
    """A cell's compared outputs: its standard output (all of it, however
    the kernel split it into messages), then (kind, text) of its plain-text
    and HTML results; and its number of figures."""
    stdout, out, figures = "", [], 0
    for o in cell.outputs:
        if o.output_type == "stream" and o.name == "stdout":
            stdout += o.text
        elif o.output_type in ("execute_result", "display_data"):
            data = o.get("data", {})
            figures += "image/png" in data
            for kind in ("text/plain", "text/html"):
                if kind in data:
                    text = data[kind]
                    out.append((kind, "".join(text) if isinstance(text, list) else text))
    return [("stdout", stdout), *out], figures


def same_text(saved, now):
    """Equal but for the numbers' last digits (1e-6 relative, 1e-9 absolute)."""
    if NUMBER.sub("#", saved) != NUMBER.sub("#", now):
        return False
    a = [float(x) for x in NUMBER.findall(saved)]
    b = [float(x) for x in NUMBER.findall(now)]
    return np.allclose(a, b, rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_outputs_are_current(path, tmp_path):
    saved = nbformat.read(path, as_version=4)
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    ).execute()
    for i, (old, new) in enumerate(zip(saved.cells, nb.cells, strict=True)):
        if old.cell_type != "code":
            continue
        (t0, f0), (t1, f1) = text_outputs(old), text_outputs(new)
        assert f0 == f1, f"{path.name}, cell {i}: {f1} figures now, {f0} saved"
        assert [k for k, _ in t0] == [k for k, _ in t1], f"{path.name}, cell {i}"
        for (kind, a), (_, b) in zip(t0, t1, strict=True):
            assert same_text(a, b), f"{path.name}, cell {i} ({kind}) is stale:\n{a}\n---\n{b}"
    html = [
        o["data"]["text/html"]
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if "data" in o and "text/html" in o["data"]
    ]
    # The modes, the Campbell diagram and the sweeps each display as a table.
    assert sum("<table>" in h for h in html) >= 2


class _Cells(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self._in = [], False

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self.rows.append([])
        self._in = tag in ("td", "th")

    def handle_endtag(self, tag):
        self._in = False

    def handle_data(self, data):
        if self._in:
            self.rows[-1].append(data)


def cells(text):
    p = _Cells()
    p.feed(text)
    return p.rows


def test_modes_html_holds_the_modes():
    modes = rm.paper.case("I").modes(rpm=286.0)
    rows = cells(modes._repr_html_())
    assert rows[0][:3] == ["#", "mode", "frequency (rad/s)"]
    body = rows[1:]
    assert [r[1] for r in body] == modes.labels
    np.testing.assert_allclose([float(r[2]) for r in body], modes.frequency, atol=5e-5)
    np.testing.assert_allclose([float(r[4]) for r in body], modes.per_rev, atol=5e-4)


def test_campbell_and_sweep_html_hold_their_arrays():
    rotor = rm.paper.case("I")
    c = rotor.campbell(rpm=np.linspace(100, 300, 5), n_modes=3)
    rows = cells(c._repr_html_())
    assert rows[0] == ["rpm"] + [f"{k} (rad/s)" for k in c.kind] + [f"{k} ζ" for k in c.kind]
    got = np.array([[float(x) for x in r[1:4]] for r in rows[1:]])
    np.testing.assert_allclose(got, c.frequency, atol=5e-5)
    s = rotor.sweep("k_c", [1e6, 2e6], rpm=286.0, n_modes=2)
    rows = cells(s._repr_html_())
    assert [float(r[0]) for r in rows[1:]] == [1e6, 2e6]
    got = np.array([[float(x) for x in r[1:3]] for r in rows[1:]])
    np.testing.assert_allclose(got, s.frequency, atol=5e-5)
    s2 = rotor.sweep(
        "k_c", [1e6, 2e6], rpm=286.0, n_modes=2, parameter2="delta3_deg", values2=[0.0, 10.0]
    )
    assert "delta3_deg = 0 (of 2 values)" in s2._repr_html_()


def test_a_stale_output_is_seen():
    assert same_text("lag 1: 28.502 rad/s, 0.680/rev", "lag 1: 28.5020000001 rad/s, 0.680/rev")
    assert not same_text("lag 1: 28.502 rad/s", "lag 1: 28.503 rad/s")
    assert not same_text("lag 1: 28.502 rad/s", "flap 1: 28.502 rad/s")
