"""Fig. 4: convergence with the number of cantilever modes; the paper's
cases with both bases (docs/theory.md §2)."""

from __future__ import annotations

import math

import numpy as np

from .. import _core
from .common import RPM, Output, case, fmt
from .document import Document

#: Progress steps this module takes.
STEPS = 2

#: The bases the report compares: the paper's, and the enriched one at N = 18.
BASES = (("cantilever", (4, 4, 2)), ("enriched", (5, 6, 2)))
#: The converged reference of the comparison (cantilever basis).
CONVERGED = (30, 30, 20)


def _rotor(name, basis, modes) -> _core.Rotor:
    r = case(name, modes)
    return _core.Rotor(r.blade.with_basis(basis), r.retention)


def basis_table(cases=("I", "II", "III"), n_modes=6):
    """The first ``n_modes`` frequencies (rad/s) of each paper case at
    :data:`RPM` with each of :data:`BASES` and the :data:`CONVERGED` basis:
    rows ``(case, mode, converged, [basis value, relative difference]...)``."""
    rows = []
    for name in cases:
        ref = _rotor(name, "cantilever", CONVERGED).modes(rpm=RPM)
        got = [_rotor(name, b, m).modes(rpm=RPM).frequency for b, m in BASES]
        for k in range(n_modes):
            f0 = float(ref.frequency[k])
            row = [name, ref.kind[k], f0]
            for f in got:
                row += [float(f[k]), float(f[k] / f0 - 1)]
            rows.append(row)
    return rows


def both_bases(out: Output, doc: Document, prog) -> None:
    """The paper's cases with both bases against a converged solve."""
    rows = basis_table()
    head = ["case", "mode", f"converged {CONVERGED} (rad/s)"]
    for b, m in BASES:
        head += [f"{b} {m} (rad/s)", f"{b} {m} rel. diff."]
    name = out.csv("bases.csv", head, rows)
    worst = [max(abs(r[4 + 2 * j]) for r in rows) for j in range(len(BASES))]
    prog.step("bases")
    doc.section(
        "The paper's cases with both bases",
        [
            f"First six frequencies at {RPM:g} rpm with the paper's basis (cantilever modes "
            f"{BASES[0][1]}, N = 15, used for the figures of this report) and the enriched "
            f"basis {BASES[1][1]} (N = 18, docs/theory.md §2), against a converged "
            f"{CONVERGED} cantilever solve. Worst relative difference: {worst[0]:.1e} "
            f"(cantilever), {worst[1]:.1e} (enriched).",
        ],
        csvs=[name],
        table=(
            head,
            [
                (
                    r[0],
                    r[1],
                    fmt(r[2], 7),
                    *[fmt(x, 7 if j % 2 == 0 else 2) for j, x in enumerate(r[3:])],
                )
                for r in rows
            ],
        ),
    )


def fig4_convergence(out: Output, doc: Document, prog) -> None:
    """Case I's first three modes against the basis size, vs (24, 24, 12)."""
    ns = list(range(1, 13))
    ref = case("I", (24, 24, 12)).modes(rpm=RPM)
    kinds = ref.kind[:3]
    ref_f = ref.frequency[:3]
    rows, freqs = [], []
    for n in ns:
        m = case("I", (n, n, 2)).modes(rpm=RPM)
        f = [float(m.frequency[m.kind.index(k)]) if k in m.kind else math.nan for k in kinds]
        freqs.append(f)
        rows.append([n, *f, *[abs(a / b - 1) for a, b in zip(f, ref_f, strict=True)]])
    freqs = np.array(freqs)
    name = out.csv(
        "fig4_convergence.csv",
        [
            "bending modes per family",
            *[f"{k} (rad/s)" for k in kinds],
            *[f"{k} rel. error" for k in kinds],
        ],
        rows,
    )

    def draw(plt):
        fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
        for j, k in enumerate(kinds):
            a.plot(ns, freqs[:, j], "o-", label=k)
            b.loglog(ns, np.abs(freqs[:, j] / ref_f[j] - 1), "o-", label=k)
        a.set_xlabel("cantilever bending modes per family")
        a.set_ylabel("natural frequency (rad/s)")
        b.set_xlabel("cantilever bending modes per family")
        b.set_ylabel("relative error vs (24, 24, 12)")
        for ax in (a, b):
            ax.grid(alpha=0.3)
            ax.legend()
        fig.suptitle(f"Fig. 4: convergence of the first three modes (Case I, {RPM:g} rpm)")
        return fig

    err4 = rows[3][4:]
    prog.step("Fig. 4")
    doc.section(
        "Fig. 4: convergence with the number of cantilever modes",
        [
            f"Case I at {RPM:g} rpm, torsion modes fixed at 2, against a (24, 24, 12) basis. "
            f"With the paper's four bending modes per family the first three modes "
            f"({', '.join(kinds)}) are within {max(err4):.1e} of the converged values; the "
            "error falls like about n^-4 (the cantilever modes cannot carry the root shear "
            "the tension demands).",
        ],
        out.figure("fig4_convergence.png", draw),
        [name],
    )


def add_sections(out: Output, doc: Document, prog) -> None:
    """Adds this module's sections to the document."""
    fig4_convergence(out, doc, prog)
    both_bases(out, doc, prog)
