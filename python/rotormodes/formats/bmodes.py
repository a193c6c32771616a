"""The BModes deck read: the main ``.bmi`` file and its section-properties
file, as a :class:`BModesDeck` and as a :class:`~rotormodes.Blade` or a
:class:`~rotormodes.Rotor` (conventions: :mod:`rotormodes.formats`)."""

from __future__ import annotations

import math
import pathlib
from collections.abc import Iterable

import numpy as np

from .. import _core
from .._deck_fields import bmodes_fields
from ._parse import _construct, _count, _error, _float, _int, _Lines

# The 13 columns of a BModes section-properties table, in order.
SEC_COLUMNS = (
    "sec_loc",
    "str_tw",
    "tw_iner",
    "mass_den",
    "flp_iner",
    "edge_iner",
    "flp_stff",
    "edge_stff",
    "tor_stff",
    "axial_stff",
    "cg_offst",
    "sc_offst",
    "tc_offst",
)
_GENERAL = (
    "Echo",
    "beam_type",
    "rot_rpm",
    "rpm_mult",
    "radius",
    "hub_rad",
    "precone",
    "bl_thp",
    "hub_conn",
    "modepr",
    "TabDelim",
    "mid_node_tw",
)
_TIP = (
    "tip_mass",
    "cm_loc",
    "cm_axial",
    "ixx_tip",
    "iyy_tip",
    "izz_tip",
    "ixy_tip",
    "izx_tip",
    "iyz_tip",
)
_MULT = (
    "sec_mass_mult",
    "flp_iner_mult",
    "lag_iner_mult",
    "flp_stff_mult",
    "edge_stff_mult",
    "tor_stff_mult",
    "axial_stff_mult",
    "cg_offst_mult",
    "sc_offst_mult",
    "tc_offst_mult",
)
# What each property multiplier must be (the offsets' and the axial
# stiffness's scale properties our model refuses or does not use).
_MULT_RANGE = {
    "sec_mass_mult": "positive",
    "flp_iner_mult": "non-negative",
    "lag_iner_mult": "non-negative",
    "flp_stff_mult": "positive",
    "edge_stff_mult": "positive",
    "tor_stff_mult": "positive",
}
# Section columns that must be non-negative, and those that must be positive.
_NONNEG = ("mass_den", "flp_iner", "edge_iner")
_POS = ("flp_stff", "edge_stff", "tor_stff")
_HUB_CONN = {1: "cantilevered", 4: "pinned"}


