"""Ground resonance: N identical blades on a hub that moves in x and y.

Each blade is represented by its lowest rotating lag modes, and the flap or
torsion modes that couple with them, from the
blade-on-retention model at every speed (hinges, springs, dampers, snubbers,
flexstraps all count); the coupled rotor-hub equations are written in
multiblade coordinates, where they are time-invariant for three or more
blades, and solved in the fixed frame (docs/theory.md §7). The physics is in
the Rust core, and so are the results (:class:`GroundResonanceModes`,
:class:`Coleman`, :class:`LagDamping`: typed results holding numpy arrays,
the Coleman diagram's ``|ω ± Ω|`` images among them); this module is the
model's Python face, names the lag damping element and writes the report
section.

>>> import rotormodes as rm
>>> rotor = rm.paper.case("II", c_xi=0.0)
>>> hub = dict(m_x=2000.0, m_y=1500.0, k_x=1.0e6, k_y=0.6e6, c_x=2.0e4, c_y=1.5e4)
>>> gr = rm.GroundResonance(rotor, blades=4, hub=hub)
>>> modes = gr.modes(rpm=286)
>>> sorted(set(modes.kind))[:3]
['collective lag', 'hub x', 'hub y']
"""

from __future__ import annotations

import os
import pathlib
import re
from typing import NamedTuple

import numpy as np

from . import _core
from ._core import Coleman, GroundResonanceModes, LagDamping

#: The hub of the worked example in docs/ground-resonance.md (the paper's
#: Case II blade, four blades): the hub's own effective masses (kg), springs
#: (N/m) and dampers (N·s/m), the blades' mass added by the model.
EXAMPLE_HUB = dict(m_x=2000.0, m_y=1500.0, k_x=1.0e6, k_y=0.6e6, c_x=2.0e4, c_y=1.5e4)


def load_hub(path) -> dict:
    """Reads a ``[hub]`` table (docs/input-format.md, "Hub") from the TOML
    file at ``path`` into a dict; a malformed file raises :class:`rotormodes.InputError`
    naming the file, the key and its line."""
    from .io import read_toml_text

    path = pathlib.Path(path)
    text = read_toml_text(path)
    try:
        return _core._GroundResonance.hub_from_toml(text)
    except _core.InputError as e:
        raise _core.InputError(f"{path}: {e}") from None


def _parts(retention) -> list[dict]:
    """Each retention part's ``name``, ``type`` and ``dof`` (an angular
    element's root angle), read from its TOML form."""
    parts = []
    for block in retention.to_toml().split("[[retention]]")[1:]:
        fields = dict(re.findall(r'^(name|type|dof) = "([^"]*)"', block, re.M))
        parts.append(fields)
    return parts


# A part type's lag damping parameter, its unit and how it acts, in the order
# the default prefers them.
_LAG_DAMPERS = {
    "lag_damper": ("c_xi", "N·s/m", "the lag damper `{}`'s viscous rate, along the damper"),
    "point": ("c", "N·s/m", "the point damper `{}`'s viscous rate at its point, along its axis"),
    "lag_snubber": ("c", "N·s/m", "the lag snubber `{}`'s viscous rate, along the snubber"),
    "angular": ("c", "N·m·s/rad", "the angular damper `{}`'s rate on the lag angle"),
}


def _lag_candidates(rotor) -> list[tuple[str, str, str, float]]:
    params = rotor.retention.params
    out = []
    for kind in _LAG_DAMPERS:
        short, unit, what = _LAG_DAMPERS[kind]
        for p in _parts(rotor.retention):
            if p.get("type") != kind or "name" not in p:
                continue
            name = p["name"]
            if kind == "angular" and p.get("dof") != "xi":
                continue
            if kind == "point":
                d = [abs(params.get(f"{name}.d{a}", 0.0)) for a in "xyz"]
                if d[1] < max(d[0], d[2]):
                    continue  # mostly radial or out of plane: not a lag damper
            key = f"{name}.{short}"
            if kind == "lag_damper" and "c_xi" in params and _count(rotor, kind) == 1:
                key = "c_xi"  # the Table-1 name, when one damper has it
            if key in params:
                out.append((key, what.format(name), unit, params[key]))
    return out


def _count(rotor, kind) -> int:
    return sum(p.get("type") == kind for p in _parts(rotor.retention))


def lag_damping_parameter(rotor) -> tuple[str, str, str]:
    """The rotor's lag damping element: ``(parameter, description, unit)``
    of the first of a ``lag_damper``'s ``c_xi``, an in-plane ``point``
    damper's ``c`` (N·s/m at its point), a ``lag_snubber``'s ``c`` or an
    ``angular`` damper's ``c`` on the lag angle (N·m·s/rad), preferring
    one that damps already. A rotor with none raises
    :class:`rotormodes.InputError` naming the retention's parts."""
    found = _lag_candidates(rotor)
    if not found:
        raise _core.InputError(
            "no lag damping element in the retention (a lag_damper, an in-plane point damper, "
            "a lag_snubber or an angular damper on xi); parts: "
            + ", ".join(rotor.retention.part_names)
            + "; name the parameter to vary"
        )
    damping = [c for c in found if c[3] > 0.0]
    key, what, unit, _ = (damping or found)[0]
    return key, what, unit


