"""Ground resonance: N identical blades on a hub that moves in x and y.

Each blade is represented by its lowest rotating lag modes from the
blade-on-retention model at every speed (hinges, springs, dampers, snubbers,
flexstraps all count); the coupled rotor-hub equations are written in
multiblade coordinates, where they are time-invariant for three or more
blades, and solved in the fixed frame (docs/theory.md §7). The physics is in
the Rust core; this module wraps the results, plots and writes.

>>> import rotormodes as rm
>>> rotor = rm.paper.case("II", c_xi=0.0)
>>> hub = dict(m_x=2000.0, m_y=1500.0, k_x=1.0e6, k_y=0.6e6, c_x=2.0e4, c_y=1.5e4)
>>> gr = rm.GroundResonance(rotor, blades=4, hub=hub)
>>> modes = gr.modes(rpm=286)
>>> sorted(set(modes.kind))[:3]
['collective lag', 'hub x', 'hub y']
"""

from __future__ import annotations

import math
import os
import pathlib
import re
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import _core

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


@dataclass(frozen=True)
class GroundResonanceModes:
    """Fixed-frame modes at one speed, sorted by frequency (real roots first).

    ``frequency`` is the damped frequency ``Im λ`` (rad/s) in the fixed
    frame, ``damping_ratio`` ``−Re λ/|λ|``, ``real_part`` ``Re λ`` (1/s, > 0
    grows), ``kind`` one of "regressing lag", "progressing lag", "hub x",
    "hub y", "collective lag", "reactionless lag"; ``labels`` are unique
    (blade mode number, harmonic); ``stable`` is ``Re λ ≤ tolerance``.
    ``blade`` is the rotating-frame blade model the modes were built from.
    ``rpm`` and ``omega`` (rad/s) are the rotor speed; ``eigenvalues``
    ``λ`` (1/s) the fixed-frame roots; ``blade_mode`` and ``harmonic`` each
    mode's blade mode (from 1; 0 for a hub mode) and multiblade harmonic
    (0 collective, 1 cyclic, the reactionless ones above); ``tolerance``
    (1/s) the stability threshold; ``least`` the label and damping ratio
    :meth:`least_damped` returns.
    """

    rpm: float
    omega: float
    eigenvalues: np.ndarray
    frequency: np.ndarray
    damping_ratio: np.ndarray
    real_part: np.ndarray
    stable: np.ndarray
    kind: list[str]
    labels: list[str]
    blade_mode: np.ndarray
    harmonic: np.ndarray
    tolerance: float
    blade: dict = field(repr=False)
    least: tuple[str, float] = field(repr=False, default=("", math.inf))
    _table: str = field(repr=False, default="")

    def __len__(self) -> int:
        return len(self.kind)

    @property
    def is_stable(self) -> bool:
        """True when every mode is stable."""
        return bool(np.all(self.stable))

    def table(self) -> str:
        """A printable table of the modes."""
        return self._table

    def least_damped(self) -> tuple[str, float]:
        """The label and damping ratio of the least damped mode of those
        ground resonance is about (the hub's and the blades' lag modes) or
        of any unstable one: a flap or torsion blade mode kept for its
        coupling keeps its own structural damping, which no lag damper sets
        (docs/theory.md §7, "Blade modes")."""
        label, zeta = self.least
        return label, float(zeta)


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


@dataclass(frozen=True)
class LagDamping:
    """The lag damper rate :meth:`GroundResonance.required_lag_damping`
    finds: ``value`` in the parameter's own units (``unit``; ``c_xi``: N·s/m), its
    equivalent rate on the lag angle ``angular_rate`` (N·m·s/rad), and the
    least damping ratio over the speed range at that value (``worst_*``)
    and with the parameter at 0 (``undamped_worst``). ``float(x)`` is
    ``x.value``.

    ``parameter`` is the damper parameter's name; ``worst_damping_ratio``,
    ``worst_rpm`` (rpm) and ``worst_label`` the least damped mode at
    ``value``; ``margin`` the damping ratio asked for; ``evaluations`` the
    number of speed solves spent; ``element`` the damper the parameter
    belongs to, in words, and ``unit`` the unit of ``value``."""

    parameter: str
    value: float
    angular_rate: float
    worst_damping_ratio: float
    worst_rpm: float
    worst_label: str
    margin: float
    undamped_worst: float
    evaluations: int
    unit: str = ""
    element: str = ""

    def __float__(self) -> float:
        return float(self.value)


