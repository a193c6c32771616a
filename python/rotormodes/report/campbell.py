"""Fig. 10: the Campbell diagram of the flexstrap rotor (Case III)."""

from __future__ import annotations

import numpy as np

from .common import Output, case
from .document import Document

#: Progress steps this module takes.
STEPS = 1


def fig10_campbell(out: Output, doc: Document, prog) -> None:
    """Case III's first six modes from 0 to 400 rpm."""
    rpm = np.linspace(0.0, 400.0, 41)
    c = case("III", out.modes).campbell(rpm, n_modes=6)
    prog.step("Fig. 10")
    name = out.csv("fig10_campbell_case_III.csv", *c.rows())
    fig = out.figure(
        "fig10_campbell.png",
        lambda plt: (
            c.plot(
                title="Fig. 10: first six modes vs rpm (Case III, flexstrap)", units="rad/s"
            ).figure
        ),
    )
    lag = c.kind.index("lag 1") if "lag 1" in c.kind else 0
    doc.section(
        "Fig. 10: Campbell diagram of the flexstrap rotor",
        [
            "Case III, 0 to 400 rpm, the first six modes tracked by shape correlation (curves keep "
            "their names through crossings), with per-rev lines. The flexstrap stiffens with the "
            f"blade's tension: the first lag mode rises from "
            f"{c.frequency[0, lag]:.2f} rad/s at rest "
            f"to {c.frequency[-1, lag]:.2f} at 400 rpm. The paper notes a slight fall of first lag "
            "beyond 300 rpm in its Fig. 10; with Table 1's strap ours keeps rising.",
        ],
        fig,
        [name],
    )


#: Adds this module's sections to the document.
add_sections = fig10_campbell
