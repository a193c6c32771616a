"""The paper report written by ``rotormodes paper``: the counterparts of the
paper's Figs. 4-11 on its three cases, as PNG figures, CSV curves and an
``index.html`` / ``index.md`` page. Every number comes from the Rust core;
this module only chooses the studies, writes files and draws.
"""

from __future__ import annotations

import csv
import html
import math
import pathlib
import sys
import time

import numpy as np

from . import paper

RPM = 286.0
INF = float("inf")
KC = 0.1749e7
PAPER_FIG6 = {"flap 1": 30.46, "lag 1": 23.77, "torsion 1": 126.8}


class _Progress:
    """A one-line progress bar on a terminal; silent when piped."""

    def __init__(self, total: int):
        self.total, self.done = total, 0
        self.tty = sys.stderr.isatty()
        self.t0 = time.time()

    def step(self, what: str) -> None:
        self.done += 1
        if self.tty:
            n = int(30 * self.done / self.total)
            sys.stderr.write(f"\r[{'#' * n}{'.' * (30 - n)}] {self.done}/{self.total} {what:<28}")
            sys.stderr.flush()

    def close(self) -> None:
        if self.tty:
            sys.stderr.write(f"\r{' ' * 72}\rdone in {time.time() - self.t0:.1f} s\n")


def _plt():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        return plt
    except ImportError:
        return None


class Report:
    def __init__(self, out: pathlib.Path, modes):
        self.out, self.modes = out, tuple(modes)
        self.sections: list[dict] = []
        self.files: list[str] = []
        self.plt = _plt()

    def csv(self, name: str, header, rows) -> str:
        with (self.out / name).open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            for r in rows:
                w.writerow([("" if x is None else x) for x in r])
        self.files.append(name)
        return name

    def figure(self, name: str, draw) -> str | None:
        if self.plt is None:
            return None
        fig = draw(self.plt)
        fig.savefig(self.out / name, dpi=110, bbox_inches="tight")
        self.plt.close(fig)
        self.files.append(name)
        return name

    def section(self, title, text, figure=None, csvs=(), table=None):
        self.sections.append(
            dict(title=title, text=text, figure=figure, csvs=list(csvs), table=table)
        )

    # -- writing ---------------------------------------------------------------
    def write_index(self) -> pathlib.Path:
        md = [
            "# rotormodes: the paper's studies reproduced",
            "",
            f"Basis: {self.modes} cantilever modes (lag, flap, torsion) plus the five rigid root "
            "modes, as the paper. SI units; frequencies in rad/s. Each figure's curves are in "
            "the CSV files beside it. The model and the reading of the paper's tables are in "
            "docs/theory.md.",
            "",
        ]
        body = [f"<h1>rotormodes: the paper's studies reproduced</h1><p>{html.escape(md[2])}</p>"]
        for s in self.sections:
            md += [f"## {s['title']}", ""]
            body.append(f"<h2>{html.escape(s['title'])}</h2>")
            for para in s["text"]:
                md += [para, ""]
                body.append(f"<p>{html.escape(para)}</p>")
            if s["table"]:
                head, rows = s["table"]
                md.append("| " + " | ".join(head) + " |")
                md.append("|" + "---|" * len(head))
                md += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
                md.append("")
                cells = "".join(f"<th>{html.escape(h)}</th>" for h in head)
                trs = "".join(
                    "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>"
                    for r in rows
                )
                body.append(f"<table border='1' cellpadding='4'><tr>{cells}</tr>{trs}</table>")
            if s["figure"]:
                md += [f"![{s['title']}]({s['figure']})", ""]
                body.append(
                    f"<p><img src='{s['figure']}' alt='{html.escape(s['title'])}' "
                    "style='max-width:100%'></p>"
                )
            if s["csvs"]:
                links = ", ".join(f"[{c}]({c})" for c in s["csvs"])
                md += [f"Data: {links}", ""]
                body.append(
                    "<p>Data: " + ", ".join(f"<a href='{c}'>{c}</a>" for c in s["csvs"]) + "</p>"
                )
        (self.out / "index.md").write_text("\n".join(md) + "\n")
        page = (
            "<!doctype html><html><head><meta charset='utf-8'><title>rotormodes paper "
            "report</title><style>body{font-family:sans-serif;max-width:60em;margin:auto}"
            "td,th{font-size:90%}</style></head><body>" + "\n".join(body) + "</body></html>\n"
        )
        (self.out / "index.html").write_text(page)
        return self.out / "index.html"


