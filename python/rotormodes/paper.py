"""The paper's cases (Tables 1 and 2), as ``docs/theory.md`` reads them.

>>> from rotormodes import paper
>>> rotor = paper.case("II")
>>> [round(float(f), 2) for f in rotor.modes(rpm=286).frequency[:2]]  # doctest: +SKIP
"""

from __future__ import annotations

from . import _core

#: Names accepted by :func:`case`.
CASES = ("I", "II", "III", "I-special")

_TABLES = _core.paper_tables()

#: Table 1 base values (SI; ``inf`` is rigid), by case (``"I"``, ``"II"``,
#: ``"III"``): name -> value, read from the Rust core (``src/paper.rs``).
TABLE1: dict[str, dict[str, float]] = _TABLES["table1"]

#: Table 2 blade properties (``radius`` m, ``mass`` kg/m, ``i_zz``, ``i_yy``
#: kg·m) and tabulated cantilever frequencies (``lag``, ``flap``,
#: ``torsion``: modes 1-5, rad/s), by case (``"I"``, ``"II"``).
TABLE2: dict[str, dict] = _TABLES["table2"]


def case(name: str, modes=(4, 4, 2), **overrides) -> _core.Rotor:
    """A paper case as a :class:`~rotormodes.Rotor`.

    ``name`` is one of ``"I"``, ``"II"``, ``"III"``, ``"I-special"``; ``modes``
    the cantilever modes per family (lag, flap, torsion); ``**overrides``:
    any Table 1 parameter by name (``k_y``, ``k_c``, ``delta3_deg``, ``h``,
    ``k_sxi``, ``c_xi``, ...; SI units, deg for ``_deg``, ``inf`` for rigid).
    """
    return _core.paper_case(name, modes, **overrides)
