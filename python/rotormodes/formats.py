"""Blade data in other programs' formats: the BModes deck (main ``.bmi``
file + section-properties file, as read by BModes and pybmodes) and the
OpenFAST ElastoDyn blade file.

Reading is I/O only: the values are checked, converted to SI and passed to
the :class:`~rotormodes.Blade` constructor and the retention builders.
Every property field the deck carries is used: the c.g., tension-centre and
shear-centre offsets, the axial stiffness (carried; the blade is
inextensible), the inertia twist and the tip mass with its offsets and
inertias (``_deck_fields``). What our model does not represent (products of
inertia of the tip mass, towers and their supports) raises one
:class:`rotormodes.InputError` listing every such field with its file and
line, unless the caller names the fields in ``ignore=`` to drop them
knowingly (``ignore=`` drops any field the same way). Output-only options
(``Echo``, ``modepr``, ``TabDelim``, ``mid_node_tw``) and BModes'
finite-element mesh (``nselt``, ``el_loc``: our blade is discretized by
its mode counts, ``modes=``) carry no property and are not used.

BModes conventions (Bir, NREL/CP-500-39133, 2005; pybmodes' sample decks):
``radius`` is the tip radius and ``hub_rad`` the radius of the blade root,
our attachment; ``sec_loc`` is the span fraction of the flexible length
``radius - hub_rad``; ``flp_iner`` is the mass moment of inertia per length
about the chordwise axis (our ``i_yy``) and ``edge_iner`` about the
flapwise axis (our ``i_zz``); ``hub_conn`` 1 is a cantilevered root and
4 a pinned root (flap and lag slopes free, pitch held).
"""

from __future__ import annotations

import math
import pathlib
import re
from collections.abc import Iterable

import numpy as np

from . import _core
from ._deck_fields import bmodes_fields, elastodyn_fields, refused_error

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


def _error(msg, *, file=None, line=None, field=None, value=None) -> _core.InputError:
    where = f"{file}" + (f", line {line}" if line is not None else "")
    err = _core.InputError(f"{where}: {msg}" if file is not None else msg)
    err.field = field
    err.value = None if value is None else str(value)
    err.line = line
    err.file = None if file is None else str(file)
    return err


def _float(token, *, file, line, field) -> float:
    try:
        v = float(token.strip().strip("'\"").replace("d", "e").replace("D", "E"))
    except ValueError:
        raise _error(
            f"`{field}`: expected a number, found {token!r}",
            file=file,
            line=line,
            field=field,
            value=token,
        ) from None
    if not math.isfinite(v):
        raise _error(
            f"`{field}`: {token!r} is not finite", file=file, line=line, field=field, value=token
        )
    return v


def _int(token, *, file, line, field) -> int:
    v = _float(token, file=file, line=line, field=field)
    if v != int(v):
        raise _error(
            f"`{field}`: expected an integer, found {token!r}",
            file=file,
            line=line,
            field=field,
            value=token,
        )
    return int(v)


def _count(token, *, file, line, field, rows, at_end) -> int:
    """A station count: an integer >= 2 and at most ``rows``, the non-blank
    lines the table has (checked before anything is allocated)."""
    n = _int(token, file=file, line=line, field=field)
    if n < 2:
        raise _error(
            f"`{field}` = {token.strip()}: at least two stations are needed",
            file=file,
            line=line,
            field=field,
            value=token.strip(),
        )
    if n > rows:
        raise _error(
            f"`{field}` = {token.strip()} (line {line}) but the table ends after {rows} "
            "stations (truncated table)",
            file=file,
            line=at_end,
            field=field,
            value=token.strip(),
        )
    return n


class _Lines:
    """BModes' line-ordered reader: a value precedes its label; ``!`` starts
    a comment outside quotes. Tracks 1-based line numbers for errors."""

    def __init__(self, path: pathlib.Path):
        self.file = path
        try:
            text = path.read_text(encoding="latin-1")
        except OSError as e:
            raise _error(
                f"cannot read the file ({e.strerror})", file=path, field="path", value=path
            ) from None
        self.lines = [_strip_comment(x) for x in text.splitlines()]
        self.pos = 0

    def skip(self, n=1):
        self.pos += n

    def _next_nonblank(self, field):
        while self.pos < len(self.lines) and not self.lines[self.pos].strip():
            self.pos += 1
        if self.pos >= len(self.lines):
            raise _error(
                f"the file ends where `{field}` was expected (truncated?)",
                file=self.file,
                line=len(self.lines),
                field=field,
            )
        line = self.pos + 1
        tokens = self.lines[self.pos].split()
        self.pos += 1
        return line, tokens

    def var(self, field):
        """(line, first token) of the next non-blank line."""
        line, tokens = self._next_nonblank(field)
        return line, tokens[0]

    def array(self, n, field):
        line, tokens = self._next_nonblank(field)
        if len(tokens) < n:
            raise _error(
                f"`{field}`: expected {n} values on the line, found {len(tokens)}",
                file=self.file,
                line=line,
                field=field,
                value=len(tokens),
            )
        return line, tokens[:n]


