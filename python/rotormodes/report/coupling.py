"""Figs. 5-9: the pitch couplings (virtual delta3, effective delta3 and
alpha2), the complex mode shapes with coning and pitch, and the first lag
mode against the rigid-blade single-DOF values."""

from __future__ import annotations

import math

import numpy as np

from .. import paper
from .common import INF, KC, RPM, Output, case, finish, fmt
from .document import Document

#: Progress steps this module takes: Fig. 5 per k_c (4), Fig. 6 (1),
#: Figs. 7a/7b per delta3 (2 x 5), Fig. 8 per h (4), Fig. 9 (1).
STEPS = 4 + 1 + 10 + 4 + 1
#: The paper's Fig. 6 frequencies (rad/s).
PAPER_FIG6 = {"flap 1": 30.46, "lag 1": 23.77, "torsion 1": 126.8}


def fig5_delta3(out: Output, doc: Document, prog) -> None:
    """Case I-special's first flap/torsion modes against delta3, four k_c."""
    d3 = np.concatenate([np.arange(0.0, 81.0, 5.0), [82.0, 84.0, 86.0, 88.0, 89.0, 89.5, 89.8]])
    kcs = [KC / 10, KC, KC * 10, INF]
    curves, rows = {}, []
    for kc in kcs:
        rotor = case("I-special", out.modes, k_c=kc)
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
    name = out.csv(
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
                ax.plot(d3, f[:, j], ls, color=f"C{j}", label=f"{k}, k_c = {fmt(kc, 3)} N/m")
        ax.axhline(om, color="0.5", lw=0.8)
        ax.annotate("1/rev", (2, om * 1.02), color="0.4", fontsize=8)
        return finish(
            ax,
            "delta3 (deg)",
            "natural frequency (rad/s)",
            f"Fig. 5: virtual delta3 (Case I-special, {RPM:g} rpm)",
            7,
            ncol=2,
        )

    base, names, last = curves[KC]
    t0 = {kc: c[0][0, -1] for kc, c in curves.items()}
    doc.section(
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
            + ", ".join(f"{t0[kc]:.1f} rad/s at k_c = {fmt(kc, 3)}" for kc in kcs)
            + ").",
        ],
        out.figure("fig5_delta3.png", draw),
        [name],
    )


