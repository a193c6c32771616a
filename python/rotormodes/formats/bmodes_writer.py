"""A :class:`~rotormodes.Blade` written as a BModes deck (the main
``.bmi`` file and its section-properties file)."""

from __future__ import annotations

import pathlib

import numpy as np

from .. import _core
from ._parse import _error
from .bmodes import _HUB_CONN, _MULT, _TIP, SEC_COLUMNS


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