def _strip_comment(line: str) -> str:
    quote = None
    for i, ch in enumerate(line):
        if ch in "'\"":
            quote = None if quote == ch else (ch if quote is None else quote)
        elif ch == "!" and quote is None:
            return line[:i]
    return line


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


def _construct(ctor, file, kwargs, basis, lines=None):
    """``ctor(**kwargs)``, its errors on ``file``; an error on station ``i``
    of a column (``mass[3]``) at ``lines[i]`` when the stations' lines are
    given."""
    from .io import _from_file

    if basis is not None:
        kwargs["basis"] = basis
    try:
        return _from_file(file, lambda: ctor(**kwargs))
    except _core.InputError as e:
        line = None
        station = re.fullmatch(r"[A-Za-z_]\w*\[(\d+)\]", e.field or "")
        if lines is not None and station and int(station.group(1)) < len(lines):
            line = lines[int(station.group(1))]
        err = _error(str(e), file=file, line=line, field=e.field, value=e.value)
        raise err from None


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


def blade_to_bmodes(self: _core.Blade, path, rpm=0.0, hub_conn=1, n_el=40) -> pathlib.Path:
    """Writes the blade as a BModes deck: ``path`` (the ``.bmi`` file) and
    ``<stem>_sec_props.dat`` beside it. ``rpm`` (rpm) and ``hub_conn`` (1
    cantilevered, 4 pinned) are written to the deck's general block;
    ``n_el`` is BModes' number of beam elements (its discretization, evenly
    spaced). The offsets, the inertia twist and the axial stiffness are
    written as the blade carries them (an infinite axial stiffness as 1e6
    times the largest bending stiffness over the length squared: effectively
    inextensible); a point mass at the tip as the tip mass, with its
    chordwise and axial offsets and inertias. Point masses elsewhere, or
    with an offset normal to the chord, cannot be written. Returns ``path``.
    """
    path = pathlib.Path(path)
    if hub_conn not in _HUB_CONN:
        raise _error(
            f"`hub_conn` = {hub_conn}: 1 (cantilevered) or 4 (pinned)",
            field="hub_conn",
            value=hub_conn,
        )
    s = self.sections
    length = self.length
    masses = self.point_masses
    at_tip = [p for p in masses if abs(p["s"] - length) <= 1e-12 * length]
    if len(masses) > 1 or len(masses) != len(at_tip) or any(p["normal"] for p in masses):
        raise _error(
            f"the blade carries {len(masses)} point mass(es); a BModes deck holds one, at "
            "the tip, offset along the chord and the axis only: write the sections only",
            field="point_masses",
            value=len(masses),
        )
    tip = at_tip[0] if at_tip else None
    big = 1e6 * max(float(np.max(s["ei_flap"])), float(np.max(s["ei_lag"]))) / length**2
    ea_col = np.where(np.isfinite(s["ea"]), s["ea"], big)
    sec = path.with_name(path.stem + "_sec_props.dat")
    rows = "\n".join(
        " ".join(f"{x:.10e}" for x in (sp / length, tw, twi, m, iy, iz, ef, el, gj, ea, cg, sc, tc))
        for sp, tw, twi, m, iy, iz, ef, el, gj, ea, cg, sc, tc in zip(
            s["span"],
            s["twist_deg"],
            s["inertia_twist_deg"],
            s["mass"],
            s["i_yy"],
            s["i_zz"],
            s["ei_flap"],
            s["ei_lag"],
            s["gj"],
            ea_col,
            s["cg_offset"],
            s["shear_offset"],
            s["tension_offset"],
            strict=True,
        )
    )
    sec.write_text(
        "section properties written by rotormodes\n"
        f"{len(s['span'])}   n_secs:  number of stations (-)\n\n"
        + "  ".join(SEC_COLUMNS)
        + "\n(-) (deg) (deg) (kg/m) (kg-m) (kg-m) (Nm^2) (Nm^2) (Nm^2) (N) (m) (m) (m)\n"
        + rows
        + "\n"
    )
    general = {
        "Echo": "false",
        "beam_type": "1",
        "rot_rpm": f"{rpm:.10g}",
        "rpm_mult": "1.0",
        "radius": f"{self.radius:.12g}",
        "hub_rad": f"{self.attachment:.12g}",
        "precone": "0.",
        "bl_thp": "0.",
        "hub_conn": str(hub_conn),
        "modepr": "20",
        "TabDelim": "t",
        "mid_node_tw": "f",
    }
    el = " ".join(f"{x:.8f}" for x in np.linspace(0.0, 1.0, n_el + 1))
    tip_values = {}
    if tip is not None:
        j_xx, j_yy, j_zz = tip["inertia"]
        tip_values = dict(
            tip_mass=float(tip["mass"]),
            cm_loc=float(tip["chordwise"]),
            cm_axial=float(tip["axial"]),
            ixx_tip=float(j_zz),
            iyy_tip=float(j_yy),
            izz_tip=float(j_xx),
        )
    out = [
        "==========================   Main Input File   ==========================",
        "written by rotormodes",
        "",
        "--------- General parameters ---------------------------------------------",
        *(f"{val:<14} {key}" for key, val in general.items()),
        "",
        "--------- Blade-tip mass properties --------------------------------------",
        *(f"{tip_values.get(key, 0.0)!r:<14} {key}" for key in _TIP),
        "",
        "--------- Distributed-property identifiers -------------------------------",
        f"{'1':<14} id_mat",
        f"'{sec.name}' sec_props_file",
        "",
        "Property scaling factors..............................",
        *(f"{'1.0':<14} {key}" for key in _MULT),
        "",
        "--------- Finite element discretization ----------------------------------",
        f"{n_el:<14} nselt",
        "el_loc: element boundary nodes, normalized by the blade length",
        el,
        "",
        "END of Main Input File Data",
        "",
    ]
    path.write_text("\n".join(out))
    return path