def _describe(rotor, parameter) -> tuple[str, str]:
    for key, what, unit, _ in _lag_candidates(rotor):
        if parameter == key or parameter.split(".")[-1] == key.split(".")[-1] == "c_xi":
            return what, unit
    return "", ""


class GroundResonance:
    """``blades`` (≥ 3) identical blades of ``rotor`` on a hub moving in x
    and y (docs/theory.md §7).

    ``hub``: a dict with the hub's own effective masses ``m_x``, ``m_y``
    (kg), springs ``k_x``, ``k_y`` (N/m), and dampers ``c_x``, ``c_y``
    (N·s/m, default 0), or the path of a TOML file with a ``[hub]`` table;
    the model adds the blades' mass. Each blade is represented by its
    ``blade_modes`` lowest rotating lag modes and the flap or torsion modes
    that couple with them (docs/theory.md §7), solved at every speed by the
    blade-on-retention model. ``collective_deg`` and ``coning_deg``
    (deg) default to the rotor's operating point; ``method`` is the blade
    solver's, as in :meth:`Rotor.modes`.
    """

    def __init__(
        self,
        rotor,
        blades,
        hub,
        blade_modes=1,
        *,
        collective_deg=None,
        coning_deg=None,
        method="lagrange",
    ):
        if isinstance(hub, (str, os.PathLike)):
            hub = load_hub(hub)
        self._core = _core._GroundResonance(
            rotor, blades, hub, blade_modes, collective_deg, coning_deg, method
        )

    @property
    def rotor(self):
        """The rotor (one blade on its retention)."""
        return self._core.rotor

    @property
    def blades(self) -> int:
        """Number of blades."""
        return self._core.blades

    @property
    def blade_modes(self) -> int:
        """Blade modes per blade."""
        return self._core.blade_modes

    @property
    def hub(self) -> dict:
        """The hub's own masses (kg), springs (N/m) and dampers (N·s/m)."""
        return self._core.hub

    @property
    def hub_masses(self) -> tuple[float, float]:
        """Hub masses with the mass each blade moves added (kg): the blade's,
        its root hardware's point masses (a cuff) and any flexbeam's, as the
        coupled solve adds it."""
        return self._core.hub_masses

    @property
    def hub_frequencies(self) -> tuple[float, float]:
        """Uncoupled hub frequencies ``√(k/M)`` with the masses of
        :attr:`hub_masses` (rad/s)."""
        return self._core.hub_frequencies

    def modes(self, rpm) -> GroundResonanceModes:
        """Fixed-frame modes at ``rpm`` (rpm), a :class:`GroundResonanceModes`."""
        return self._core.modes(rpm)

    def blade_model(self, rpm, full=False, count=None) -> dict:
        """The rotating-frame blade model at ``rpm``: ``mass``, ``damping``,
        ``stiffness`` (m x m), first moments ``s_r`` (radial), ``s_t`` (lead;
        kg·m per unit coordinate), the blade modes' ``eigenvalues`` and their
        ``partners``, ``kind``, ``imag_fraction`` (what the real shape leaves
        out of a complex mode), ``represented`` (the fraction of the in-plane
        first moment of the blade's modes below 3/rev the kept modes carry),
        ``blade_mass`` (kg). The modes are the blade's ``blade_modes``
        lowest lag modes and the flap or torsion modes below 3/rev (or below
        the last lag mode) that carry in-plane first moment. ``full=True``:
        every coordinate of the constrained blade (no modal truncation);
        ``count``: that many blade modes (never fewer than the lag modes),
        the lowest others added or the least coupled flap or torsion modes
        left out, as a Coleman diagram over a range
        keeps them (``len(coleman.blade_kind)``)."""
        return self._core.blade_model(rpm, full, count)

    def coleman(self, rpm) -> Coleman:
        """A Coleman diagram over ``rpm`` (strictly increasing): every
        fixed-frame mode tracked, and the unstable bands with refined edges."""
        return self._core.coleman(np.asarray(rpm, dtype=float))

    def required_lag_damping(self, rpm, margin=0.0, parameter=None, n_rpm=41) -> LagDamping:
        """The smallest value of the lag damper parameter ``parameter`` for
        which every mode keeps a damping ratio of at least ``margin`` over
        ``rpm = (lo, hi)`` (``n_rpm`` speeds, the least damped points
        refined). Root finding on the damping of the least stable mode
        (docs/theory.md §7). ``parameter`` is any retention damping
        parameter by name (``c_xi``, ``angular.c``, ``snubber_damper.c``);
        None: the rotor's lag damping element (:func:`lag_damping_parameter`),
        named in the result's ``parameter``, ``element`` and ``unit``."""
        try:
            lo, hi = rpm
        except (TypeError, ValueError):
            raise _core.InputTypeError(
                f"`rpm`: expected a (lo, hi) pair of rotor speeds, got {rpm!r}"
            ) from None
        if parameter is None:
            parameter, element, unit = lag_damping_parameter(self.rotor)
        else:
            element, unit = _describe(self.rotor, parameter)
        return self._core.required_lag_damping(lo, hi, margin, parameter, n_rpm, (unit, element))

    def __repr__(self) -> str:
        return (
            f"GroundResonance(blades={self.blades}, blade_modes={self.blade_modes}, hub={self.hub})"
        )