@dataclass(frozen=True)
class Coleman:
    """Fixed-frame modes of the coupled rotor-hub system tracked over rotor
    speed, with the unstable speed bands.

    Arrays are (rpm x curve): ``frequency`` ``Im λ`` (rad/s),
    ``damping_ratio``, ``real_part`` ``Re λ`` (1/s). Curves are the modes at
    the reference speed (the speed with the fewest real roots, the highest
    of those), followed by their character (kinetic-energy shares) and,
    where two modes share it, their shapes; ``labels`` names them there,
    ``labels_at`` at every speed. ``rotating`` (rpm x blade mode) is each
    blade mode's rotating-frame damped frequency, whose fixed-frame images
    are ``|ω ± Ω|``; ``hub_frequencies`` the uncoupled ``√(k/M)`` in x and y
    with the blades' mass. ``bands`` holds each unstable band with its
    edges (rpm, refined), worst speed, growth rate and unstable modes.
    ``rpm`` are the speeds (rpm); ``kind`` each curve's character ("hub x",
    "regressing lag", ...); ``blade_mode``, ``harmonic`` and ``blade_kind``
    each curve's blade mode (from 1; 0 for hub), multiblade harmonic and the blade
    mode's name; ``reference`` the index of the reference speed;
    ``blades`` the number of blades. ``left_out`` (rpm x blade mode) is
    what each blade mode's real shape leaves out of its complex mode, and
    ``warnings`` names each blade mode where that passes 0.01 (near a
    flap-lag veer the coupled modes there are approximate; also issued as
    warnings by :meth:`GroundResonance.coleman`). ``represented`` (per rpm)
    is the fraction of the in-plane first moment of the blade's modes below
    3/rev that the kept blade modes carry; a warning names the speed where
    it falls below 0.9. The same blade modes are kept at every speed: the
    lowest ones up to the ``blade_modes``-th lag mode at the speed that
    needs the most (a flap mode below the lag mode, as at a flap-lag veer,
    is kept with it).
    """

    rpm: np.ndarray
    frequency: np.ndarray
    damping_ratio: np.ndarray
    real_part: np.ndarray
    kind: list[str]
    labels: list[str]
    labels_at: list[list[str]] = field(repr=False)
    blade_mode: np.ndarray = field(repr=False)
    harmonic: np.ndarray = field(repr=False)
    rotating: np.ndarray = field(repr=False)
    blade_kind: list[str] = field(repr=False)
    hub_frequencies: tuple[float, float] = (0.0, 0.0)
    bands: list[dict] = field(default_factory=list)
    reference: int = 0
    blades: int = 0
    left_out: np.ndarray = field(default=None, repr=False)
    represented: np.ndarray = field(default=None, repr=False)
    warnings: list[str] = field(default_factory=list, repr=False)

    @property
    def omega(self) -> np.ndarray:
        """Rotor speeds (rad/s)."""
        return self.rpm * np.pi / 30.0

    @property
    def unstable_bands(self) -> list[tuple[float, float]]:
        """The unstable speed bands ``(lo, hi)`` (rpm). A band that reaches
        an end of the speed range stops there (``bands[i]["open_lo"]``,
        ``["open_hi"]``)."""
        return [(float(b["lo"]), float(b["hi"])) for b in self.bands]

    @property
    def stable(self) -> bool:
        """True when no band was found."""
        return not self.bands

    def images(self) -> tuple[np.ndarray, np.ndarray]:
        """The fixed-frame images of the rotating-frame lag frequencies:
        ``|ω − Ω|`` (regressing) and ``ω + Ω`` (progressing), rpm x blade mode (rad/s)."""
        om = self.omega[:, None]
        return np.abs(self.rotating - om), self.rotating + om

    def rows(self):
        """Header and rows for a CSV: one row per rpm (frequencies, damping
        ratios, real parts of every curve)."""
        header = (
            ["rpm"]
            + [f"{k} (rad/s)" for k in self.labels]
            + [f"{k} zeta" for k in self.labels]
            + [f"{k} Re (1/s)" for k in self.labels]
        )
        body = [
            [
                float(r),
                *map(float, self.frequency[i]),
                *map(float, self.damping_ratio[i]),
                *map(float, self.real_part[i]),
            ]
            for i, r in enumerate(self.rpm)
        ]
        return header, body

    def plot(
        self, ax=None, damping=True, title=None, images=True, hub_lines=True, max_frequency=None
    ):
        """A Coleman diagram: fixed-frame frequencies ``Im λ`` against rotor
        speed, the unstable bands shaded, the rotating-frame lag
        frequencies' fixed-frame images ``|ω ± Ω|`` dashed (``images``) and
        the uncoupled hub frequencies dotted (``hub_lines``). ``damping``
        adds a panel below with the real parts ``Re λ`` (1/s; ``ax`` is then
        a pair of axes if given). ``max_frequency`` (rad/s) crops the
        frequency axis (default: the hub-coupled group); ``title``: the
        axes title. The legends stand outside the axes (the
        damping panel has its own); the hub labels are placed clear of the
        curves, one for equal hub frequencies (:func:`rotormodes.plot.coleman`).
        Returns the frequency axes."""
        from . import plot

        return plot.coleman(
            self,
            ax=ax,
            damping=damping,
            title=title,
            images=images,
            hub_lines=hub_lines,
            max_frequency=max_frequency,
        )


