"""Hover aeroelastic stability (docs/theory.md §9, docs/hover.md).

The Rust core solves the steady hover state (centrifugal and aerodynamic
loads, uniform momentum inflow) by Newton's method and the modes of the
equations linearized about it (``Rotor.hover``, ``Rotor.hover_stability``,
``Rotor.hover_campbell``, ``Rotor.hover_sensitivities``); this module
names its result types, and ``HoverSweep.plot`` draws with
:func:`rotormodes.plot.hover_sweep`.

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

from ._core import Aerodynamics, Hover, HoverSweep

__all__ = ["Aerodynamics", "Hover", "HoverSweep"]