class ReportSection(NamedTuple):
    """A section of the paper report: ``title``, paragraphs ``text``,
    ``draw(plt) -> Figure``, ``csv = (header, rows)`` and a ``table =
    (header, rows)``."""

    title: str
    text: list[str]
    draw: object
    csv: tuple
    table: tuple


def worked_example(modes=(4, 4, 2), rpm=None):
    """The worked example of docs/ground-resonance.md: the paper's Case II
    blade, four blades, on :data:`EXAMPLE_HUB`. Returns a dict with the
    Coleman diagrams without the lag damper (``c_xi = 0``) and with Table 1's,
    and the required damper rate over 0-400 rpm."""
    from . import paper

    rpm = np.linspace(0.0, 400.0, 81) if rpm is None else np.asarray(rpm, dtype=float)
    table1 = paper.case("II", modes=modes)
    bare = paper.case("II", modes=modes, c_xi=0.0)
    gr0 = GroundResonance(bare, blades=4, hub=EXAMPLE_HUB)
    gr1 = GroundResonance(table1, blades=4, hub=EXAMPLE_HUB)
    need = gr1.required_lag_damping(rpm=(float(rpm[0]), float(rpm[-1])))
    grn = GroundResonance(paper.case("II", modes=modes, c_xi=need.value), blades=4, hub=EXAMPLE_HUB)
    return dict(
        without=gr0.coleman(rpm),
        table1=gr1.coleman(rpm),
        required=need,
        with_required=grn.coleman(rpm),
        table1_c_xi=float(table1.retention.params["c_xi"]),
    )


def report_section(modes=(4, 4, 2)) -> ReportSection:
    """The ground-resonance section of the paper report: the Case II blade
    on :data:`EXAMPLE_HUB`, its Coleman diagram without the lag damper, the
    unstable band, and the damper rate that removes it."""
    ex = worked_example(modes)
    c0, c1, need = ex["without"], ex["table1"], ex["required"]

    def bands(c):
        return ", ".join(f"{lo:.1f}-{hi:.1f} rpm" for lo, hi in c.unstable_bands) or "none"

    hub = ", ".join(f"{k} = {v:g}" for k, v in EXAMPLE_HUB.items())
    text = [
        "Ground resonance (an extension beyond the paper; docs/theory.md §7, "
        "docs/ground-resonance.md): four Case II blades, each represented by its first rotating "
        f"lag mode, on a hub with {hub} (kg, N/m, N·s/m; the blades' mass is added).",
        f"Without the lag damper (c_xi = 0) the regressing lag mode is unstable over "
        f"{bands(c0)}: hub damping alone cannot stabilize a soft in-plane rotor, and the growth "
        "rate peaks where the regressing lag frequency meets the hub frequencies.",
        f"With Table 1's damper (c_xi = {ex['table1_c_xi']:g} N·s/m) the band is {bands(c1)}. "
        f"The smallest damper rate that keeps every mode stable from 0 to 400 rpm is "
        f"c_xi = {need.value:.4g} N·s/m ({need.angular_rate:.4g} N·m·s/rad on the lag angle); "
        f"there the least damped mode ({need.worst_label}, {need.worst_rpm:.1f} rpm) is neutral.",
    ]
    header, rows = c0.rows()
    table = (
        ["c_xi (N·s/m)", "unstable bands", "largest growth rate (1/s)"],
        [
            ["0", bands(c0), f"{max((b['max_real_part'] for b in c0.bands), default=0.0):.4f}"],
            [
                f"{ex['table1_c_xi']:g}",
                bands(c1),
                f"{max((b['max_real_part'] for b in c1.bands), default=0.0):.4f}",
            ],
            [f"{need.value:.4g}", bands(ex["with_required"]), "0"],
        ],
    )

    def draw(plt):
        fig, axes = plt.subplots(
            2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]}
        )
        c0.plot(ax=axes, title="Ground resonance: Case II blades on the example hub, c_xi = 0")
        return fig

    return ReportSection(
        "Ground resonance: Case II blades on a hub", text, draw, (header, rows), table
    )
