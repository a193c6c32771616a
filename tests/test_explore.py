"""The design explorer (``rotormodes explore``, ``rotor.explore()``): its state
and computations against the rotor's own solves, the TOML it saves, and the
page in a real headless browser (Debian's ``chromium`` driven through
``chromium-driver`` by Selenium): load the page, move a slider, and check
that the mode table shows what ``Rotor.modes`` gives for the new value.

Without Chromium, its driver or Selenium the browser test skips, unless
``ROTORMODES_REQUIRE_BROWSER=1`` (set by ``.ci/run``), which turns the skip
into a failure."""

from __future__ import annotations

import os
import pathlib
import shutil
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.explore import Explorer, mode_rows, parameter_range
from rotormodes.ground_resonance import EXAMPLE_HUB, GroundResonance
from rotormodes.io import example_path, load, load_example

REQUIRED = os.environ.get("ROTORMODES_REQUIRE_BROWSER") == "1"
ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_every_design_parameter_has_a_slider():
    for case in ("I", "II", "III", "bearingless"):
        rotor = load_example(case)
        ex = Explorer(rotor)
        params = rotor.retention.params
        for name, value in params.items():
            if name in ex.parameters or not np.isfinite(value) or name.endswith(("dx", "dy", "dz")):
                continue
            # a short name left out is an alias of a part's qualified one
            assert any(n.endswith("." + name) and params[n] == value for n in params), name
        assert {"rpm", "collective_deg", "coning_deg"} <= set(ex.parameters)


def test_slider_ranges_follow_the_declared_kind():
    k = parameter_range("pitch_link.k_c", 1.5e6)
    assert k.log and k.lo == pytest.approx(1.5e5) and k.hi == pytest.approx(1.5e7)
    assert 1.5e6 in k.options and k.options[k.index()] == 1.5e6
    assert np.allclose(np.diff(np.log(k.options[:20])), np.log(10) / 20)
    c = parameter_range("snubber_flap.c", 0.0)
    assert c.log and c.options[0] == 0.0 and c.index() == 0
    d = parameter_range("pitch_link.delta3_deg", 10.0)
    assert not d.log and (d.lo, d.hi) == (-20.0, 40.0)
    h = parameter_range("pitch_link.hinge", -0.7)
    assert not h.log and h.lo < -0.7 < h.hi
    assert not parameter_range("snubber_damper.loss_factor", 0.5).log


def test_slider_ranges_follow_the_declared_units():
    # The units come from the elements' declarations (docs/input-format.md's
    # table): a flexbeam's mass and inertias never go below zero, a pitch
    # link's rate is on a log scale, an angle moves by degrees.
    rotor = load(example_path("bearingless"))
    units = rotor.retention.param_units
    assert units["pitch_link.k_c"] == "N/m" and units["pitch_link.delta3_deg"] == "deg"
    ex = Explorer(rotor)
    for name, p in ex.parameters.items():
        if units.get(name, "").startswith("kg"):
            assert p.lo >= 0.0, (name, p)
    assert ex.parameters["pitch_link.k_c"].log
    d = ex.parameters["pitch_link.delta3_deg"]
    assert not d.log and d.hi - d.lo == 60.0


def test_compute_is_the_rotors_own_solve():
    rotor = load_example("bearingless")
    ex = Explorer(rotor, n_speeds=9)
    ex.set("snubber_damper.k", 3.0e5)
    ex.set("collective_deg", 4.0)
    out = ex.compute()
    ref = rotor.with_params(**{"snubber_damper.k": 3.0e5}).modes(rpm=400.0, collective_deg=4.0)
    rows = out["rows"]
    assert [r["mode"] for r in rows] == ref.labels[: len(rows)]
    got = np.array([float(r["frequency (rad/s)"]) for r in rows])
    np.testing.assert_allclose(got, ref.frequency[: len(rows)], atol=5e-4)
    zeta = np.array([float(r["damping ratio"]) for r in rows])
    np.testing.assert_allclose(zeta, ref.damping_ratio[: len(rows)], atol=5e-5)
    assert out["campbell"].operating_rpm == 400.0
    with pytest.raises(rm.InputError, match="name"):
        ex.set("no_such", 1.0)


def test_ground_resonance_margin_is_the_coleman_diagrams():
    rotor = load_example("II")
    ex = Explorer(rotor, hub=EXAMPLE_HUB, blades=4, n_speeds=9)
    g = ex.compute()["ground_resonance"]
    speeds = np.linspace(0, ex.rpm_max, 9)[1:]
    c = GroundResonance(rotor, 4, EXAMPLE_HUB).coleman(speeds)
    assert g["least_damping_ratio"] == pytest.approx(np.nanmin(c.damping_ratio), abs=1e-12)
    assert g["bands"] == c.bands


