"""The paper's cases (Tables 1 and 2), as ``docs/theory.md`` reads them.

>>> from rotormodes import paper
>>> rotor = paper.case("II")
>>> [round(float(f), 2) for f in rotor.modes(rpm=286).frequency[:2]]  # doctest: +SKIP
"""

from __future__ import annotations

from . import _core

#: Names accepted by :func:`case`.
CASES = ("I", "II", "III", "I-special")

#: Table 1 base values (SI; ``inf`` is rigid), by case.
TABLE1 = {
    "I": dict(
        e=1.6383,
        eps_xi=0.1270,
        e_theta=0.1715,
        h=0.0508,
        k_beta=0.3160e6,
        k_xi=0.5020e6,
        k_z=0.4730e6,
        k_y=0.67900e6,
        k_c=0.1749e7,
        k_theta=0.3804e5,
        k_sbeta=0.1833e8,
        k_sxi=0.1751e6,
        c_xi=0.1500e6,
    ),
    "II": dict(
        e=0.3048,
        eps_xi=0.1270,
        e_theta=0.1715,
        h=0.0508,
        k_beta=0.0,
        k_xi=0.0,
        k_z=float("inf"),
        k_y=float("inf"),
        k_c=0.1749e7,
        k_theta=0.3804e5,
        k_sbeta=0.0,
        k_sxi=0.1751e6,
        c_xi=0.1500e6,
    ),
    "III": dict(
        e=1.6383,
        eps_xi=0.1270,
        e_theta=0.1715,
        h=0.0508,
        k_c=0.1749e7,
        k_sbeta=0.1833e8,
        k_sxi=0.1751e6,
        c_xi=0.1500e6,
        ei_lag_f=0.1850e6,
        ei_flap_f=0.6200e5,
        gj_f=0.6232e5,
        length_f=1.6383,
    ),
}

#: Table 2 blade properties and tabulated cantilever frequencies (rad/s).
TABLE2 = {
    "I": dict(
        radius=6.096,
        mass=14.34,
        i_zz=0.1768,
        i_yy=0.8421e-2,
        lag=(33.1, 207.2, 580.1, 1136.7, 1879.0),
        flap=(7.2, 45.2, 126.5, 247.8, 409.7),
        torsion=(160.4, 481.1, 801.9, 1122.7, 1443.4),
    ),
    "II": dict(
        radius=6.096,
        mass=11.36,
        i_zz=0.1401,
        i_yy=0.6671e-2,
        lag=(37.1, 232.7, 651.9, 1277.1, 2111.1),
        flap=(8.1, 50.7, 142.1, 278.5, 460.3),
        torsion=(180.2, 540.6, 900.9, 1261.3, 1621.7),
    ),
}


def case(name: str, modes=(4, 4, 2), **overrides) -> _core.Rotor:
    """A paper case as a :class:`~rotormodes.Rotor`.

    ``name`` is one of ``"I"``, ``"II"``, ``"III"``, ``"I-special"``; ``modes``
    the cantilever modes per family (lag, flap, torsion); any Table 1
    parameter may be overridden by name (``k_y``, ``k_c``, ``delta3_deg``,
    ``h``, ``k_sxi``, ``c_xi``, ...; SI units, ``inf`` for rigid).
    """
    return _core.paper_case(name, modes, **overrides)
