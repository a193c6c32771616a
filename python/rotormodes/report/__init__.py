"""The paper report written by ``rotormodes paper``: the counterparts of the
paper's Figs. 4-11 on its three cases, as PNG figures, CSV curves and an
``index.html`` / ``index.md`` page. Every number comes from the Rust core;
this package only chooses the studies, writes files and draws.

One module per group of figures (:mod:`.cases`, :mod:`.convergence`,
:mod:`.coupling`, :mod:`.campbell`, :mod:`.divergence`, :mod:`.unreproduced`, and
beyond the paper
:mod:`.ground_resonance`, :mod:`.hover`) adds its sections
to one :class:`~.document.Document`, rendered to Markdown and HTML.
"""

from __future__ import annotations

import pathlib
import warnings

from .._output import Progress
from . import (
    campbell,
    cases,
    convergence,
    coupling,
    divergence,
    ground_resonance,
    hover,
    unreproduced,
)
from .common import Output
from .document import Document, to_html, to_markdown

__all__ = ["FIGURES", "write_paper_report"]

#: The groups of studies, in report order.
_MODULES = (
    cases,
    convergence,
    coupling,
    campbell,
    divergence,
    unreproduced,
    ground_resonance,
    hover,
)

#: Files ``rotormodes paper`` promises (figures need matplotlib).
FIGURES = [
    "fig4_convergence.png",
    "fig5_delta3.png",
    "fig6_shapes.png",
    "fig7a_delta3.png",
    "fig7b_delta3.png",
    "fig8_alpha2.png",
    "fig9_lag_sdof.png",
    "fig10_campbell.png",
    "fig11_divergence.png",
    "ground_resonance.png",
    "hover_lag_damping.png",
    "hover_couplings.png",
]


def write_paper_report(out, modes=(4, 4, 2)) -> pathlib.Path:
    """Reruns the paper's studies and writes the report into directory
    ``out``; returns the path of ``index.html`` (``index.md`` beside it).
    ``modes``: cantilever modes per family (lag, flap, torsion)."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    output = Output(out, modes)
    doc = Document(
        "rotormodes: the paper's studies reproduced",
        "rotormodes paper report",
        [
            f"Basis: {output.modes} cantilever modes (lag, flap, torsion) plus the five rigid "
            "root modes, as the paper. SI units; frequencies in rad/s. Each figure's curves are "
            "in the CSV files beside it. The model and the reading of the paper's tables are in "
            "docs/theory.md."
        ],
    )
    steps = sum(m.STEPS for m in _MODULES)
    with Progress(steps, "paper report", "study") as prog, warnings.catch_warnings():
        # Tracked curves that change name along a study (e.g. past a
        # divergence) are expected here; the figures and text show them.
        warnings.simplefilter("ignore", UserWarning)
        for m in _MODULES:
            m.add_sections(output, doc, prog)
    if output.plt is None:
        doc.section(
            "Figures",
            [
                "matplotlib is not installed, so no figures were drawn: "
                "pip install 'rotormodes[plot]'. The CSV files hold every curve."
            ],
        )
    (out / "index.md").write_text(to_markdown(doc))
    (out / "index.html").write_text(to_html(doc))
    return out / "index.html"