class GroundResonance:
    """``blades`` (≥ 3) identical blades of ``rotor`` on a hub moving in x
    and y (docs/theory.md §7).

    ``hub``: a dict with the hub's own effective masses ``m_x``, ``m_y``
    (kg), springs ``k_x``, ``k_y`` (N/m), and dampers ``c_x``, ``c_y``
    (N·s/m, default 0), or the path of a TOML file with a ``[hub]`` table;
    the model adds the blades' mass. Each blade is represented by its
    ``blade_modes`` lowest rotating lag modes, solved at every speed by the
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
        d = self._core.modes(rpm)
        table = d.pop("table")
        return GroundResonanceModes(**d, _table=table)

    def blade_model(self, rpm, full=False, count=None) -> dict:
        """The rotating-frame blade model at ``rpm``: ``mass``, ``damping``,
        ``stiffness`` (m x m), first moments ``s_r`` (radial), ``s_t`` (lead;
        kg·m per unit coordinate), the blade modes' ``eigenvalues`` and their
        ``partners``, ``kind``, ``imag_fraction`` (what the real shape leaves
        out of a complex mode), ``represented`` (the fraction of the in-plane
        first moment of the blade's modes below 3/rev the kept modes carry),
        ``blade_mass`` (kg). The modes are the blade's lowest up to its
        ``blade_modes``-th lag mode (a flap or torsion mode below it
        included). ``full=True``: every coordinate of the constrained blade
        (no modal truncation); ``count``: at least that many blade modes, the
        lowest others added, as a Coleman diagram over a range keeps them
        (``len(coleman.blade_kind)``)."""
        return self._core.blade_model(rpm, full, count)

    def coleman(self, rpm) -> Coleman:
        """A Coleman diagram over ``rpm`` (strictly increasing): every
        fixed-frame mode tracked, and the unstable bands with refined edges."""
        c = Coleman(**self._core.coleman(np.asarray(rpm, dtype=float)))
        from .results import _warn

        _warn(c.warnings)
        return c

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
        d = self._core.required_lag_damping(lo, hi, margin, parameter, n_rpm)
        return LagDamping(**d, unit=unit, element=element)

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
