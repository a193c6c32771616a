"""The section offsets, axial stiffness, inertia twist and tip-mass geometry
of BModes decks and ElastoDyn blade files, mapped to the
:class:`~rotormodes.Blade` constructor's arguments; whatever our model does
not carry is gathered into one :class:`rotormodes.InputError` listing every
field with its file and line (docs/input-format.md, "Other formats").

Signs are the files' own. BModes (and pybmodes) negate the structural twist
and every offset together for a wind-turbine blade (``id_form = 1``), which
changes no frequency (the modes depend neither on the sign of all offsets
together nor on that of all twists together: docs/theory.md §2) and only
mirrors the flap deflection in the mode shapes.
"""

from __future__ import annotations

import numpy as np

from . import _core

# BModes section columns and tip-mass fields we now read (the rest of the
# deck is read by rotormodes.formats).
OFFSET_COLUMNS = {"cg_offst": "cg_offset", "tc_offst": "tension_offset", "sc_offst": "shear_offset"}
TIP_PRODUCTS = ("ixy_tip", "izx_tip", "iyz_tip")


def refused_error(items, what="fields our model does not carry"):
    """One :class:`~rotormodes.InputError` for every ``(file, line, field,
    value, reason)`` in ``items``: its message lists them all; ``field``,
    ``value``, ``line`` and ``file`` are the first one's, ``refused`` the
    whole list (dicts with those keys and ``reason``)."""
    lines = [f"  {f}, line {ln}: `{fld}` = {val}: {why}" for f, ln, fld, val, why in items]
    names = ", ".join(repr(i[2]) for i in items)
    msg = (
        f"{len(items)} {what}:\n"
        + "\n".join(lines)
        + f"\npass ignore=({names},) to drop them knowingly"
    )
    err = _core.InputError(msg)
    f0, l0, fld0, v0, _ = items[0]
    err.file, err.line, err.field, err.value = str(f0), l0, fld0, str(v0)
    err.refused = [
        {"file": str(f), "line": ln, "field": fld, "value": str(val), "reason": why}
        for f, ln, fld, val, why in items
    ]
    return err


def bmodes_fields(deck, ignore):
    """Constructor arguments from a :class:`~rotormodes.formats.BModesDeck`'s
    offsets, axial stiffness, inertia twist and tip mass, fields in
    ``ignore`` dropped; raises one error for what cannot be carried."""
    v, s, raw = deck.values, deck.sections, deck.raw_sections
    refused = []
    out = {}
    for col, kw in OFFSET_COLUMNS.items():
        if col not in ignore:
            out[kw] = s[col]
    if "axial_stff" not in ignore:
        out["ea"] = s["axial_stff"]
        for i in np.nonzero(s["axial_stff"] <= 0)[0]:
            line = deck.sec_lines[i]
            value = raw["axial_stff"][i]
            refused.append((deck.sec_path, line, "axial_stff", value, "not positive"))
    if "tw_iner" not in ignore:
        out["inertia_twist_deg"] = s["tw_iner"]
    tip = {
        f: (0.0 if f in ignore else v[f])
        for f in ("tip_mass", "cm_loc", "cm_axial", "ixx_tip", "iyy_tip", "izz_tip")
    }
    for f in TIP_PRODUCTS:
        if v[f] != 0.0 and f not in ignore:
            refused.append(
                (
                    deck.path,
                    deck.lines[f],
                    f,
                    f"{v[f]:g}",
                    "products of inertia of the tip mass are not in our model "
                    "(its inertias are principal in the tip section's axes)",
                )
            )
    geometry = [f for f in ("cm_loc", "cm_axial", "ixx_tip", "iyy_tip", "izz_tip") if tip[f] != 0]
    if tip["tip_mass"] == 0 and geometry:
        for f in geometry:
            refused.append(
                (deck.path, deck.lines[f], f, f"{v[f]:g}", "tip-mass geometry without a tip mass")
            )
    if refused:
        raise refused_error(refused)
    if tip["tip_mass"] > 0:
        length = v["radius"] - v["hub_rad"]
        out["point_masses"] = [
            {
                "s": length,
                "mass": tip["tip_mass"],
                "chordwise": tip["cm_loc"],
                "axial": tip["cm_axial"],
                # About the blade axis (torsion), the chord (flap), its normal (lag).
                "inertia": (tip["izz_tip"], tip["iyy_tip"], tip["ixx_tip"]),
            }
        ]
    return out


# ElastoDyn (FAST v7 and later) distributed-property columns we read, and
# those our model cannot carry (refused when nonzero).
ED_READ = {
    "GJStff": "gj",
    "EAStff": "ea",
    "FlpIner": "i_yy",
    "EdgIner": "i_zz",
    "EdgcgOf": "cg_offset",
}
ED_REFUSED = {
    "FlpcgOf": "a c.g. offset normal to the chord",
    "FlpEAOf": "an elastic-axis offset normal to the chord",
    "PrecrvRef": "a curved (precurved) blade",
    "PreswpRef": "a swept blade",
    "Alpha": "a bending-twist coupling coefficient",
}


def elastodyn_fields(path, cols, n, row_line, ignore):
    """Constructor arguments from an ElastoDyn blade file's optional
    columns (``cols``: name -> values over ``n`` stations, ``row_line(i)``
    the line of station ``i``): torsion stiffness, axial stiffness, mass
    moments of inertia, the edgewise c.g. and elastic-axis offsets
    (``EdgEAOf`` as both the shear and the tension centre: ElastoDyn's
    elastic axis); refused columns listed as ``(file, line, field, value,
    reason)``."""
    out, refused = {}, []
    for c, kw in ED_READ.items():
        if c in cols and c not in ignore:
            out[kw] = cols[c]
    if "EdgEAOf" in cols and "EdgEAOf" not in ignore:
        out["shear_offset"] = cols["EdgEAOf"]
        out["tension_offset"] = cols["EdgEAOf"]
    for c, what in ED_REFUSED.items():
        if c in cols and c not in ignore:
            for i in np.nonzero(cols[c][:n])[0]:
                refused.append(
                    (path, row_line(int(i)), c, f"{cols[c][i]:g}", f"{what} is not in our model")
                )
    return out, refused