def test_save_writes_the_design_as_toml(tmp_path):
    ex = Explorer(load(example_path("bearingless")))
    ex.set("pitch_link.k_c", 2.0e6)
    ex.set("rpm", 380.0)
    path = ex.save(tmp_path / "d.toml")
    back = load(path)
    assert back.retention.params["pitch_link.k_c"] == 2.0e6
    assert back.operating == {"rpm": 380.0, "collective_deg": 6.0, "coning_deg": 0.0}
    m0 = ex.rotor().modes(rpm=380.0, collective_deg=6.0)
    np.testing.assert_allclose(back.modes(rpm=380.0).frequency, m0.frequency, rtol=1e-12)


def test_save_keeps_the_source_files_other_tables(tmp_path):
    # The rotor's TOML holds no [aerodynamics]; the saved design keeps the
    # source file's, so its blade count and hover inputs survive a reload.
    tomllib = pytest.importorskip("tomllib")
    src = example_path("bearingless")
    ex = Explorer(load(src), source=src)
    ex.set("pitch_link.k_c", 2.0e6)
    saved = tomllib.loads(ex.save(tmp_path / "d.toml").read_text())
    original = tomllib.loads(pathlib.Path(src).read_text())
    assert saved["aerodynamics"] == original["aerodynamics"]
    assert Explorer(load(tmp_path / "d.toml"), source=tmp_path / "d.toml").blades == ex.blades


def test_mode_rows_format():
    m = rm.paper.case("II").modes(rpm=286.0)
    rows = mode_rows(m, 3)
    assert rows[0]["frequency (rad/s)"] == f"{m.frequency[0]:.3f}"
    assert rows[0]["per rev"] == f"{m.per_rev[0]:.3f}"
    assert all(r["stability"] == "stable" for r in rows)
    assert all(not r["damping ratio"].startswith("-0.0000") for r in rows)


def test_cli_options(tmp_path):
    p = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", "explore", "--help"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0
    for opt in ("--port", "--no-browser", "--hub", "--blades"):
        assert opt in p.stdout
    p = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", "explore", "x.toml", "--port", "-3"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and "--port" in p.stderr


def test_notebook_explore_returns_a_panel_layout():
    pn = pytest.importorskip("panel")
    page = load_example("II").explore(hub=EXAMPLE_HUB, blades=4)
    assert isinstance(page, pn.layout.Panel)
    assert page._rotormodes_explorer.hub == EXAMPLE_HUB


# --- the page in a real browser -------------------------------------------

DEEP = """
const sel = arguments[0]; const out = [];
function walk(root) {
  root.querySelectorAll(sel).forEach(e => out.push(e));
  root.querySelectorAll('*').forEach(e => { if (e.shadowRoot) walk(e.shadowRoot); });
}
walk(document); return out;
"""


def _driver():
    missing = [
        what
        for what, ok in (
            ("chromium", shutil.which("chromium")),
            ("chromium-driver", shutil.which("chromedriver")),
        )
        if not ok
    ]
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.options import Options
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        missing.append("selenium")
    if missing:
        msg = f"the browser test needs {', '.join(missing)}"
        if REQUIRED:
            pytest.fail(msg + " (ROTORMODES_REQUIRE_BROWSER=1)")
        pytest.skip(msg)
    o = Options()
    o.binary_location = shutil.which("chromium")
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"):
        o.add_argument(a)
    return webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=o)


def _wait(f, timeout=60.0, step=0.05):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = f()
        if v:
            return v
        time.sleep(step)
    raise AssertionError("timed out")


TABLE = (
    DEEP.replace("walk(document); return out;", "walk(document);")
    + """
if (!out.length) return null;
return [...out[0].querySelectorAll("tbody tr")].map(
  r => [...r.querySelectorAll("td")].map(c => c.textContent));
"""
)


WALK = """
const out = [];
function walk(root) {
  root.querySelectorAll('*').forEach(e => { out.push(e); if (e.shadowRoot) walk(e.shadowRoot); });
}
walk(document);
"""
# The entries' <input>s, in the page's order.
ENTRIES = (
    WALK
    + """
return out.filter(e => e.classList && e.classList.contains("rotormodes-entry"))
  .map(e => (e.shadowRoot || e).querySelector("input"));
"""
)
# Clicks the button whose text is arguments[0].
BUTTON = (
    WALK
    + """
const b = out.filter(e => e.tagName === "BUTTON" && e.textContent.trim() === arguments[0]);
b[0].click(); return b.length;
"""
)


