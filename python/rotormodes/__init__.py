"""rotormodes: in-vacuo dynamics of helicopter rotor blades on their root retention systems.

The blade's generalized coordinates are five rigid root modes plus uncoupled
nonrotating cantilever modes; the root retention (hinges, springs, pitch link
with virtual delta3, snubbers, dampers, flexstraps) is added by Lagrange
multipliers or as pseudo-forcing, so the blade's modal matrices are computed
once and reused for every retention design and rotor speed.

SI units throughout; angles are degrees only where the name says so
(``delta3_deg``, ``collective_deg``, ``coning_deg``, ``twist_deg``).

>>> import rotormodes as rm
>>> blade = rm.Blade.uniform(radius=31.623, attachment=0.0, mass=100.0, i_yy=1.0,
...                          i_zz=1.0, ei_flap=1e8, ei_lag=1e9, gj=1e5)
>>> modes = rm.Rotor(blade).modes(rpm=0.0)
>>> round(float(modes.frequency[0]), 3)   # Wright et al. (1982): 3.5160
3.516
>>> modes.kind[0]
'flap 1'
"""

from . import _keywords, explore, formats, ground_resonance, paper, plot
from ._core import (
    Blade,
    InputError,
    InputTypeError,
    Modes,
    PlausibilityWarning,
    Retention,
    Rotor,
    SolverError,
    __version__,
)
from .energy import EnergyByPart
from .ground_resonance import GroundResonance
from .hover import Aerodynamics, Hover, HoverSweep
from .io import load, save
from .placement import Placement
from .results import Campbell, Sweep
from .sensitivity import Sensitivities, Solved

for _cls in (
    Blade,
    Retention,
    Rotor,
    Modes,
    GroundResonance,
    Aerodynamics,
    Campbell,
    Sweep,
    HoverSweep,
    ground_resonance.Coleman,
):
    _keywords.check_keywords(_cls)
del _cls

__all__ = [
    "Aerodynamics",
    "Blade",
    "Campbell",
    "EnergyByPart",
    "GroundResonance",
    "Hover",
    "HoverSweep",
    "InputError",
    "InputTypeError",
    "Modes",
    "Placement",
    "PlausibilityWarning",
    "Retention",
    "Rotor",
    "Sensitivities",
    "Solved",
    "SolverError",
    "Sweep",
    "explore",
    "formats",
    "__version__",
    "load",
    "paper",
    "plot",
    "save",
]
