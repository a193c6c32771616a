"""The HTML report (``rotormodes paper --out DIR``) and the docs site, as a
real browser shows them: headless Chromium (Debian's ``chromium``) loads each
page over a local HTTP server, every ``<img>`` must have loaded
(``complete`` with ``naturalWidth > 0``) and every local link (``href`` /
``src`` to this site, and ``#fragment`` on the page) must resolve; a
screenshot of each index page is written to ``$ROTORMODES_ARTIFACTS``
(``.ci/run`` sets ``ci-artifacts/``).

Without Chromium the tests skip, unless ``ROTORMODES_REQUIRE_BROWSER=1``
(set by ``.ci/run``), which turns the skip into a failure. The docs site is
``$ROTORMODES_DOCS_HTML`` when set, else built here with Sphinx, warnings
as errors."""

from __future__ import annotations

import functools
import html.parser
import http.server
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import threading
import urllib.parse

import pytest
from shared_build import built_once

ROOT = pathlib.Path(__file__).resolve().parent.parent
REQUIRED = os.environ.get("ROTORMODES_REQUIRE_BROWSER") == "1"
CHECK = "__rotormodes_check__"

# Injected before </body> of the page under test: after the load event
# (which waits for every image) it writes what the browser saw into the DOM,
# which --dump-dom then prints.
SCRIPT = (
    """<script>
window.addEventListener("load", () => {
  const imgs = [...document.images].map(i => ({
    src: i.getAttribute("src"), url: i.currentSrc || i.src,
    complete: i.complete, width: i.naturalWidth}));
  const links = [...document.querySelectorAll("a[href], link[href]")]
    .map(a => ({raw: a.getAttribute("href"), url: a.href}));
  const sources = [...document.querySelectorAll("script[src]")]
    .map(s => ({raw: s.getAttribute("src"), url: s.src}));
  const ids = [...document.querySelectorAll("[id]")].map(e => e.id)
    .concat([...document.querySelectorAll("a[name]")].map(e => e.name));
  const out = document.createElement("pre");
  out.id = "@CHECK@";
  out.textContent = JSON.stringify({title: document.title, imgs, links, sources, ids});
  document.body.appendChild(out);
});
</script>"""
).replace("@CHECK@", CHECK)


def chromium() -> str:
    exe = os.environ.get("ROTORMODES_CHROMIUM") or next(
        (p for p in map(shutil.which, ("chromium", "chromium-browser")) if p), None
    )
    if exe is None:
        msg = "no chromium on PATH: `apt-get install -y chromium` (Debian) runs the browser checks"
        if REQUIRED:
            pytest.fail(msg + " (ROTORMODES_REQUIRE_BROWSER=1)")
        pytest.skip(msg)
    return exe