def _table(driver):
    """The mode table's cells, read in one script (the table is replaced
    whole on every change)."""
    return driver.execute_script(TABLE, "#rotormodes-modes")


def test_browser_slider_moves_the_mode_table(tmp_path):
    from rotormodes.cli_explore import free_port

    driver = _driver()
    from selenium.webdriver.common.keys import Keys

    port = free_port()
    log = open(tmp_path / "server.log", "w+")  # closed below
    server = subprocess.Popen(
        [
            sys.executable, "-m", "rotormodes.cli", "explore",
            str(example_path("II")), "--port", str(port), "--no-browser",
        ],
        cwd=tmp_path,
        stdout=log,
        stderr=subprocess.STDOUT,
        text=True,
    )  # fmt: skip
    try:
        url = f"http://localhost:{port}/"

        def up():
            # listening (a page request builds a whole session: not polled)
            if server.poll() is not None:
                return True
            try:
                socket.create_connection(("localhost", port), timeout=1).close()
                return True
            except OSError:
                return False

        try:
            _wait(up, timeout=120)
        except AssertionError:
            server.terminate()
            log.seek(0)
            raise AssertionError("the explorer did not start:\n" + log.read()) from None
        assert server.poll() is None, (tmp_path / "server.log").read_text()
        driver.get(url)
        rotor = load_example("II")
        ex = Explorer(rotor)
        names = list(ex.parameters)
        name = "lag_snubber.k_sxi"
        p = ex.parameters[name]
        before = _wait(lambda: _table(driver))
        ref0 = rotor.modes(rpm=286.0)
        assert [float(r[1]) for r in before] == [
            float(f"{w:.3f}") for w in ref0.frequency[: len(before)]
        ]
        handles = driver.execute_script(DEEP, ".noUi-handle")
        assert len(handles) == len(names)
        handles[names.index(name)].send_keys(Keys.ARROW_RIGHT)
        after = _wait(lambda: (t := _table(driver)) and t != before and t)
        new = p.options[p.index() + 1]
        ref = rotor.with_params(**{name: new}).modes(rpm=286.0)
        assert [r[0] for r in after] == ref.labels[: len(after)]
        assert [r[1] for r in after] == [f"{w:.3f}" for w in ref.frequency[: len(after)]]
        assert [r[2] for r in after] == [f"{x:.3f}" for x in ref.per_rev[: len(after)]]
        zeta = np.array([float(r[3]) for r in after])
        np.testing.assert_allclose(zeta, ref.damping_ratio[: len(after)], atol=5e-5)
        # an entry takes any value; the table follows it too
        entries = driver.execute_script(ENTRIES)
        logs = [n for n in names if ex.parameters[n].log]
        assert len(entries) == len(logs)
        box = entries[logs.index(name)]
        box.click()
        box.send_keys(Keys.END, *[Keys.BACKSPACE] * 24, "123456", Keys.ENTER)
        typed = _wait(lambda: (t := _table(driver)) and t != after and t)
        ref = rotor.with_params(**{name: 123456.0}).modes(rpm=286.0)
        assert [r[1] for r in typed] == [f"{w:.3f}" for w in ref.frequency[: len(typed)]]
        # "Save" writes the design as it stands, as TOML
        driver.execute_script(BUTTON, "Save")
        saved = tmp_path / "case_II-explored.toml"
        _wait(lambda: saved.exists() and saved.stat().st_size > 0)
        back = load(saved)
        assert back.retention.params[name] == 123456.0
        np.testing.assert_allclose(back.modes(rpm=286.0).frequency, ref.frequency, rtol=1e-12)
        shot = os.environ.get("ROTORMODES_ARTIFACTS")
        if shot:
            pathlib.Path(shot).mkdir(parents=True, exist_ok=True)
            driver.save_screenshot(str(pathlib.Path(shot) / "explore.png"))
    finally:
        driver.quit()
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:  # busy serving: no graceful stop
            server.kill()
            server.wait(timeout=10)
        log.close()


def test_hub_from_a_file_and_blades_checked(tmp_path):
    hub = tmp_path / "hub.toml"
    hub.write_text("[hub]\n" + "".join(f"{k} = {v!r}\n" for k, v in EXAMPLE_HUB.items()))
    ex = Explorer(load_example("II"), hub=hub, blades=4)
    assert ex.hub == pytest.approx(EXAMPLE_HUB)
    with pytest.raises(rm.InputError, match="blades"):
        Explorer(load_example("II"), hub=hub, blades=2)
    # the blade count defaults to the file's [aerodynamics] blades
    five = tmp_path / "five.toml"
    five.write_text(example_path("bearingless").read_text().replace("blades = 4", "blades = 5"))
    assert Explorer(load(five), source=five).blades == 5
