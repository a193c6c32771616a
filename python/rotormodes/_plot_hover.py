"""The figure of a hover sweep (``HoverSweep.plot``), re-exported as
:func:`rotormodes.plot.hover_sweep`."""

from __future__ import annotations

import numpy as np


def _lag_curves(sweep) -> list[int]:
    return [k for k, name in enumerate(sweep.kind) if name.startswith("lag")]


def hover_sweep(s, modes=None, ax=None, path=None, title=None):
    """The damping ratio of the lag curves of the hover sweep ``s`` (or of
    ``modes``: curve indices) against the swept value, the zero line and
    each crossing of it (the stability boundary) marked, on ``ax`` (a new
    figure when None) with ``title``. Returns the matplotlib Axes; ``path``
    saves the figure (PNG)."""
    import matplotlib

    if ax is None:
        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 4.2))
    else:
        fig = ax.figure
    x = s.collective_deg if s.swept == "collective_deg" else s.rpm
    curves = _lag_curves(s) if modes is None else list(modes)
    z = s.damping_ratio
    for k in curves:
        (line,) = ax.plot(x, z[:, k], marker="o", ms=3, label=s.kind[k])
        for c in s.crossings(k):
            ax.axvline(c, color=line.get_color(), ls=":", lw=1)
            ax.plot([c], [0.0], marker="x", ms=9, mew=2, color=line.get_color())
    ax.axhline(0.0, color="k", lw=0.8)
    bad = ~np.asarray(s.stable)
    if bad.any():
        lo = ax.get_ylim()[0]
        ax.fill_between(x, lo, 0.0, where=bad, color="tab:red", alpha=0.12, label="unstable")
    ax.set_xlabel("collective (deg)" if s.swept == "collective_deg" else "rotor speed (rpm)")
    ax.set_ylabel("damping ratio")
    if title:
        ax.set_title(title)
    # the legend outside the axes, as in every figure (rotormodes.plot)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    ax.grid(alpha=0.3)
    if path is not None:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    return ax