# ElastoDyn blade file -------------------------------------------------------

_ED_SCALARS = (
    "NBlInpSt",
    "BldFlDmp(1)",
    "BldFlDmp(2)",
    "BldEdDmp(1)",
    "FlStTunr(1)",
    "FlStTunr(2)",
    "AdjBlMs",
    "AdjFlSt",
    "AdjEdSt",
)
_ED_REQUIRED = ("BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff")


def _ed_scalars(path: pathlib.Path, lines):
    """Label-based scalars of an ElastoDyn file: ``value label - comment``."""
    out, where = {}, {}
    for i, raw in enumerate(lines):
        tokens = raw.split()
        if len(tokens) >= 2 and tokens[1] not in out:
            out[tokens[1]], where[tokens[1]] = tokens[0], i + 1
    return out, where


def blade_from_elastodyn(
    path,
    *,
    gj=None,
    i_yy=None,
    i_zz=None,
    radius=None,
    attachment=None,
    modes=None,
    basis=None,
    ignore=(),
) -> _core.Blade:
    """A blade from an OpenFAST ElastoDyn blade file: span fraction
    ``BlFract``, structural twist ``StrcTwst`` (deg), mass per length
    ``BMassDen`` (kg/m) scaled by ``AdjBlMs``, flap and edge stiffness
    ``FlpStff``, ``EdgStff`` (N·m²) scaled by ``AdjFlSt``, ``AdjEdSt``.

    ElastoDyn has no torsion data: ``gj`` (N·m²) and the mass moments of
    inertia per length ``i_yy``, ``i_zz`` (kg·m) must be given, each a
    number or an array over the file's stations, unless the file has the
    FAST v7 columns ``GJStff``, ``FlpIner``, ``EdgIner``; those files' axial
    stiffness ``EAStff`` (N) is carried, the edgewise c.g. offset
    ``EdgcgOf`` and elastic-axis offset ``EdgEAOf`` (the shear and tension
    centre) are read as the section offsets (m); their flapwise offsets,
    ``Alpha``, ``PrecrvRef`` and ``PreswpRef`` are refused when nonzero, in
    one error with the structural damping. ``path`` may be the main
    ElastoDyn file, whose ``TipRad`` and ``HubRad`` (m) give the radius and
    the attachment and whose ``BldFile(1)`` names the blade file; for a
    blade file give ``radius`` and ``attachment`` (m). ElastoDyn's
    structural damping (``BldFlDmp``, ``BldEdDmp``, % of critical of its
    own assumed modes) is not in our model: nonzero values raise unless
    named in ``ignore``; the modal stiffness tuners must be 1. The
    ``PitchAxis`` column (aerodynamic layout) and ElastoDyn's mode-shape
    polynomials (its results, not properties) are not used. ``modes``:
    (lag, flap, torsion) mode counts; ``basis``: "cantilever" or
    "enriched", passed to the Blade constructor when given.
    """
    path = pathlib.Path(path)
    ignore = set(ignore)
    text = _read_text(path)
    scal, where = _ed_scalars(path, text)
    if "TipRad" in scal:
        main = path
        radius = _float(scal["TipRad"], file=main, line=where["TipRad"], field="TipRad")
        attachment = _float(scal["HubRad"], file=main, line=where["HubRad"], field="HubRad")
        key = "BldFile(1)" if "BldFile(1)" in scal else "BldFile1"
        if key not in scal:
            raise _error(
                "no `BldFile(1)` in the main ElastoDyn file", file=main, field="BldFile(1)"
            )
        name = scal[key].strip("'\"").replace("\\", "/")
        path = pathlib.Path(name) if pathlib.Path(name).is_absolute() else main.parent / name
        if not path.is_file():
            raise _error(
                f"`{key}`: the blade file {name!r} does not exist (looked for {path})",
                file=main,
                line=where[key],
                field=key,
                value=name,
            )
        text = _read_text(path)
        scal, where = _ed_scalars(path, text)
    if radius is None or attachment is None:
        raise _error(
            "an ElastoDyn blade file has no radius: give `radius` and `attachment` (m), "
            "or pass the main ElastoDyn file",
            file=path,
            field="radius",
        )
    values = {}
    for f in _ED_SCALARS:
        if f not in scal:
            raise _error(f"`{f}` is missing", file=path, field=f)
        values[f] = _float(scal[f], file=path, line=where[f], field=f)
    refused = [
        (path, where[f], f, f"{values[f]:g} %", "structural damping is not in our model")
        for f in ("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)")
        if values[f] != 0 and f not in ignore
    ]
    for f in ("AdjBlMs", "AdjFlSt", "AdjEdSt"):
        if values[f] <= 0:
            raise _error(
                f"`{f}` = {scal[f]}: a scaling factor of the blade properties must be positive",
                file=path,
                line=where[f],
                field=f,
                value=scal[f],
            )
    for f in ("FlStTunr(1)", "FlStTunr(2)"):
        if values[f] != 1:
            raise _error(
                f"`{f}` = {values[f]:g}: ElastoDyn's modal stiffness tuner has no "
                "counterpart in a section-property model (must be 1)",
                file=path,
                line=where[f],
                field=f,
                value=values[f],
            )
    head = next((i for i, x in enumerate(text) if "BlFract" in x.split()), None)
    if head is None:
        raise _error("no `BlFract` column header", file=path, field="BlFract")
    names = text[head].split()
    for c in _ED_REQUIRED:
        if c not in names:
            raise _error(f"the column `{c}` is missing", file=path, line=head + 1, field=c)
    _ed_units(path, names, text, head)
    rows = 0
    while head + 2 + rows < len(text) and _is_number((text[head + 2 + rows].split() or ["x"])[0]):
        rows += 1
    n = _count(
        scal["NBlInpSt"],
        file=path,
        line=where["NBlInpSt"],
        field="NBlInpSt",
        rows=rows,
        at_end=min(head + 3 + rows, len(text)),
    )
    cols = {c: np.empty(n) for c in names}
    for i in range(n):
        ln = head + 2 + i
        tokens = text[ln].split() if ln < len(text) else []
        if len(tokens) < len(names) or not _is_number(tokens[0]):
            raise _error(
                f"`NBlInpSt` = {n} but station {i + 1} is missing or short (truncated table)",
                file=path,
                line=min(ln + 1, len(text)),
                field="NBlInpSt",
                value=n,
            )
        for c, tok in zip(names, tokens, strict=False):
            cols[c][i] = _float(tok, file=path, line=ln + 1, field=c)
        if i > 0 and cols["BlFract"][i] <= cols["BlFract"][i - 1]:
            raise _error(
                f"`BlFract` = {cols['BlFract'][i]:g} at station {i + 1} does not increase",
                file=path,
                line=ln + 1,
                field="BlFract",
                value=cols["BlFract"][i],
            )
        for c in ("BMassDen", "FlpStff", "EdgStff"):
            if cols[c][i] < 0 or (c != "BMassDen" and cols[c][i] == 0):
                raise _error(
                    f"`{c}` = {cols[c][i]:g} at station {i + 1} must be "
                    + ("non-negative" if c == "BMassDen" else "positive"),
                    file=path,
                    line=ln + 1,
                    field=c,
                    value=cols[c][i],
                )
    cols = {c: v[:n] for c, v in cols.items()}
    extra, more = elastodyn_fields(path, cols, n, lambda i: head + 3 + i, ignore)
    refused += more
    if refused:
        raise refused_error(refused)
    given = {"gj": gj, "i_yy": i_yy, "i_zz": i_zz}
    for name, value in given.items():
        if value is None and name not in extra:
            raise _error(
                f"`{name}` is needed: this ElastoDyn file has no "
                f"{ {'gj': 'GJStff', 'i_yy': 'FlpIner', 'i_zz': 'EdgIner'}[name] } column",
                file=path,
                field=name,
            )
        if value is not None and name in extra:
            raise _error(
                f"`{name}` is given twice: by the argument and by the file's column",
                file=path,
                field=name,
            )
        if value is not None:
            extra[name] = _per_station(name, value, n, path)
    length = float(radius) - float(attachment)
    kwargs = dict(
        radius=float(radius),
        attachment=float(attachment),
        span=cols["BlFract"] * length,
        mass=cols["BMassDen"] * values["AdjBlMs"],
        ei_flap=cols["FlpStff"] * values["AdjFlSt"],
        ei_lag=cols["EdgStff"] * values["AdjEdSt"],
        twist_deg=cols["StrcTwst"],
        modes=modes,
        **extra,
    )
    lines = [head + 3 + i for i in range(n)]
    return _construct(_core.Blade, path, kwargs, basis, lines)