class _Handler(http.server.SimpleHTTPRequestHandler):
    """Serves the site's files; ``?__rotormodes_check__`` on an HTML page
    serves it with the checking script injected."""

    def do_GET(self):  # noqa: N802 (http.server's name)
        url = urllib.parse.urlsplit(self.path)
        if url.query != CHECK:
            return super().do_GET()
        path = pathlib.Path(self.translate_path(url.path))
        text = path.read_text(encoding="utf-8")
        i = text.lower().rfind("</body>")
        assert i >= 0, f"{path}: no </body>"
        body = (text[:i] + SCRIPT + text[i:]).encode()
        self.send_response(200)
        self.send_header("Content-Type", "text/html; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):
        pass


class Site:
    """A directory served on 127.0.0.1 for the lifetime of a fixture."""

    def __init__(self, root: pathlib.Path):
        self.root = root
        handler = functools.partial(_Handler, directory=str(root))
        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.base = f"http://127.0.0.1:{self.server.server_address[1]}/"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.server.shutdown()
        self.server.server_close()

    def local_file(self, url: str) -> pathlib.Path | None:
        """The file a URL of this site names, or None for another site."""
        if not url.startswith(self.base):
            return None
        path = urllib.parse.unquote(urllib.parse.urlsplit(url).path)
        f = self.root / path.lstrip("/")
        return f / "index.html" if path.endswith("/") else f


def run_chromium(args: list[str], profile: pathlib.Path) -> str:
    cmd = [
        chromium(),
        "--headless=new",
        "--no-sandbox",  # CI runs as root
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--no-first-run",
        "--hide-scrollbars",
        f"--user-data-dir={profile}",
        *args,
    ]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, (cmd, p.stderr[-2000:])
    return p.stdout


def browser_view(site: Site, page: str, profile: pathlib.Path) -> dict:
    """What Chromium saw on ``page``: images with their load state, links,
    script sources, element ids."""
    dom = run_chromium(
        ["--virtual-time-budget=10000", "--dump-dom", f"{site.base}{page}?{CHECK}"], profile
    )

    class Find(html.parser.HTMLParser):
        result = None
        inside = False

        def handle_starttag(self, tag, attrs):
            self.inside = tag == "pre" and ("id", CHECK) in attrs

        def handle_data(self, data):
            if self.inside:
                self.result = (self.result or "") + data

        def handle_endtag(self, tag):
            self.inside = False

    f = Find()
    f.feed(dom)
    assert f.result, f"{page}: the checking script did not run (no #{CHECK} in the DOM)"
    return json.loads(f.result)


def assert_nothing_broken(site: Site, page: str, profile: pathlib.Path) -> dict:
    seen = browser_view(site, page, profile)
    broken = [i["src"] for i in seen["imgs"] if not (i["complete"] and i["width"] > 0)]
    assert not broken, f"{page}: images that did not load: {broken}"
    missing = []
    for link in seen["links"] + seen["sources"]:
        url = link["url"]
        f = site.local_file(url)
        if f is None:
            continue
        frag = urllib.parse.urlsplit(url).fragment
        if not f.is_file():
            missing.append(link["raw"])
        elif frag and f == site.local_file(site.base + page) and frag not in seen["ids"]:
            missing.append(link["raw"])
    assert not missing, f"{page}: local links to nothing: {missing}"
    return seen


def screenshot(site: Site, page: str, png: pathlib.Path, profile: pathlib.Path):
    png.parent.mkdir(parents=True, exist_ok=True)
    png.unlink(missing_ok=True)
    run_chromium(["--window-size=1280,2000", f"--screenshot={png}", f"{site.base}{page}"], profile)
    from matplotlib.image import imread

    img = imread(png)
    assert img.shape[:2] == (2000, 1280), img.shape
    # A page that rendered has text and figures on it, not one flat colour.
    colours = {tuple(px) for px in img[::20, ::20, :3].reshape(-1, 3).round(2)}
    assert len(colours) > 10, f"{png}: {len(colours)} colours: a blank page?"


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    d = os.environ.get("ROTORMODES_ARTIFACTS")
    return pathlib.Path(d) if d else tmp_path_factory.mktemp("artifacts")


@pytest.fixture(scope="module")
def profile(tmp_path_factory):
    chromium()
    return tmp_path_factory.mktemp("chromium-profile")


@pytest.fixture(scope="module")
def report_site(paper_report, profile):
    out, _ = paper_report
    site = Site(out)
    yield site
    site.close()


@pytest.fixture(scope="module")
def docs_site(tmp_path_factory):
    built = os.environ.get("ROTORMODES_DOCS_HTML")
    if built:
        out = pathlib.Path(built)
        assert (out / "index.html").is_file(), f"ROTORMODES_DOCS_HTML={built}: no index.html"
    else:
        try:
            import myst_parser  # noqa: F401
            import sphinx  # noqa: F401
        except ImportError:
            msg = "Sphinx or myst-parser missing: pip install '.[docs]'"
            if REQUIRED:
                pytest.fail(msg + " (ROTORMODES_REQUIRE_BROWSER=1)")
            pytest.skip(msg)
        with built_once(tmp_path_factory, "docs-html") as (out, done):
            if not done:
                doctrees = tmp_path_factory.mktemp("doctrees")
                cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html"]
                p = subprocess.run(
                    [*cmd, "-d", str(doctrees), str(ROOT / "docs"), str(out)],
                    capture_output=True,
                    text=True,
                    timeout=600,
                )
                assert p.returncode == 0, p.stderr[-4000:]
    site = Site(out)
    yield site
    site.close()


def test_report_renders_with_every_image_and_link(report_site, profile, artifacts):
    seen = assert_nothing_broken(report_site, "index.html", profile)
    # Every figure of the report is on the page, loaded.
    from rotormodes import report

    loaded = {pathlib.PurePosixPath(i["src"]).name for i in seen["imgs"]}
    assert set(report.FIGURES) <= loaded, set(report.FIGURES) - loaded
    screenshot(report_site, "index.html", artifacts / "report-index.png", profile)


def test_docs_site_renders_with_every_image_and_link(docs_site, profile, artifacts):
    seen = assert_nothing_broken(docs_site, "index.html", profile)
    assert "rotormodes" in seen["title"]
    pages = {
        docs_site.local_file(link["url"]).name
        for link in seen["links"]
        if docs_site.local_file(link["url"])
    }
    for page in ("theory.html", "api.html", "input-format.html", "performance.html"):
        assert page in pages, f"the docs index does not link {page}"
    screenshot(docs_site, "index.html", artifacts / "docs-index.png", profile)


NOTEBOOK_PAGES = [
    "examples/articulated_design_study.html",
    "examples/bearingless_root_study.html",
    "examples/bearingless_design_study.html",
]


@pytest.mark.parametrize(
    "page", ["theory.html", "model-your-own-rotor.html", "api.html", *NOTEBOOK_PAGES]
)
def test_docs_pages_with_figures_render(docs_site, profile, page):
    seen = assert_nothing_broken(docs_site, page, profile)
    if page != "api.html":
        assert seen["imgs"], f"{page}: the page's figure is not on it"
    if page in NOTEBOOK_PAGES:
        # the notebook's saved figures, one per plotting cell, all loaded
        assert len(seen["imgs"]) >= 2 and all(i["complete"] and i["width"] for i in seen["imgs"])


def test_docs_site_has_no_dead_local_link(docs_site):
    # Every page of the site, read as HTML: href/src to a local file must
    # name a file of the site (the browser checks above load three pages).
    class Links(html.parser.HTMLParser):
        def __init__(self):
            super().__init__()
            self.urls = []

        def handle_starttag(self, tag, attrs):
            self.urls += [v for k, v in attrs if k in ("href", "src") and v]

    dead = []
    pages = sorted(docs_site.root.rglob("*.html"))
    assert len(pages) >= 8, pages
    for page in pages:
        p = Links()
        p.feed(page.read_text(encoding="utf-8"))
        for url in p.urls:
            parts = urllib.parse.urlsplit(url)
            if parts.scheme or parts.netloc or not parts.path:
                continue
            target = (page.parent / urllib.parse.unquote(parts.path)).resolve()
            if not target.exists():
                dead.append(f"{page.relative_to(docs_site.root)}: {url}")
    assert not dead, dead


def test_theory_formulas_come_through_as_written(docs_site):
    # docs/theory.md writes its formulas in Unicode, in code spans and code
    # blocks (no TeX): the page must carry them verbatim, not mangled by a
    # math or substitution parser (``|λ|`` is a substitution in reST).
    page = (docs_site.root / "theory.html").read_text(encoding="utf-8")
    text = " ".join(html.unescape(re.sub(r"<[^>]+>", "", page)).split())
    src = (ROOT / "docs" / "theory.md").read_text(encoding="utf-8")
    for formula in ("cos β_nL cosh β_nL = −1", "λ² A + λ B + (C + i D) = 0", "ζ = sin(½ atan η)"):
        assert formula in src, formula
        assert formula in text, formula


def test_the_check_sees_a_broken_image_and_a_dead_link(tmp_path, profile):
    # The negative control: a page with one good and one missing image,
    # then one with a link to a missing file, must fail the check.
    from matplotlib import pyplot as plt

    fig = plt.figure(figsize=(1, 1))
    fig.savefig(tmp_path / "good.png")
    plt.close(fig)
    (tmp_path / "img.html").write_text(
        "<html><head><title>t</title></head><body>"
        "<img src='good.png'><img src='missing.png'></body></html>"
    )
    (tmp_path / "link.html").write_text(
        "<html><body><img src='good.png'><a href='gone.html'>x</a></body></html>"
    )
    site = Site(tmp_path)
    try:
        seen = browser_view(site, "img.html", profile)
        assert [(i["src"], i["width"] > 0) for i in seen["imgs"]] == [
            ("good.png", True),
            ("missing.png", False),
        ]
        with pytest.raises(AssertionError, match="missing.png"):
            assert_nothing_broken(site, "img.html", profile)
        with pytest.raises(AssertionError, match="gone.html"):
            assert_nothing_broken(site, "link.html", profile)
    finally:
        site.close()