def _case(name, modes, **kw):
    return paper.case(name, modes=modes, **kw)


def _fmt(x, digits=4):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "none"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return f"{x:.{digits}g}"


# -- the studies ----------------------------------------------------------------
def case_tables(rep: Report) -> None:
    rows = []
    for name in paper.CASES:
        m = _case(name, rep.modes).modes(rpm=RPM)
        fname = rep.csv(
            f"case_{name}_modes_286rpm.csv",
            ["mode", "kind", "frequency_rad_s", "per_rev", "damping_ratio"],
            [
                (i + 1, k, w, w / m.omega, z)
                for i, (k, w, z) in enumerate(
                    zip(m.kind, m.frequency, m.damping_ratio, strict=True)
                )
            ],
        )
        first = {k: (w, z) for k, w, z in zip(m.kind, m.frequency, m.damping_ratio, strict=True)}
        lag = first.get("lag 1", (math.nan, math.nan))
        rows.append(
            (
                name,
                f"{lag[0]:.3f}",
                f"{lag[1]:.4f}",
                f"{first.get('flap 1', (0,))[0]:.3f}",
                f"{first.get('torsion 1', (0,))[0]:.3f}",
                fname,
            )
        )
    t1 = paper.TABLE1
    keys = [
        "e",
        "eps_xi",
        "e_theta",
        "h",
        "k_beta",
        "k_xi",
        "k_z",
        "k_y",
        "k_c",
        "k_theta",
        "k_sbeta",
        "k_sxi",
        "c_xi",
        "ei_lag_f",
        "ei_flap_f",
        "gj_f",
    ]
    table1 = [
        (k, *[_fmt(t1[c].get(k)) if k in t1[c] else "NA" for c in ("I", "II", "III")]) for k in keys
    ]
    rep.section(
        "The cases (paper Tables 1 and 2)",
        [
            "Table 1 as read in docs/theory.md §6 (SI; inf = rigid; NA = not part of the case). "
            "The blade is uniform, with EI and GJ from Table 2's first cantilever frequencies and "
            "L = R − e per case. Case I-special is the Case I blade with a combined hinge at the "
            "rotor centre, the pitch link and a lag snubber (lever 0) there, nothing else.",
        ],
        table=(["parameter", "Case I", "Case II", "Case III"], table1),
    )
    rep.section(
        f"Modes of each case at {RPM:g} rpm",
        [
            "First lag, flap and torsion natural frequencies (rad/s) and the first lag damping "
            "ratio; all modes in the CSV files.",
        ],
        table=(
            ["case", "lag 1 (rad/s)", "lag 1 zeta", "flap 1 (rad/s)", "torsion 1 (rad/s)", "CSV"],
            rows,
        ),
    )


