"""Frequency placement on a Campbell diagram: crossings of the tracked
curves with the per-rev lines inside a band of rotor speeds, and the
stretches where a curve is closer than a margin to one (docs/theory.md §5,
"Frequency placement"). Computed by the Rust core (``_core._placement``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import _core
from .sensitivity import _is_number, _pair


@dataclass(frozen=True)
class Crossing:
    """A curve crossing a per-rev line: ``rpm`` of the crossing, the
    frequency there (``per_rev · Ω``, rad/s), and whether solves refined it
    (else it is interpolated between the diagram's speeds)."""

    curve: int
    kind: str
    per_rev: float
    rpm: float
    frequency: float
    refined: bool


@dataclass(frozen=True)
class NearMiss:
    """A stretch ``rpm_lo``-``rpm_hi`` (inside the band) where a curve is
    within the margin of a per-rev line, ``|ω/(nΩ) − 1| < margin``;
    ``closest`` is the least such distance (0 where it crosses)."""

    curve: int
    kind: str
    per_rev: float
    rpm_lo: float
    rpm_hi: float
    closest: float


@dataclass(frozen=True)
class Placement:
    """Result of :meth:`Campbell.placement`: ``crossings`` (a list of
    :class:`Crossing`) and ``near`` (a list of :class:`NearMiss`) for the
    per-rev lines ``per_rev`` inside ``rpm_band`` (rpm) with ``margin``;
    ``warnings``: notes (a band clipped to the diagram, a crossing left
    interpolated)."""

    per_rev: list[float]
    rpm_band: tuple[float, float]
    margin: float
    crossings: list[Crossing]
    near: list[NearMiss]
    warnings: list[str] = field(default_factory=list, repr=False)

    def _rows(self):
        rows = [
            (
                "crossing",
                c.curve,
                c.kind,
                c.per_rev,
                c.rpm,
                c.rpm,
                c.rpm,
                c.frequency,
                0.0,
                c.refined,
            )
            for c in self.crossings
        ]
        rows += [
            (
                "within margin",
                m.curve,
                m.kind,
                m.per_rev,
                None,
                m.rpm_lo,
                m.rpm_hi,
                None,
                m.closest,
                None,
            )
            for m in self.near
        ]
        return rows

    def to_pandas(self):
        """One row per crossing and per stretch within the margin: what,
        curve, kind, per_rev, rpm (crossings), rpm_lo, rpm_hi,
        frequency_rad_s (crossings), closest, refined."""
        import pandas as pd

        cols = [
            "what",
            "curve",
            "kind",
            "per_rev",
            "rpm",
            "rpm_lo",
            "rpm_hi",
            "frequency_rad_s",
            "closest",
            "refined",
        ]
        return pd.DataFrame(self._rows(), columns=cols)

    def table(self) -> str:
        """The crossings, then the stretches within the margin, as text."""
        lo, hi = self.rpm_band
        out = [f"per-rev placement, {lo:g}-{hi:g} rpm, margin {100 * self.margin:g} %"]
        if self.crossings:
            out.append("crossings:")
            for c in self.crossings:
                how = "" if c.refined else "  (interpolated)"
                out.append(
                    f"  {c.kind:<12} {c.per_rev:g}/rev at {c.rpm:9.2f} rpm"
                    f" ({c.frequency:.3f} rad/s){how}"
                )
        else:
            out.append("crossings: none in the band")
        if self.near:
            out.append(f"within {100 * self.margin:g} % of a per-rev line:")
            for m in self.near:
                out.append(
                    f"  {m.kind:<12} {m.per_rev:g}/rev from {m.rpm_lo:9.2f} to {m.rpm_hi:9.2f} rpm"
                    f" (closest {100 * m.closest:.2f} %)"
                )
        else:
            out.append(f"within {100 * self.margin:g} %: none")
        out += [f"note: {w}" for w in self.warnings]
        return "\n".join(out) + "\n"

    def _repr_html_(self) -> str:
        from ._html import table as _html_table

        def f(x, spec):
            return "" if x is None else format(x, spec)

        header = ["", "curve", "per rev", "rpm", "rpm from", "rpm to", "rad/s", "closest"]
        rows = [
            [r[0], r[2], f"{r[3]:g}", f(r[4], ".2f"), f(r[5], ".2f"), f(r[6], ".2f")]
            + [f(r[7], ".3f"), f"{100 * r[8]:.2f} %"]
            for r in self._rows()
        ]
        lo, hi = self.rpm_band
        caption = f"Per-rev placement, {lo:g}-{hi:g} rpm, margin {100 * self.margin:g} %"
        return _html_table(caption, header, rows, self.warnings)


def _numbers(field, value):
    """A list of numbers from a number sequence (``range(1, 7)``, a list, an
    array), or an ``InputTypeError`` naming ``field``."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise _core.InputTypeError(f"`{field}`: expected a sequence of numbers, got {value!r}")
    out = list(value)
    if not all(_is_number(x) for x in out):
        raise _core.InputTypeError(f"`{field}`: expected a sequence of numbers, got {value!r}")
    return [float(x) for x in out]


def placement(campbell, per_rev=range(1, 7), rpm_band=None, margin=0.1, refine=True) -> Placement:
    """See :meth:`Campbell.placement`."""
    src = campbell._source if refine else None
    kw = (
        {}
        if src is None
        else dict(zip(("rotor", "collective_deg", "coning_deg", "method"), src, strict=True))
    )
    d = _core._placement(
        campbell.rpm,
        campbell.frequency,
        list(campbell.kind),
        _numbers("per_rev", per_rev),
        rpm_band=None if rpm_band is None else _pair("rpm_band", rpm_band),
        margin=margin,
        **kw,
    )
    crossings = [
        Crossing(*x)
        for x in zip(
            d["crossing_curve"],
            d["crossing_kind"],
            d["crossing_per_rev"],
            d["crossing_rpm"],
            d["crossing_frequency"],
            d["crossing_refined"],
            strict=True,
        )
    ]
    near = [
        NearMiss(*x)
        for x in zip(
            d["near_curve"],
            d["near_kind"],
            d["near_per_rev"],
            d["near_rpm_lo"],
            d["near_rpm_hi"],
            d["near_closest"],
            strict=True,
        )
    ]
    warnings = list(d["warnings"])
    if refine and src is None:
        warnings.append("crossings interpolated: this Campbell diagram has no rotor to solve")
    return Placement(
        per_rev=list(d["per_rev"]),
        rpm_band=tuple(d["rpm_band"]),
        margin=float(d["margin"]),
        crossings=crossings,
        near=near,
        warnings=warnings,
    )
