"""The HTML tables of the results' rich display in notebooks
(``_repr_html_``): every result's table is written here."""

from __future__ import annotations

from html import escape

import numpy as np


def table(caption, header, rows, notes=()) -> str:
    """An HTML table (escaped text) for notebooks' rich display."""
    head = "".join(f"<th>{escape(str(h))}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{escape(str(c))}</td>" for c in row) + "</tr>" for row in rows
    )
    tail = "".join(f"<p><small>{escape(n)}</small></p>" for n in notes)
    return (
        f"<table><caption>{escape(caption)}</caption><thead><tr>{head}</tr></thead>"
        f"<tbody>{body}</tbody></table>{tail}"
    )


def fmt(x, spec=".4f") -> str:
    """``x`` formatted by ``spec``, "—" where it is not finite."""
    return "—" if not np.isfinite(x) else format(float(x), spec)


def modes(m) -> str:
    """The mode table of a ``Modes`` as HTML: name, natural frequency
    (rad/s, Hz), per rev, damping ratio, converged."""
    per_rev = m.per_rev
    rows = [
        (
            i + 1,
            m.labels[i],
            fmt(m.frequency[i]),
            fmt(m.frequency_hz[i]),
            "—" if per_rev is None else fmt(per_rev[i], ".3f"),
            fmt(m.damping_ratio[i], ".3e"),
            "yes" if m.converged[i] else "no (add modes)",
        )
        for i in range(len(m))
    ]
    caption = (
        f"Modes at {m.rpm:g} rpm ({m.omega:.3f} rad/s), collective "
        f"{m.collective_deg:g} deg, coning {m.coning_deg:g} deg"
    )
    header = ["#", "mode", "frequency (rad/s)", "frequency (Hz)", "per rev", "damping ratio"]
    notes = list(m.warnings)
    if m.n_zero_roots:
        notes.append(f"{m.n_zero_roots} zero root(s) not listed")
    return table(caption, [*header, "converged"], rows, notes)


def _tracked(caption, name, values, frequency, damping, kind, warnings_) -> str:
    header = [name] + [f"{k} (rad/s)" for k in kind] + [f"{k} ζ" for k in kind]
    rows = [
        [fmt(v, "g"), *(fmt(f) for f in frequency[i]), *(fmt(z, ".3e") for z in damping[i])]
        for i, v in enumerate(values)
    ]
    return table(caption, header, rows, warnings_)


def campbell(c) -> str:
    """A ``Campbell`` as an HTML table: one row per rotor speed (rpm), each
    curve's natural frequency (rad/s) and damping ratio."""
    caption = f"Campbell diagram: {len(c.kind)} curves over {len(c.rpm)} speeds"
    return _tracked(caption, "rpm", c.rpm, c.frequency, c.damping_ratio, c.kind, c.warnings)


def sweep(s) -> str:
    """A ``Sweep`` as an HTML table: one row per parameter value, each
    curve's natural frequency (rad/s) and damping ratio (the first
    ``values2`` row of a two-parameter grid, whose size the caption gives)."""
    freq = s.frequency if s.frequency.ndim == 2 else s.frequency[0]
    zeta = s.damping_ratio if s.damping_ratio.ndim == 2 else s.damping_ratio[0]
    caption = f"Sweep of {s.parameter}"
    if s.values2 is not None:
        caption += f" at {s.parameter2} = {s.values2[0]:g} (of {len(s.values2)} values)"
    return _tracked(caption, s.parameter, s.values, freq, zeta, s.kind, s.warnings)


def energy(e) -> str:
    """An ``EnergyByPart`` as HTML: the strain-energy shares (%) by part,
    one column per mode, and the damping ratios."""
    cols = list(range(len(e.kind)))
    header = ["part", *(e.kind[i] for i in cols)]
    rows = [[p, *(f"{100 * e.strain[i, j]:.2f} %" for i in cols)] for j, p in enumerate(e.parts)]
    rows.append(["damping ratio (solve)", *(f"{e.damping_ratio[i]:.3e}" for i in cols)])
    rows.append(["damping ratio (energy)", *(f"{e.predicted_damping_ratio[i]:.3e}" for i in cols)])
    notes = [] if e.has_dampers else ["no damper in the retention: nothing dissipates"]
    return table("Strain energy by part", header, rows, notes)


def sensitivities(s) -> str:
    """A ``Sensitivities`` as HTML: per mode, ``%ω per %p`` and ``Δζ per
    %p`` of each parameter ("—" where masked)."""
    header = ["#", "mode"]
    for p in s.parameters:
        header += [f"{p}: %ω/%p", f"{p}: Δζ/%p"]
    rows = []
    for i, k in enumerate(s.kind):
        row = [i + 1, k]
        for j in range(len(s.parameters)):
            row += [
                fmt(s.normalized_frequency[i, j], ".4f"),
                fmt(s.normalized_damping_ratio[i, j], ".2e"),
            ]
        rows.append(row)
    caption = f"Sensitivities at {s.rpm:g} rpm"
    return table(caption, header, rows, s.warnings)