# The SI units of the ElastoDyn columns read, as ElastoDyn's own files spell
# them; compared without case, brackets, spaces and the marks - . * ^ ·
# (so "(N-m^2)" and "(Nm2)" are "(Nm^2)").
_ED_UNITS = {
    "BlFract": "(-)",
    "PitchAxis": "(-)",
    "StrcTwst": "(deg)",
    "BMassDen": "(kg/m)",
    "FlpStff": "(Nm^2)",
    "EdgStff": "(Nm^2)",
    # FAST v7's further columns, read when present.
    "GJStff": "(Nm^2)",
    "EAStff": "(N)",
    "FlpIner": "(kg m)",
    "EdgIner": "(kg m)",
    "EdgcgOf": "(m)",
    "EdgEAOf": "(m)",
    "FlpcgOf": "(m)",
    "FlpEAOf": "(m)",
}


def _unit_key(u: str) -> str:
    u = u.strip().strip("()[]").lower()
    u = "".join(ch for ch in u if ch not in " -.*^·")
    return {"degrees": "deg", "degree": "deg"}.get(u, u)


def _ed_units(path, names, text, head):
    """Refuses a units row (the line under the column names) in units other
    than SI: the file's values are read as they stand."""
    if head + 1 >= len(text):
        return
    units = text[head + 1].split()
    if units and _is_number(units[0]):
        return  # no units row: nothing to compare
    if len(units) != len(names):  # not column by column: refuse what is plainly not SI
        bad = next((u for u in units if any(x in u.lower() for x in ("lb", "ft", "slug"))), None)
        if bad is not None:
            raise _error(
                f"the units row gives {bad}: ElastoDyn blade files are read in SI units "
                f"({' '.join(_ED_UNITS[c] for c in names if c in _ED_UNITS)})",
                file=path,
                line=head + 2,
                field="units",
                value=bad,
            )
        return
    for c, u in zip(names, units, strict=True):
        si = _ED_UNITS.get(c)
        if si is not None and _unit_key(u) != _unit_key(si):
            raise _error(
                f"`{c}` is given in {u}: ElastoDyn blade files are read in SI units, "
                f"{si} for `{c}`; convert the column",
                file=path,
                line=head + 2,
                field=c,
                value=u,
            )


def _per_station(name, value, n, path):
    try:
        return np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    except (ValueError, TypeError):
        raise _error(
            f"`{name}`: expected a number or {n} values (one per station of the file)",
            file=path,
            field=name,
            value=np.shape(value),
        ) from None


def _is_number(tok: str) -> bool:
    try:
        float(tok.replace("D", "E").replace("d", "e"))
    except ValueError:
        return False
    return True


def _read_text(path: pathlib.Path) -> list[str]:
    try:
        return path.read_text(encoding="latin-1").splitlines()
    except OSError as e:
        raise _error(
            f"cannot read the file ({e.strerror})", file=path, field="path", value=path
        ) from None


_core.Blade.from_bmodes = staticmethod(blade_from_bmodes)
_core.Blade.from_elastodyn = staticmethod(blade_from_elastodyn)
_core.Blade.to_bmodes = blade_to_bmodes
_core.Rotor.from_bmodes = staticmethod(rotor_from_bmodes)
