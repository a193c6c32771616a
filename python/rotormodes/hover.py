"""Hover aeroelastic stability (docs/theory.md §9, docs/hover.md).

The Rust core solves the steady hover state (centrifugal and aerodynamic
loads, uniform momentum inflow) by Newton's method and the modes of the
equations linearized about it; this module attaches ``Rotor.hover``,
``Rotor.hover_stability``, ``Rotor.hover_campbell`` and
``Rotor.hover_sensitivities`` and draws ``HoverSweep.plot``.

>>> import rotormodes as rm
>>> blade = rm.Blade.uniform(radius=6.0, attachment=0.3, mass=10.0, i_yy=1e-6,
...                          i_zz=1e-6, ei_flap=1e11, ei_lag=1e11, gj=1e9, modes=(2, 2, 1))
>>> rotor = rm.Rotor(blade, rm.Retention().hinge(at=0.0, kind="both")
...                  .pitch_link(k_c=float("inf"), e_theta=0.2))
>>> air = rm.Aerodynamics(blades=4, chord=0.4)
>>> h = rotor.hover(rpm=300.0, collective_deg=8.0, aerodynamics=air)
>>> 0.0 < h.equilibrium["coning_deg"] < 10.0 and h.equilibrium["lag_deg"] < 0.0
True
"""

from __future__ import annotations

import numpy as np

from . import _core
from ._core import Aerodynamics, Hover, HoverSweep
from .results import _warn
from .sensitivity import Sensitivities

__all__ = ["Aerodynamics", "Hover", "HoverSweep"]


def _precone(rotor, precone_deg) -> float:
    """``precone_deg``, or the rotor's stored coning when None (0 without
    one): the operating state is every entry point's default."""
    if precone_deg is None:
        return float(rotor.operating["coning_deg"]) if rotor.has_operating else 0.0
    return precone_deg


def _hover(self, rpm, collective_deg, aerodynamics, precone_deg=None, steady_lag=True) -> Hover:
    """Hover modes at ``rpm`` (> 0) and collective ``collective_deg`` (the
    root pitch at zero flap, degrees) with ``aerodynamics`` (an
    :class:`Aerodynamics`); ``precone_deg`` cones the root body (default:
    the rotor's stored coning, else 0). The steady
    state is in ``.equilibrium``; the modes (``.frequency`` ``|λ|``,
    ``.damping_ratio``, ``.kind``, ``.eigenvalues``, ``.stable``) are those
    of the equations linearized about it, inflow frozen (docs/theory.md §9).
    ``steady_lag=False`` linearizes as if the steady lag deflection were
    zero (the same equilibrium), to measure what the lag lean is worth."""
    return _core._hover(
        self, rpm, collective_deg, aerodynamics, _precone(self, precone_deg), bool(steady_lag)
    )


def _hover_stability(
    self, rpm, collective_deg, aerodynamics, n_modes=6, precone_deg=None
) -> HoverSweep:
    """Hover modes over the collectives ``collective_deg`` (degrees) at
    ``rpm`` with ``aerodynamics`` (and ``precone_deg``, as :meth:`hover`):
    ``.collective_deg``, ``.frequency`` and ``.damping_ratio``
    (n_collective x n_modes, the lowest ``n_modes`` modes of the first
    point followed by shape), ``.kind``; ``.plot()`` draws the lag damping
    with the stability boundary."""
    out = _core._hover_sweep(
        self,
        "collective_deg",
        collective_deg,
        rpm,
        aerodynamics,
        n_modes,
        _precone(self, precone_deg),
    )
    _warn(out.warnings)
    return out


def _hover_campbell(
    self, rpm, collective_deg, aerodynamics, n_modes=6, precone_deg=None
) -> HoverSweep:
    """Hover modes over the rotor speeds ``rpm`` at ``collective_deg`` with
    ``aerodynamics``: as :meth:`hover_stability` (``n_modes`` curves,
    ``precone_deg``) with ``.rpm`` the swept values."""
    out = _core._hover_sweep(
        self, "rpm", rpm, collective_deg, aerodynamics, n_modes, _precone(self, precone_deg)
    )
    _warn(out.warnings)
    return out


def _hover_sensitivities(
    self, rpm, collective_deg, aerodynamics, parameters, precone_deg=None
) -> Sensitivities:
    """First derivatives of every hover mode (the order of :meth:`hover` at
    ``rpm``, ``collective_deg``, ``precone_deg`` with ``aerodynamics``)
    with respect to ``parameters``: retention parameter
    names, ``rpm``, ``collective_deg``, ``precone_deg``, ``chord`` (a
    constant chord), ``lift_slope``, ``drag_coefficient``,
    ``air_density``. The retention rows are differentiated analytically,
    the steady state and the aerodynamic terms by central differences of
    their assembly (docs/theory.md §9). Returns a :class:`Sensitivities`."""
    data = _core._hover_sensitivities(
        self, rpm, collective_deg, aerodynamics, parameters, _precone(self, precone_deg)
    )
    table = data.pop("table")
    _warn(data["warnings"])
    return Sensitivities(**data, _table=table)


def _lag_curves(sweep: HoverSweep) -> list[int]:
    return [k for k, name in enumerate(sweep.kind) if name.startswith("lag")]


def _plot(self: HoverSweep, modes=None, ax=None, path=None, title=None):
    """The damping ratio of the lag curves (or of ``modes``: curve indices)
    against the swept value, the zero line and each crossing of it (the
    stability boundary) marked, on ``ax`` (a new figure when None) with
    ``title``. Returns the matplotlib Axes; ``path`` saves the figure (PNG)."""
    import matplotlib

    if ax is None:
        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 4.2))
    else:
        fig = ax.figure
    x = self.collective_deg if self.swept == "collective_deg" else self.rpm
    curves = _lag_curves(self) if modes is None else list(modes)
    z = self.damping_ratio
    for k in curves:
        (line,) = ax.plot(x, z[:, k], marker="o", ms=3, label=self.kind[k])
        for c in self.crossings(k):
            ax.axvline(c, color=line.get_color(), ls=":", lw=1)
            ax.plot([c], [0.0], marker="x", ms=9, mew=2, color=line.get_color())
    ax.axhline(0.0, color="k", lw=0.8)
    bad = ~np.asarray(self.stable)
    if bad.any():
        lo = ax.get_ylim()[0]
        ax.fill_between(x, lo, 0.0, where=bad, color="tab:red", alpha=0.12, label="unstable")
    ax.set_xlabel("collective (deg)" if self.swept == "collective_deg" else "rotor speed (rpm)")
    ax.set_ylabel("damping ratio")
    if title:
        ax.set_title(title)
    # the legend outside the axes, as in every figure (rotormodes.plot)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    ax.grid(alpha=0.3)
    if path is not None:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    return ax


_core.Rotor.hover = _hover
_core.Rotor.hover_stability = _hover_stability
_core.Rotor.hover_campbell = _hover_campbell
_core.Rotor.hover_sensitivities = _hover_sensitivities
_core.HoverSweep.plot = _plot