def fig4_convergence(rep: Report) -> None:
    ns = list(range(1, 13))
    ref_rotor = _case("I", (24, 24, 12))
    ref = ref_rotor.modes(rpm=RPM)
    kinds = ref.kind[:3]
    ref_f = ref.frequency[:3]
    rows, freqs = [], []
    for n in ns:
        m = _case("I", (n, n, 2)).modes(rpm=RPM)
        f = [float(m.frequency[m.kind.index(k)]) if k in m.kind else math.nan for k in kinds]
        freqs.append(f)
        rows.append([n, *f, *[abs(a / b - 1) for a, b in zip(f, ref_f, strict=True)]])
    freqs = np.array(freqs)
    name = rep.csv(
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
    rep.section(
        "Fig. 4: convergence with the number of cantilever modes",
        [
            f"Case I at {RPM:g} rpm, torsion modes fixed at 2, against a (24, 24, 12) basis. With "
            f"the paper's four bending modes per family the first three modes ({', '.join(kinds)}) "
            f"are within {max(err4):.1e} of the converged values; the error falls like about "
            "n^-4 (the cantilever modes cannot carry the root shear the tension demands).",
        ],
        rep.figure("fig4_convergence.png", draw),
        [name],
    )


def fig5_delta3(rep: Report, prog) -> None:
    d3 = np.concatenate([np.arange(0.0, 81.0, 5.0), [82.0, 84.0, 86.0, 88.0, 89.0, 89.5, 89.8]])
    kcs = [KC / 10, KC, KC * 10, INF]
    curves, rows = {}, []
    for kc in kcs:
        rotor = _case("I-special", rep.modes, k_c=kc)
        s = rotor.sweep("delta3_deg", d3, rpm=RPM, n_modes=6)
        keep = [j for j, k in enumerate(s.kind) if not k.startswith("lag")][:3]
        curves[kc] = (
            s.frequency[:, keep],
            [s.kind[j] for j in keep],
            [s.kind_at[-1][j] for j in keep],
        )
        for i, d in enumerate(d3):
            rows.append([kc, d, *s.frequency[i, keep]])
        prog.step("Fig. 5")
    name = rep.csv(
        "fig5_delta3.csv",
        ["k_c (N/m)", "delta3_deg", "mode A (rad/s)", "mode B (rad/s)", "mode C (rad/s)"],
        rows,
    )
    om = RPM * math.pi / 30

    def draw(plt):
        fig, ax = plt.subplots(figsize=(7, 5))
        styles = ["-", "--", ":", "-."]
        for (kc, (f, kinds, _)), ls in zip(curves.items(), styles, strict=True):
            for j, k in enumerate(kinds):
                ax.plot(d3, f[:, j], ls, color=f"C{j}", label=f"{k}, k_c = {_fmt(kc, 3)} N/m")
        ax.axhline(om, color="0.5", lw=0.8)
        ax.annotate("1/rev", (2, om * 1.02), color="0.4", fontsize=8)
        ax.set_xlabel("delta3 (deg)")
        ax.set_ylabel("natural frequency (rad/s)")
        ax.set_title(f"Fig. 5: virtual delta3 (Case I-special, {RPM:g} rpm)")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        return fig

    base, names, last = curves[KC]
    t0 = {kc: c[0][0, -1] for kc, c in curves.items()}
    rep.section(
        "Fig. 5: influence of virtual delta3 on the first flap/torsion modes",
        [
            f"Case I-special at {RPM:g} rpm (hinge at the rotor centre, so flap 1 starts at "
            f"1/rev = {om:.2f} rad/s), delta3 from 0 to 89.8 deg with e_theta held, four control "
            "spring rates; the curves are tracked by shape, labelled by their names at delta3 = 0. "
            f"As delta3 nears 90 deg the first two modes approach each other near rotor speed "
            f"({base[-1, 0]:.1f} and {base[-1, 1]:.1f} rad/s at 89.8 deg) and share the pitch "
            f"motion (named '{last[0]}' and '{last[1]}' there by kinetic energy), while the curve "
            f"that starts as {names[2]} ends as '{last[2]}': the paper's 'second mode becomes "
            "pitch-torsion and the third mode largely second flap bending'. The first torsion "
            "frequency is sensitive to k_c (at "
            "delta3 = 0: "
            + ", ".join(f"{t0[kc]:.1f} rad/s at k_c = {_fmt(kc, 3)}" for kc in kcs)
            + ").",
        ],
        rep.figure("fig5_delta3.png", draw),
        [name],
    )


def fig6_shapes(rep: Report) -> None:
    rows_f, tables, shapes = [], [], {}
    span = np.linspace(0.0, 6.096 - 1.6383, 41)
    for pitch in (3.3, 8.3):
        rotor = _case("I-special", rep.modes, delta3_deg=-30.0)
        m = rotor.modes(rpm=RPM, collective_deg=pitch, coning_deg=5.73)
        v, w, phi = m.shape(span)
        for k, ref in PAPER_FIG6.items():
            if k in m.kind:
                i = m.kind.index(k)
                tables.append(
                    (
                        f"{pitch:g}",
                        k,
                        f"{m.frequency[i]:.2f}",
                        f"{ref:g}",
                        f"{m.damping_ratio[i]:.1e}",
                    )
                )
                if pitch == 3.3:
                    shapes[k] = (v[i], w[i], phi[i], m.frequency[i])
        rows_f.append((pitch, m.real_roots.tolist()))
    csvs = []
    for k, (v, w, phi, _) in shapes.items():
        csvs.append(
            rep.csv(
                f"fig6_{k.replace(' ', '_')}_shape.csv",
                [
                    "s (m)",
                    "v real (m)",
                    "v imag (m)",
                    "w real (m)",
                    "w imag (m)",
                    "phi real (rad)",
                    "phi imag (rad)",
                ],
                [
                    (s, a.real, a.imag, b.real, b.imag, c.real, c.imag)
                    for s, a, b, c in zip(span, v, w, phi, strict=True)
                ],
            )
        )

    def draw(plt):
        fig, axes = plt.subplots(1, 3, figsize=(14, 4))
        for ax, (k, (v, w, phi, f)) in zip(axes, shapes.items(), strict=False):
            for arr, lab, c in ((v, "v (m)", "C0"), (w, "w (m)", "C1"), (phi, "phi (rad)", "C2")):
                ax.plot(span, arr.imag, "-", color=c, label=f"{lab} imag")
                ax.plot(span, arr.real, "--", color=c, label=f"{lab} real")
            ax.set_title(f"{k}: {f:.2f} rad/s (paper {PAPER_FIG6[k]:g})")
            ax.set_xlabel("span from attachment s (m)")
            ax.set_ylabel("mode shape (principal component = 1)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        fig.suptitle(
            "Figs. 6a-c: complex mode shapes (Case I-special, 286 rpm, delta3 = -30 deg, "
            "coning 5.73 deg, pitch 3.3 deg); dashed real, solid imaginary"
        )
        return fig

    real = "; ".join(f"pitch {p:g} deg: {', '.join(f'{x:.3f}' for x in r)}" for p, r in rows_f)
    rep.section(
        "Figs. 6a-c: mode shapes with coning and pitch",
        [
            "Case I-special at 286 rpm with delta3 = -30 deg, coning 5.73 deg and the pitch "
            "predeformation given as 8.3 deg in the paper's text and 3.3 deg in its captions: both "
            "are solved; the shapes are drawn for 3.3 deg. Coriolis coupling makes the modes "
            "complex (real and imaginary parts drawn).",
            "Our first flap frequency is within 1 % of the paper's 30.46 rad/s; our first torsion "
            "is about 10 % above its 126.8. Its "
            "first lag mode at 23.77 rad/s is not explained by any placement we tried: with the "
            "lag hinge at the rotor centre the rigid lag mode has no stiffness (neutral when "
            f"unconed; coned it is a weak static instability, real roots {real} 1/s) and the first "
            "elastic lag mode is near 115 rad/s. We report ours beside the paper's.",
        ],
        rep.figure("fig6_shapes.png", draw),
        csvs,
        table=(["pitch (deg)", "mode", "ours (rad/s)", "paper (rad/s)", "damping ratio"], tables),
    )


def _coupling_curves(rep, prog, *, k_theta, h, d3s, hs, which):
    kcs = np.geomspace(1e3, 1e8, 21)
    curves, rows = {}, []
    for label in d3s if which == "delta3" else hs:
        xs, ys = [], []
        for kc in kcs:
            kw = dict(k_theta=k_theta, k_c=kc)
            if which == "delta3":
                kw.update(h=h, delta3_deg=label)
            else:
                kw.update(h=label, delta3_deg=-35.0)
            rotor = _case("II", rep.modes, **kw)
            r = (
                rotor.effective_delta3_ratio(RPM)
                if which == "delta3"
                else rotor.effective_alpha2_ratio(RPM)
            )
            x = rotor.restraint_ratios(RPM)[which]
            xs.append(x)
            ys.append(r)
            rows.append([label, kc, x, r])
        curves[label] = (np.array(xs), np.array(ys))
        prog.step(f"Fig. {'7' if which == 'delta3' else '8'}")
    return kcs, curves, rows


def fig7_8(rep: Report, prog) -> None:
    d3s = [15.0, 30.0, 45.0, 60.0, 75.0]
    hs = [0.0508, 0.1016, 0.1524, 0.2032]
    results = {}
    for tag, kt in (("7a", 190.0), ("7b", 0.3804e5)):
        kcs, curves, rows = _coupling_curves(
            rep, prog, k_theta=kt, h=0.2032, d3s=d3s, hs=hs, which="delta3"
        )
        results[tag] = curves
        name = rep.csv(
            f"fig{tag}_delta3.csv",
            ["delta3_deg", "k_c (N/m)", "|K_phi_beta|/K_phi_phi", "effective delta3 / kinematic"],
            rows,
        )

        def draw(plt, curves=curves, tag=tag, kt=kt):
            fig, ax = plt.subplots(figsize=(7, 5))
            for d, (x, y) in curves.items():
                ax.semilogx(x, y, "o-", ms=3, label=f"delta3 = {d:g} deg")
            ax.set_xlabel("|K_phi_beta| / K_phi_phi (root restraint ratio, rad/rad)")
            ax.set_ylabel("achieved / kinematic delta3, first flap mode")
            ax.set_title(
                f"Fig. {tag}: effective delta3 (Case II, k_theta = {kt:g} N.m/rad, h = 0.2032 m)"
            )
            ax.legend(fontsize=8)
            ax.grid(alpha=0.3)
            return fig

        fig = rep.figure(f"fig{tag}_delta3.png", draw)
        at = {d: curves[d][1][np.argmin(np.abs(kcs - KC))] for d in d3s}
        text = [
            f"Case II with h = 0.2032 m and k_theta = {kt:g} N.m/rad ("
            + ("'k_theta = 190' read literally" if tag == "7a" else "the base value")
            + "), k_c "
            "from 1e3 to 1e8 N/m along each curve, one curve per delta3. At base k_c the first "
            "flap mode achieves "
            + ", ".join(f"{at[d]:.2f} at {d:g} deg" for d in d3s)
            + " of the kinematic pitch: the fraction falls as delta3 grows and rises with k_c.",
        ]
        if tag == "7b":
            at_a = {d: results["7a"][d][1][np.argmin(np.abs(kcs - KC))] for d in d3s}
            text.append(
                "Raising k_theta to the base value lowers it (at 30 deg: "
                f"{at_a[30.0]:.2f} -> {at[30.0]:.2f}), as the paper reports."
            )
        rep.section(
            f"Fig. {tag}: effective delta3 as a fraction of its kinematic value", text, fig, [name]
        )

    kcs, curves, rows = _coupling_curves(
        rep, prog, k_theta=190.0, h=None, d3s=d3s, hs=hs, which="alpha2"
    )
    name = rep.csv(
        "fig8_alpha2.csv",
        ["h (m)", "k_c (N/m)", "|K_phi_xi|/K_phi_phi", "effective alpha2 / kinematic"],
        rows,
    )

    def draw8(plt):
        fig, ax = plt.subplots(figsize=(7, 5))
        for hh, (x, y) in curves.items():
            ax.semilogx(x, y, "o-", ms=3, label=f"h = {hh:g} m")
        ax.set_xlabel("|K_phi_xi| / K_phi_phi (root restraint ratio, rad/rad)")
        ax.set_ylabel("achieved / kinematic alpha2, first lag mode")
        ax.set_title("Fig. 8: effective alpha2 (Case II, k_theta = 190 N.m/rad, delta3 = -35 deg)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        return fig

    at = {hh: curves[hh][1][np.argmin(np.abs(kcs - KC))] for hh in hs}
    lo = {hh: curves[hh][1][0] for hh in hs}
    rep.section(
        "Fig. 8: effective alpha2 as a fraction of its kinematic value",
        [
            "Case II with k_theta = 190 N.m/rad and delta3 = -35 deg, k_c from 1e3 to 1e8 N/m "
            "along each curve (the restraint ratio falls as k_c grows), one curve per snubber "
            "offset h. At base k_c the first lag mode achieves "
            + ", ".join(f"{at[hh]:.3f} at h = {hh:g}" for hh in hs)
            + " of the kinematic e/h pitch; at k_c = 1e3 N/m "
            + ", ".join(f"{lo[hh]:.3f}" for hh in hs)
            + ": the fraction rises with h and falls as k_c stiffens, as the paper reports.",
        ],
        rep.figure("fig8_alpha2.png", draw8),
        [name],
    )


def fig9_lag(rep: Report, prog) -> None:
    kxi = np.concatenate([[0.0], np.geomspace(1e3, 1e6, 16)])
    rows, data = [], {True: [], False: []}
    e, ksxi = 0.3048, 0.1751e6
    for k in kxi:
        rotor = _case("II", rep.modes, k_theta=0.1902e5, k_xi=k)
        for snub in (True, False):
            fw, fz = rotor.lag_sdof_ratio(RPM, include_snubber=snub)
            data[snub].append((k + (ksxi * e * e if snub else 0.0), fw, fz))
        rows.append([k, *data[True][-1][1:], *data[False][-1][1:]])
    prog.step("Fig. 9")
    name = rep.csv(
        "fig9_lag_sdof.csv",
        [
            "k_xi (N.m/rad)",
            "freq ratio (SDOF with snubber)",
            "damping ratio ratio (with snubber)",
            "freq ratio (SDOF without snubber)",
            "damping ratio ratio (without snubber)",
        ],
        rows,
    )

    def draw(plt):
        fig, ax = plt.subplots(figsize=(7, 5))
        for snub, ls in ((True, "-"), (False, "--")):
            d = np.array(data[snub])
            x = np.maximum(d[:, 0], 1e2)
            lab = "SDOF with k_sxi e^2" if snub else "SDOF without snubber"
            ax.semilogx(x, d[:, 1], ls, color="C0", label=f"frequency ratio, {lab}")
            ax.semilogx(x, d[:, 2], ls, color="C1", label=f"damping ratio ratio, {lab}")
        ax.set_xlabel("lag restraint k_xi (+ k_sxi e^2 where included) (N.m/rad)")
        ax.set_ylabel("first lag mode / rigid-blade SDOF (Eq. 13)")
        ax.set_title("Fig. 9: first lag mode vs lag spring (Case II, k_theta = 0.1902e5 N.m/rad)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        return fig

    d = np.array(data[True])
    rep.section(
        "Fig. 9: first lag mode relative to the rigid-blade single-DOF values",
        [
            "Case II with k_theta = 0.1902e5 N.m/rad, k_xi from 0 to 1e6 N.m/rad; frequency and "
            "damping ratio of the first lag mode over those of Eq. 13 (read with C_xi eps_xi^2), "
            "the "
            "SDOF with and without the snubber's k_sxi e^2 (and on the abscissa). Both ratios fall "
            f"as k_xi grows (frequency {d[0, 1]:.3f} -> {d[-1, 1]:.3f}, damping "
            f"{d[0, 2]:.3f} -> {d[-1, 2]:.3f} with the snubber term): the flexible blade bends "
            "instead of rotating about the stiffened hinge, so the damper works less.",
        ],
        rep.figure("fig9_lag_sdof.png", draw),
        [name],
    )


def fig10_campbell(rep: Report, prog) -> None:
    rpm = np.linspace(0.0, 400.0, 41)
    c = _case("III", rep.modes).campbell(rpm, n_modes=6)
    prog.step("Fig. 10")
    name = rep.csv("fig10_campbell_case_III.csv", *c.rows())
    fig = rep.figure(
        "fig10_campbell.png",
        lambda plt: c.plot(title="Fig. 10: first six modes vs rpm (Case III, flexstrap)").figure,
    )
    lag = c.kind.index("lag 1") if "lag 1" in c.kind else 0
    rep.section(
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


def fig11_divergence(rep: Report, prog) -> None:
    rpm = np.linspace(0.0, 450.0, 46)
    ky = 0.679e6
    curves, rows, div = {}, [], {}
    for frac in (1.0, 0.5, 0.25):
        rotor = _case("I", rep.modes, k_y=ky * frac)
        c = rotor.campbell(rpm, n_modes=3)
        j = c.kind.index("lag 1")
        curves[f"Case I, k_y x {frac:g}"] = c.frequency[:, j]
        div[frac] = (rotor.divergence_rpm(), rotor.rigid_divergence_rpm())
        prog.step("Fig. 11")
    c3 = _case("III", rep.modes).campbell(rpm, n_modes=3)
    curves["Case III (flexstrap)"] = c3.frequency[:, c3.kind.index("lag 1")]
    for i, r in enumerate(rpm):
        rows.append([r, *[v[i] for v in curves.values()]])
    name = rep.csv("fig11_lag_vs_rpm.csv", ["rpm", *[f"{k} lag 1 (rad/s)" for k in curves]], rows)

    # The breakdown of the divergence speed of Case I at k_y/4.
    k4 = ky / 4
    variants = [
        ("paper, flexible (Fig. 11)", 326.0),
        ("paper, rigid blade Eq. 15", 390.0),
        ("ours, rigid blade Eq. 15 (k_y/4, k_xi)", div[0.25][1]),
        (
            "ours, flexible, only k_y/4 and k_xi (flap, pitch held)",
            _case(
                "I", rep.modes, k_y=k4, k_sxi=0.0, k_sbeta=0.0, k_z=INF, k_beta=INF, k_theta=INF
            ).divergence_rpm(),
        ),
        (
            "ours, flexible, Case I springs, no snubbers",
            _case("I", rep.modes, k_y=k4, k_sxi=0.0, k_sbeta=0.0).divergence_rpm(),
        ),
        (
            "ours, flexible, Case I springs, no lag snubber",
            _case("I", rep.modes, k_y=k4, k_sxi=0.0).divergence_rpm(),
        ),
        ("ours, flexible, full Case I at k_y/4", div[0.25][0]),
        (
            "ours, flexible, full Case I at k_y/4, basis (10, 10, 5)",
            _case("I", (10, 10, 5), k_y=k4).divergence_rpm(),
        ),
    ]
    prog.step("Fig. 11 breakdown")
    # Points A of Fig. 11: the strap's Eq. 14 stiffness with and without its cross terms.
    strap = paper.case("III", modes=rep.modes)
    only = strap.with_retention(_strap_only(strap))
    k = only.root_stiffness(RPM)
    diag = _strap_replaced(strap, np.diag(np.diag(k)))
    full = _strap_replaced(strap, k)
    lag_full = full.modes(rpm=RPM).frequency[0]
    lag_diag = diag.modes(rpm=RPM).frequency[0]

    def draw(plt):
        fig, ax = plt.subplots(figsize=(7, 5))
        for (k, f), ls in zip(curves.items(), ["-", "-", "-", "--"], strict=True):
            ax.plot(rpm, f, ls, lw=1.8, label=k)
        for d, _ in div.values():
            if d and d < rpm[-1]:
                ax.plot([d], [0], "kx")
                ax.annotate(f"{d:.0f} rpm", (d, 1.0), fontsize=8)
        ax.set_xlabel("rotor speed (rpm)")
        ax.set_ylabel("first lag natural frequency (rad/s)")
        ax.set_title("Fig. 11: lag spring k_y and centrifugal divergence (Cases I and III)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        return fig

    d4 = div[0.25][0]
    rep.section(
        "Fig. 11: linear lag spring and centrifugal divergence",
        [
            "First lag frequency against rpm for Case I with fixed springs at 1, 1/2 and 1/4 of "
            "base k_y, and Case III whose flexstrap stiffens with speed (dashed). At k_y/4 the "
            f"first lag frequency falls to zero at {d4:.1f} rpm (found directly as the speed where "
            "the stiffness turns singular): a static, centrifugal divergence.",
            f"The paper gives 326 rpm for this case and 390 for the rigid blade of Eq. 15; Eq. 15 "
            f"gives {div[0.25][1]:.1f} rpm here. The paper's 326 does not follow from its data: "
            "blade flexibility lowers the speed below the rigid value (the bare elastic blade on "
            "k_y/4 and k_xi alone diverges at the value in the table below), but adding springs "
            "can only raise it, and the full Case I root adds the lag snubber's k_sxi e^2, which "
            "puts ours above Eq. 15. No Ritz basis can lower it either (it converges from above).",
            f"Points A of the paper's Fig. 11 (Case III at {RPM:g} rpm, strap as the Eq. 14 "
            f"stiffness): first lag {lag_full:.2f} rad/s with the strap's cross terms a12 and "
            f"{lag_diag:.2f} without. The paper says the cross terms raise it appreciably; with "
            "a12 < 0 for a strap clamped at the hub they lower it here.",
        ],
        rep.figure("fig11_divergence.png", draw),
        [name],
        table=(["configuration", "divergence (rpm)"], [(k, _fmt(v, 5)) for k, v in variants]),
    )


def _strap_only(rotor):
    from . import _core

    p = rotor.retention.params
    return _core.Retention().flexstrap(
        length=p["length_f"], ei_lag=p["ei_lag_f"], ei_flap=p["ei_flap_f"], gj=p["gj_f"]
    )


def _strap_replaced(rotor, k):
    """Case III with its flexstrap replaced by a constant root stiffness ``k``."""
    from . import _core

    p = rotor.retention.params
    r = (
        _core.Retention()
        .root_stiffness(k)
        .pitch_link(k_c=p["k_c"], e_theta=p["e_theta"], delta3_deg=p["delta3_deg"])
        .lag_snubber(k_sxi=p["k_sxi"], lever=p["lag_snubber.lever"], h=p["lag_snubber.h"])
        .flap_snubber(k_sbeta=p["k_sbeta"], lever=p["flap_snubber.lever"], h=p["flap_snubber.h"])
        .lag_damper(c_xi=p["c_xi"], eps_xi=p["eps_xi"])
    )
    return rotor.with_retention(r)


def write_paper_report(out, modes=(4, 4, 2)) -> pathlib.Path:
    """Reruns the paper's studies and writes the report into directory
    ``out``; returns the path of ``index.html`` (``index.md`` beside it)."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rep = Report(out, modes)
    prog = _Progress(4 + 10 + 2 + 4 + 1)
    case_tables(rep)
    fig4_convergence(rep)
    prog.step("Fig. 4")
    fig5_delta3(rep, prog)
    fig6_shapes(rep)
    prog.step("Fig. 6")
    fig7_8(rep, prog)
    fig9_lag(rep, prog)
    fig10_campbell(rep, prog)
    fig11_divergence(rep, prog)
    if rep.plt is None:
        rep.section(
            "Figures",
            [
                "matplotlib is not installed, so no figures were drawn: "
                "pip install 'rotormodes[plot]'. The CSV files hold every curve."
            ],
        )
    index = rep.write_index()
    prog.close()
    return index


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
]
