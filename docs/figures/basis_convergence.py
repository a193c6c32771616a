"""Draws the convergence figure of docs/theory.md §2 ("The enriched basis").

Worst relative error of the first six natural frequencies of paper Cases
I-III at 286 rpm against a converged (30, 30, 20) cantilever basis, for the
cantilever basis and the enriched basis (its default reference speed), at
the mode counts of the tables of "Accuracy of the basis".

Run ``python docs/figures/basis_convergence.py`` to rewrite
``docs/basis-convergence.png``; ``main(path)`` writes it anywhere.
"""

from __future__ import annotations

import pathlib
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rotormodes as rm  # noqa: E402

RPM = 286.0
CONVERGED = (30, 30, 20)
SPLITS = {
    "cantilever": [(4, 4, 2), (5, 6, 2), (6, 6, 3), (6, 7, 2), (8, 8, 4), (10, 10, 5), (14, 14, 7)],
    "enriched": [(4, 4, 2), (4, 5, 2), (5, 6, 2), (6, 7, 2), (7, 8, 3), (8, 8, 4), (10, 10, 5)],
}
CASES = ("I", "II", "III")


def errors(case: str, basis: str) -> tuple[list[int], list[float]]:
    """``N`` and the worst relative error of the first six frequencies."""
    ref = rm.paper.case(case, modes=CONVERGED).modes(rpm=RPM).frequency[:6]
    ns, errs = [], []
    for modes in SPLITS[basis]:
        rotor = rm.paper.case(case, modes=modes)
        blade = rotor.blade.with_basis(basis)
        f = rm.Rotor(blade, rotor.retention).modes(rpm=RPM).frequency[:6]
        ns.append(5 + sum(modes))
        errs.append(float(np.max(np.abs(f / ref - 1))))
    return ns, errs


def main(path: pathlib.Path) -> None:
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    colors = dict(zip(CASES, ("C0", "C1", "C2"), strict=True))
    styles = (("cantilever", dict(ls="--", marker="o")), ("enriched", dict(ls="-", marker="s")))
    for basis, style in styles:
        for case in CASES:
            ns, errs = errors(case, basis)
            ax.semilogy(ns, errs, color=colors[case], ms=7, label=f"{basis}, Case {case}", **style)
    ax.axhline(1e-4, color="grey", lw=0.8)
    ax.set_xlabel("N (generalized coordinates)")
    ax.set_ylabel("worst relative error, first six frequencies")
    ax.set_title(f"{RPM:g} rpm, against the {CONVERGED} cantilever basis")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(ncol=2, fontsize=7.5)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    default = pathlib.Path(__file__).parents[1] / "basis-convergence.png"
    main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else default)
