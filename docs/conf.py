"""Sphinx configuration: the API reference (autodoc + napoleon, from the
installed package's docstrings), the Markdown pages and the example
notebooks with their saved outputs (myst-nb, which brings myst-parser).

Build: ``python -m sphinx -W --keep-going -b html docs docs/_build/html``
with the package and the ``docs`` extra installed (README, "The docs site")."""

import pathlib
import re

import rotormodes

# The example notebooks (examples/*.ipynb) are rendered as saved, outputs
# and all (tests/test_notebooks.py keeps them current): copied into
# docs/examples/ at each build, their links to ../docs/PAGE.md made links
# to the site's pages.
_HERE = pathlib.Path(__file__).resolve().parent
_NOTEBOOKS = _HERE / "examples"
_NOTEBOOKS.mkdir(exist_ok=True)
for _nb in sorted((_HERE.parent / "examples").glob("*.ipynb")):
    _text = re.sub(r"\]\(\.\./docs/", "](../", _nb.read_text())
    _target = _NOTEBOOKS / _nb.name
    if not _target.exists() or _target.read_text() != _text:
        _target.write_text(_text)

project = "rotormodes"
author = "rotormodes developers"
copyright = "rotormodes developers"
release = rotormodes.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "myst_nb",
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
# The notebooks are shown with the outputs they were saved with.
nb_execution_mode = "off"
root_doc = "index"
exclude_patterns = ["_build", "figures/*.py"]

# The Markdown pages write their formulas as Unicode in code spans and code
# blocks; $...$ / $$...$$ and amsmath environments render through MathJax
# where a page uses them.
myst_enable_extensions = ["dollarmath", "amsmath"]
# Links such as theory.md#7-ground-resonance-srcground_resonancers.
myst_heading_anchors = 3

# Docstrings (Python and the Rust `///` comments of the extension module)
# write code in single backticks, as Markdown does.
default_role = "literal"

autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "signature"
autoclass_content = "both"
# "Args:" sections (the Rust `///` comments and the Python docstrings).
napoleon_google_docstring = True
napoleon_numpy_docstring = True

html_theme = "alabaster"
# Wide enough for the theory page's formula blocks.
html_theme_options = {"page_width": "1200px", "sidebar_width": "240px"}
html_title = f"rotormodes {release}"
html_static_path: list[str] = []


_ORIGINAL: dict[str, list[str]] = {}


def _keep(app, what, name, obj, options, lines):
    _ORIGINAL[name] = list(lines)


def _restore_properties(app, what, name, obj, options, lines):
    # napoleon reads a property's (or getter's) first line "text: more" as "type: text";
    # a property's docstring is prose here, so it is kept as written.
    if what in ("property", "attribute") and name in _ORIGINAL:
        lines[:] = _ORIGINAL[name]


def setup(app):
    app.connect("autodoc-process-docstring", _keep, priority=100)
    app.connect("autodoc-process-docstring", _restore_properties, priority=900)