class BModesDeck:
    """A parsed BModes deck: ``values`` (field -> number or string),
    ``lines`` (field -> 1-based line in ``path``), the section table
    ``sections`` (column -> array, multipliers applied) with ``sec_lines``
    (station -> line in ``sec_path``)."""

    def __init__(self, path):
        path = pathlib.Path(path)
        r = _Lines(path)
        self.path, self.values, self.lines = path, {}, {}
        tokens = {}

        def take(field, conv):
            line, tok = r.var(field)
            if conv is bool:
                t = tok.strip("'\"").lower()
                if t not in ("t", "true", "f", "false"):
                    raise _error(
                        f"`{field}`: expected true or false, found {tok!r}",
                        file=path,
                        line=line,
                        field=field,
                        value=tok,
                    )
                v = t.startswith("t")
            elif conv is str:
                v = tok.strip("'\"").replace("\\", "/")
            else:
                v = conv(tok, file=path, line=line, field=field)
            self.values[field], self.lines[field], tokens[field] = v, line, tok

        r.skip(1)  # banner
        if r.pos >= len(r.lines):
            raise _error("the file is empty", file=path, line=1, field="title")
        self.title = r.lines[r.pos].strip()
        r.skip(3)  # title, blank, section header
        conv = {"Echo": bool, "TabDelim": bool, "mid_node_tw": bool}
        for f in _GENERAL:
            take(f, conv.get(f, _int if f in ("beam_type", "hub_conn", "modepr") else _float))
        r.skip(2)
        for f in _TIP:
            take(f, _float)
        r.skip(2)
        take("id_mat", _int)
        take("sec_props_file", str)
        r.skip(2)
        for f in _MULT:
            take(f, _float)
        for f, least in _MULT_RANGE.items():
            m = self.values[f]
            if m < 0 or (least == "positive" and m == 0):
                raise _error(
                    f"`{f}` = {tokens[f]}: a scaling factor of the section properties "
                    f"must be {least}",
                    file=path,
                    line=self.lines[f],
                    field=f,
                    value=tokens[f],
                )
        r.skip(2)
        take("nselt", _int)
        r.skip(1)
        n = self.values["nselt"]
        line, tokens = r.array(n + 1, "el_loc")
        self.values["el_loc"] = [_float(t, file=path, line=line, field="el_loc") for t in tokens]
        self.lines["el_loc"] = line
        v = self.values
        if v["beam_type"] != 1:
            raise _error(
                f"`beam_type` = {v['beam_type']}: only blades (1) are read; a tower deck "
                "and its supports (tension wires, platform) are not a rotor blade",
                file=path,
                line=self.lines["beam_type"],
                field="beam_type",
                value=v["beam_type"],
            )
        if v["id_mat"] != 1:
            raise _error(
                f"`id_mat` = {v['id_mat']}: only isotropic section properties (1) are read",
                file=path,
                line=self.lines["id_mat"],
                field="id_mat",
                value=v["id_mat"],
            )
        sec = pathlib.Path(v["sec_props_file"])
        self.sec_path = sec if sec.is_absolute() else path.parent / sec
        if not self.sec_path.is_file():
            raise _error(
                f"`sec_props_file`: the section-properties file {str(sec)!r} does not exist "
                f"(looked for {self.sec_path})",
                file=path,
                line=self.lines["sec_props_file"],
                field="sec_props_file",
                value=sec,
            )
        self.raw_sections, self.sec_lines = _read_sections(self.sec_path)
        mult = {
            "mass_den": "sec_mass_mult",
            "flp_iner": "flp_iner_mult",
            "edge_iner": "lag_iner_mult",
            "flp_stff": "flp_stff_mult",
            "edge_stff": "edge_stff_mult",
            "tor_stff": "tor_stff_mult",
            "axial_stff": "axial_stff_mult",
            "cg_offst": "cg_offst_mult",
            "sc_offst": "sc_offst_mult",
            "tc_offst": "tc_offst_mult",
        }
        self.sections = {
            c: self.raw_sections[c] * (v[mult[c]] if c in mult else 1.0) for c in SEC_COLUMNS
        }

    def refuse(self, ignore: Iterable[str] = ()) -> None:
        """Raises one error listing every field our model does not carry,
        fields named in ``ignore`` (field names) excepted."""
        self.fields(ignore)

    def fields(self, ignore: Iterable[str] = ()) -> dict:
        """The offsets, axial stiffness, inertia twist and tip mass as
        :class:`~rotormodes.Blade` arguments (``ignore``: fields to drop);
        raises one error for what our model does not carry."""
        ignore = set(ignore)
        unknown = ignore - set(SEC_COLUMNS) - set(_TIP)
        if unknown:
            raise _error(
                f"`ignore`: unknown field(s) {sorted(unknown)}",
                field="ignore",
                value=sorted(unknown),
            )
        return bmodes_fields(self, ignore)


def _read_sections(path: pathlib.Path):
    r = _Lines(path)
    r.skip(1)  # title
    line, n_tok = r.var("n_secs")
    _int(n_tok, file=path, line=line, field="n_secs")
    r.var("column header")
    r.var("column units")
    rows = sum(1 for x in r.lines[r.pos :] if x.strip())
    n = _count(n_tok, file=path, line=line, field="n_secs", rows=rows, at_end=len(r.lines))
    cols = {c: np.empty(n) for c in SEC_COLUMNS}
    lines = []
    for i in range(n):
        while r.pos < len(r.lines) and not r.lines[r.pos].strip():
            r.pos += 1
        if r.pos >= len(r.lines):
            raise _error(
                f"`n_secs` = {n} but the table ends after {i} stations (truncated table)",
                file=path,
                line=len(r.lines),
                field="n_secs",
                value=n,
            )
        line, tokens = r.array(len(SEC_COLUMNS), f"station {i + 1}")
        lines.append(line)
        for c, tok in zip(SEC_COLUMNS, tokens, strict=True):
            cols[c][i] = _float(tok, file=path, line=line, field=c)
        for c in _NONNEG:
            if cols[c][i] < 0:
                raise _error(
                    f"`{c}` = {cols[c][i]:g} at station {i + 1} is negative",
                    file=path,
                    line=line,
                    field=c,
                    value=cols[c][i],
                )
        for c in _POS:
            if cols[c][i] <= 0:
                raise _error(
                    f"`{c}` = {cols[c][i]:g} at station {i + 1} must be positive",
                    file=path,
                    line=line,
                    field=c,
                    value=cols[c][i],
                )
        if i > 0 and cols["sec_loc"][i] <= cols["sec_loc"][i - 1]:
            raise _error(
                f"`sec_loc` = {cols['sec_loc'][i]:g} at station {i + 1} does not increase "
                f"(previous {cols['sec_loc'][i - 1]:g})",
                file=path,
                line=line,
                field="sec_loc",
                value=cols["sec_loc"][i],
            )
    for i, want in ((0, 0.0), (n - 1, 1.0)):
        if abs(cols["sec_loc"][i] - want) > 1e-9:
            raise _error(
                f"`sec_loc` = {cols['sec_loc'][i]:g} at station {i + 1}: the table must "
                "run from the root (0) to the tip (1)",
                file=path,
                line=lines[i],
                field="sec_loc",
                value=cols["sec_loc"][i],
            )
    return cols, lines


