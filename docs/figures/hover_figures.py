"""Draws the figures of docs/hover.md and prints the numbers of its tables:
the paper's three cases in hover (python/rotormodes/report/hover.py), the
bearingless example's hover stability, and Ormiston & Hodges' stiff-inplane
rotor.

    python docs/figures/hover_figures.py
"""

from __future__ import annotations

import math
import pathlib
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rotormodes as rm  # noqa: E402
from rotormodes.report import hover as rh  # noqa: E402

DOCS = pathlib.Path(__file__).resolve().parents[1]


def paper_cases():
    res = rh.cases_study((4, 4, 2))
    fig = rh._draw_cases(res)(plt)
    fig.savefig(DOCS / "hover-cases.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    print("case gamma sigma C_T(8) coning(8) lag(8) | zeta 0/8/12 damper | no damper | boundary")
    for n, r in res.items():
        z, z0 = r["damper"], r["no_damper"]
        print(
            f"{n:4} {r['gamma']:.3f} {r['sigma']:.4f} {r['ct8']:.5f} {r['coning8']:.3f}"
            f" {r['lag8']:.3f} | {z[0]:.4f}/{z[8]:.4f}/{z[12]:.4f}"
            f" | {z0[0]:.5f}/{z0[8]:.5f}/{z0[12]:.5f} | {r['boundary']}"
        )
    d3, sn = rh.couplings_study((4, 4, 2))
    fig = rh._draw_couplings(d3, sn)(plt)
    fig.savefig(DOCS / "hover-couplings.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    for n in rh.CASES:
        print(
            n,
            "delta3",
            [f"{z[8]:.5f}/{z[12]:.5f}" for z in d3[n]],
            "h",
            [f"{z[8]:.5f}/{z[12]:.5f}" for z in sn[n]],
        )


def bearingless():
    path = rm.io.example_path("bearingless")
    rotor = rm.load(path)
    air = rm.Aerodynamics.from_toml(path.read_text())
    s = rotor.hover_stability(
        rpm=rotor.operating["rpm"], collective_deg=np.linspace(0, 12, 13), aerodynamics=air
    )
    ax = s.plot(title=f"bearingless example in hover, {rotor.operating['rpm']:g} rpm")
    ax.figure.savefig(DOCS / "hover-bearingless.png", dpi=110, bbox_inches="tight")
    plt.close(ax.figure)
    print("bearingless: gamma", air.lock_number(rotor.blade), "sigma", air.solidity(rotor.blade))
    for i, c in enumerate(s.collective_deg):
        eq = s.equilibrium
        print(
            f"  {c:4.1f}  coning {eq['coning_deg'][i]:.3f}  lag {eq['lag_deg'][i]:.3f}"
            f"  C_T {eq['thrust_coefficient'][i]:.5f}  "
            + "  ".join(f"{k} {z:.4f}" for k, z in zip(s.kind, s.damping_ratio[i], strict=True))
        )


def ormiston_hodges():
    # R = 6 m, 4 blades, γ = 5, σ = 0.05, c_d0 = 0.01, ν_β = ν_ζ = 1.15, 300 rpm.
    r_, nb, gamma, sigma, a, rho = 6.0, 4, 5.0, 0.05, 5.73, 1.225
    mass = sigma * 3 * math.pi * rho * a * r_**2 / (nb * gamma)
    chord = gamma * mass / (3 * rho * a * r_)
    om = 300 * math.pi / 30
    inertia = mass * r_**3 / 3
    kl, kf = 1.15**2 * inertia * om**2, (1.15**2 - 1) * inertia * om**2
    blade = rm.Blade.uniform(
        radius=r_,
        attachment=0.0,
        mass=mass,
        i_yy=1e-6,
        i_zz=1e-6,
        ei_flap=1e11,
        ei_lag=1e11,
        gj=1e9,
        modes=(2, 2, 1),
    )
    air = rm.Aerodynamics(blades=nb, chord=chord)
    coll = np.linspace(0, 20, 21)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for rs in (0.0, 0.5, 1.0):
        z = []
        for th in coll:
            c0 = np.diag([1 / kl, 1 / kf])
            t = np.array(
                [
                    [math.cos(math.radians(th)), -math.sin(math.radians(th))],
                    [math.sin(math.radians(th)), math.cos(math.radians(th))],
                ]
            )
            k = np.linalg.inv((1 - rs) * c0 + rs * t @ c0 @ t.T)
            kk = np.zeros((5, 5))
            kk[np.ix_([1, 3], [1, 3])] = k
            ret = (
                rm.Retention()
                .hinge(at=0.0, kind="both")
                .root_stiffness(kk)
                .pitch_link(k_c=float("inf"), e_theta=0.2)
            )
            h = rm.Rotor(blade, ret).hover(rpm=300.0, collective_deg=th, aerodynamics=air)
            i = h.kind.index("lag 1")
            z.append(h.damping_ratio[i])
        ax.plot(coll, z, marker="o", ms=3, label=f"R_s = {rs:g}")
        print("O&H R_s", rs, [f"{x:.5f}" for x in z[::4]])
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("collective (deg)")
    ax.set_ylabel("lag 1 damping ratio")
    ax.set_title("stiff-inplane, ν_β = ν_ζ = 1.15, γ = 5, σ = 0.05", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.savefig(DOCS / "hover-ormiston-hodges.png", dpi=110, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    warnings.simplefilter("ignore", UserWarning)
    ormiston_hodges()
    bearingless()
    paper_cases()