def fig6_shapes(out: Output, doc: Document, prog) -> None:
    """Case I-special's complex mode shapes with coning and pitch."""
    rows_f, tables, shapes = [], [], {}
    span = np.linspace(0.0, paper.TABLE2["I"]["radius"] - paper.TABLE1["I"]["e"], 41)
    for pitch in (3.3, 8.3):
        rotor = case("I-special", out.modes, delta3_deg=-30.0)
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
            out.csv(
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
    doc.section(
        "Figs. 6a-c: mode shapes with coning and pitch",
        [
            "Case I-special at 286 rpm with delta3 = -30 deg, coning 5.73 deg and the pitch "
            "predeformation given as 8.3 deg in the paper's text and 3.3 deg in its captions: both "
            "are solved; the shapes are drawn for 3.3 deg. Coriolis coupling makes the modes "
            "complex (real and imaginary parts drawn).",
            "Our first flap frequency is within 1 % of the paper's 30.46 rad/s; our first torsion "
            "is about 10 % above its 126.8. Its "
            "first lag mode at 23.77 rad/s is not explained by Case I-special as read: with the "
            "lag hinge at the rotor centre the rigid lag mode has no stiffness (neutral when "
            f"unconed; coned it is a weak static instability, real roots {real} 1/s) and the first "
            "elastic lag mode is near 115 rad/s. We report ours beside the paper's; the "
            "placements that give a sub-1/rev lag mode are computed in 'The paper's "
            "unreproduced numbers, computed'.",
        ],
        out.figure("fig6_shapes.png", draw),
        csvs,
        table=(
            ["pitch (deg)", "mode", "ours (rad/s)", "paper (rad/s)", "damping ratio"],
            tables,
        ),
    )
    prog.step("Fig. 6")


def _coupling_curves(out, prog, *, k_theta, h, d3s, hs, which):
    """Case II's achieved/kinematic delta3 or alpha2 (``which``) over k_c,
    one curve per delta3 or h."""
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
            rotor = case("II", out.modes, **kw)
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


def _ratio_curves(curves, label, xlabel, ylabel, title):
    """A figure's draw function for Figs. 7-8: one semilog curve ``(x, y)``
    per key of ``curves``, labelled ``label(key)``."""

    def draw(plt):
        _, ax = plt.subplots(figsize=(7, 5))
        for key, (x, y) in curves.items():
            ax.semilogx(x, y, "o-", ms=3, label=label(key))
        return finish(ax, xlabel, ylabel, title, 8)

    return draw


def fig7_8(out: Output, doc: Document, prog) -> None:
    """Figs. 7a/7b (effective delta3) and 8 (effective alpha2), Case II."""
    d3s = [15.0, 30.0, 45.0, 60.0, 75.0]
    hs = [0.0508, 0.1016, 0.1524, 0.2032]
    results = {}
    for tag, kt in (("7a", 190.0), ("7b", 0.3804e5)):
        kcs, curves, rows = _coupling_curves(
            out, prog, k_theta=kt, h=0.2032, d3s=d3s, hs=hs, which="delta3"
        )
        results[tag] = curves
        name = out.csv(
            f"fig{tag}_delta3.csv",
            ["delta3_deg", "k_c (N/m)", "|K_phi_beta|/K_phi_phi", "effective delta3 / kinematic"],
            rows,
        )

        draw = _ratio_curves(
            curves,
            lambda d: f"delta3 = {d:g} deg",
            "|K_phi_beta| / K_phi_phi (root restraint ratio, rad/rad)",
            "achieved / kinematic delta3, first flap mode",
            f"Fig. {tag}: effective delta3 (Case II, k_theta = {kt:g} N.m/rad, h = 0.2032 m)",
        )
        fig = out.figure(f"fig{tag}_delta3.png", draw)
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
        doc.section(
            f"Fig. {tag}: effective delta3 as a fraction of its kinematic value",
            text,
            fig,
            [name],
        )

    kcs, curves, rows = _coupling_curves(
        out, prog, k_theta=190.0, h=None, d3s=d3s, hs=hs, which="alpha2"
    )
    name = out.csv(
        "fig8_alpha2.csv",
        ["h (m)", "k_c (N/m)", "|K_phi_xi|/K_phi_phi", "effective alpha2 / kinematic"],
        rows,
    )

    draw8 = _ratio_curves(
        curves,
        lambda hh: f"h = {hh:g} m",
        "|K_phi_xi| / K_phi_phi (root restraint ratio, rad/rad)",
        "achieved / kinematic alpha2, first lag mode",
        "Fig. 8: effective alpha2 (Case II, k_theta = 190 N.m/rad, delta3 = -35 deg)",
    )

    at = {hh: curves[hh][1][np.argmin(np.abs(kcs - KC))] for hh in hs}
    lo = {hh: curves[hh][1][0] for hh in hs}
    doc.section(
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
        out.figure("fig8_alpha2.png", draw8),
        [name],
    )


def fig9_lag(out: Output, doc: Document, prog) -> None:
    """Case II's first lag mode over the rigid-blade SDOF values, against k_xi."""
    kxi = np.concatenate([[0.0], np.geomspace(1e3, 1e6, 16)])
    rows, data = [], {True: [], False: []}
    e, ksxi = paper.TABLE1["II"]["e"], paper.TABLE1["II"]["k_sxi"]
    for k in kxi:
        rotor = case("II", out.modes, k_theta=0.1902e5, k_xi=k)
        for snub in (True, False):
            fw, fz = rotor.lag_sdof_ratio(RPM, include_snubber=snub)
            data[snub].append((k + (ksxi * e * e if snub else 0.0), fw, fz))
        rows.append([k, *data[True][-1][1:], *data[False][-1][1:]])
    prog.step("Fig. 9")
    name = out.csv(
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
        return finish(
            ax,
            "lag restraint k_xi (+ k_sxi e^2 where included) (N.m/rad)",
            "first lag mode / rigid-blade SDOF (Eq. 13)",
            "Fig. 9: first lag mode vs lag spring (Case II, k_theta = 0.1902e5 N.m/rad)",
            7,
        )

    d = np.array(data[True])
    doc.section(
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
        out.figure("fig9_lag_sdof.png", draw),
        [name],
    )


def add_sections(out: Output, doc: Document, prog) -> None:
    """Adds this module's sections to the document, in report order."""
    fig5_delta3(out, doc, prog)
    fig6_shapes(out, doc, prog)
    fig7_8(out, doc, prog)
    fig9_lag(out, doc, prog)