def _blade_from_deck(deck: BModesDeck, modes, basis, ignore) -> _core.Blade:
    extra = deck.fields(ignore)
    v, s = deck.values, deck.sections
    radius, hub = v["radius"], v["hub_rad"]
    if not 0 <= hub < radius:
        raise _error(
            f"`hub_rad` = {hub:g} m must lie in [0, radius = {radius:g} m)",
            file=deck.path,
            line=deck.lines["hub_rad"],
            field="hub_rad",
            value=hub,
        )
    length = radius - hub
    tip = v["tip_mass"]
    if tip < 0:
        raise _error(
            f"`tip_mass` = {tip:g} kg is negative",
            file=deck.path,
            line=deck.lines["tip_mass"],
            field="tip_mass",
            value=tip,
        )
    kwargs = dict(
        radius=radius,
        attachment=hub,
        span=s["sec_loc"] * length,
        mass=s["mass_den"],
        i_yy=s["flp_iner"],
        i_zz=s["edge_iner"],
        ei_flap=s["flp_stff"],
        ei_lag=s["edge_stff"],
        gj=s["tor_stff"],
        twist_deg=s["str_tw"],
        modes=modes,
        **extra,
    )
    return _construct(_core.Blade, deck.sec_path, kwargs, basis, deck.sec_lines)


def blade_from_bmodes(path, modes=None, basis=None, ignore=()) -> _core.Blade:
    """A blade from a BModes deck (``path``: the main ``.bmi`` file; its
    section-properties file is found relative to it).

    Uses the tip radius ``radius`` (m), ``hub_rad`` as the attachment (m),
    every section column with its multiplier (span fraction, structural
    twist and inertia twist in deg, mass per length kg/m, flap and lag mass
    moments of inertia per length kg·m, flap and lag bending stiffnesses and
    the torsion stiffness N·m², axial stiffness N, c.g., shear-centre and
    tension-centre offsets m) and the tip mass (kg) at the tip with its
    chordwise (``cm_loc``) and axial (``cm_axial``) offsets (m) and its
    inertias ``izz_tip`` (torsion), ``iyy_tip`` (flap), ``ixx_tip`` (lag)
    (kg·m²), as BModes' user guide (NREL/TP-500-39133) defines them. The
    axial stiffness is carried (``Blade.sections["ea"]``): the blade stays
    inextensible. ``modes``: (lag, flap, torsion) mode counts; ``basis``:
    passed to the Blade constructor when given. Fields our model does not
    carry (the tip mass's products of inertia) raise one
    :class:`~rotormodes.InputError` listing each with its file and line,
    unless named in ``ignore`` (which drops any field knowingly). The
    rotor-level fields are read by :meth:`Rotor.from_bmodes`.
    """
    return _blade_from_deck(BModesDeck(path), modes, basis, ignore)


def rotor_from_bmodes(path, modes=None, basis=None, ignore=()) -> _core.Rotor:
    """A rotor from a BModes deck: the blade (:meth:`Blade.from_bmodes`), the
    root connection (``hub_conn`` 1: clamped; 4: pinned, i.e. flap and lag
    hinges at the attachment with the pitch held) and the operating point:
    ``rot_rpm × rpm_mult`` (rpm), ``precone`` as the coning angle and
    ``bl_thp`` as the collective pitch (deg). ``path``, ``modes``,
    ``basis`` and ``ignore`` as for :meth:`Blade.from_bmodes`.
    """
    deck = BModesDeck(path)
    blade = _blade_from_deck(deck, modes, basis, ignore)
    v = deck.values
    conn = v["hub_conn"]
    if conn not in _HUB_CONN:
        raise _error(
            f"`hub_conn` = {conn}: only 1 (cantilevered) and 4 (pinned) are root "
            "connections of a rotor blade in our model",
            file=deck.path,
            line=deck.lines["hub_conn"],
            field="hub_conn",
            value=conn,
        )
    if conn == 1:
        retention = _core.Retention.clamped()
    else:
        retention = (
            _core.Retention()
            .hinge(at=0.0, kind="both", name="root hinge")
            .angular("phi", k=math.inf, name="pitch held")
        )
    rpm = v["rot_rpm"] * v["rpm_mult"]
    if rpm < 0:
        raise _error(
            f"`rot_rpm` × `rpm_mult` = {rpm:g} rpm is negative",
            file=deck.path,
            line=deck.lines["rot_rpm"],
            field="rot_rpm",
            value=v["rot_rpm"],
        )
    return _core.Rotor(blade, retention).with_operating(
        rpm=rpm, collective_deg=v["bl_thp"], coning_deg=v["precone"]
    )
