"""Sphinx configuration: the API reference (autodoc + napoleon, from the
installed package's docstrings) and the Markdown pages (myst-parser).

Build: ``python -m sphinx -W --keep-going -b html docs docs/_build/html``
with the package and the ``docs`` extra installed (README, "The docs site")."""

import rotormodes

project = "rotormodes"
author = "rotormodes developers"
copyright = "rotormodes developers"
release = rotormodes.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "myst_parser",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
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
napoleon_google_docstring = False
napoleon_numpy_docstring = True

html_theme = "alabaster"
html_title = f"rotormodes {release}"
html_static_path: list[str] = []
