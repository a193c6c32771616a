"""The OpenFAST ElastoDyn blade file (or the main ElastoDyn file naming
it) read as a :class:`~rotormodes.Blade`."""

from __future__ import annotations

import pathlib

import numpy as np

from .. import _core
from .._deck_fields import elastodyn_fields, refused_error
from ._parse import _construct, _count, _error, _float, _is_number, _per_station, _read_text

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
