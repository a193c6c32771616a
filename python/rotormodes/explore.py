"""An interactive design explorer: ``rotormodes explore FILE.toml`` (a local
web page) and ``rotor.explore()`` (the same in a notebook).

A slider for every design parameter of the rotor (each retention
parameter as ``Retention.params`` names it, the operating collective and
coning, the rotor speed) and, updated on every change: the Campbell diagram
(per rev, the per-rev lines with the blade-count line emphasized, the
operating speed), the damping panel, the mode table at the operating speed,
the achieved δ3 and α2 (``Rotor.effective_delta3_ratio``,
``effective_alpha2_ratio``), the divergence speed and, with a hub, the
ground-resonance margin (docs/explore.md).

The page is built with Panel on Bokeh (``pip install 'rotormodes[plot]'``):
a maintained framework for data apps, served by a local Bokeh server whose
widgets call back into Python, so the solver runs in this process with no
hand-written JavaScript. :class:`Explorer` holds the design and computes;
:func:`app` lays out the page around one.
"""

from __future__ import annotations

import math
import pathlib
import time
from dataclasses import dataclass

import numpy as np

from . import _core
from .explore_page import app as app  # re-exported: rotormodes.explore.app
from .explore_page import serve as serve  # re-exported: rotormodes.explore.serve

#: Parameter names (the last part, after ``part.``) drawn on a log slider:
#: rates and stiffnesses, which designs move by factors, not by amounts.
LOG_PREFIXES = ("k", "c", "ei", "gj", "ea", "i_", "inertia")
#: Dimensionless shares drawn on a linear slider from 0.
RATIOS = ("loss_factor", "eta", "eps_xi", "eps")


@dataclass
class Parameter:
    """One slider: ``name`` (as ``Rotor.with_params`` takes it, or
    ``rpm``, ``collective_deg``, ``coning_deg``), its current ``value``,
    the range ``lo`` to ``hi`` and whether the slider is on a ``log``
    scale; ``options`` are a log slider's values (``steps`` of them, evenly
    spaced in the logarithm, the design's own value among them)."""

    name: str
    value: float
    lo: float
    hi: float
    log: bool
    options: list[float] | None = None

    def index(self, value=None) -> int:
        """The option nearest ``value`` (default the current value)."""
        v = self.value if value is None else value
        opts = np.asarray(self.options)
        if v <= 0:
            return int(np.argmin(opts))
        with np.errstate(divide="ignore"):
            return int(np.argmin(np.abs(np.log(np.where(opts > 0, opts, np.nan)) - math.log(v))))


def _short(name: str) -> str:
    return name.rsplit(".", 1)[-1].split("[", 1)[0]


#: Units (from the elements' declarations) of rates and stiffnesses.
LOG_UNITS = ("N/m", "N·m/rad", "N·s/m", "N·m·s/rad", "N·m²", "N")


def parameter_range(name: str, value: float, steps: int = 41, unit: str | None = None) -> Parameter:
    """The slider of a retention parameter ``name`` at ``value``, by its SI
    ``unit`` (``Retention.param_units``, the element's declaration; by the
    name when None): the rule of docs/explore.md — rates and stiffnesses
    (N/m, N·m/rad, N·s/m, N·m², N; names ``k…``, ``c…``, ``ei…``, ``gj…``)
    on a log scale over two decades around the value (from 1 to 10⁶ with 0
    first when the value is 0); masses and inertias (kg…) never below 0
    (two decades around the value, or 0 to 10 kg / 1 kg·m² from 0); angles
    (deg) ±30° around the value; dimensionless shares from 0 to twice the
    value (at least 1); anything else (positions, lengths) from 0 to twice
    the value, or ±(abs(v) + 0.1) around it when the value is negative or
    may change sign."""
    short = _short(name)
    v = float(value)
    if unit is not None and unit.startswith("kg"):
        if v > 0:
            opts = np.geomspace(v / 10, v * 10, steps)
            opts[steps // 2] = v
            return Parameter(name, v, float(opts[0]), float(opts[-1]), True, opts.tolist())
        return Parameter(name, v, 0.0, 10.0 if unit == "kg" else 1.0, False)
    if unit is not None:
        log = unit in LOG_UNITS
        if unit == "deg":
            short = "_deg"
        elif unit == "1" and short not in SKIPPED:
            return Parameter(name, v, 0.0, max(1.0, 2 * v), False)
    else:
        log = short.startswith(LOG_PREFIXES) and short not in RATIOS
    if log:
        if v > 0:
            opts = np.geomspace(v / 10, v * 10, steps)
            opts[steps // 2] = v
            return Parameter(name, v, float(opts[0]), float(opts[-1]), True, opts.tolist())
        opts = np.concatenate(([0.0], np.geomspace(1.0, 1e6, steps - 1)))
        return Parameter(name, v, 0.0, 1e6, True, opts.tolist())
    if short.endswith("_deg"):
        return Parameter(name, v, v - 30.0, v + 30.0, False)
    if short in RATIOS:
        return Parameter(name, v, 0.0, max(1.0, 2 * v), False)
    if v > 0:
        return Parameter(name, v, 0.0, 2 * v, False)
    return Parameter(name, v, v - abs(v) - 0.1, v + abs(v) + 0.1, False)


#: Parameters the explorer leaves out: the components of a point element's
#: direction (a unit vector, not a rate or a place).
SKIPPED = ("dx", "dy", "dz")


def design_parameters(rotor) -> dict[str, float]:
    """The retention's design parameters the explorer offers, by name as
    ``Rotor.with_params`` takes them: each part's ``part.param``, and a short
    name only where no part's parameter has it (the short names of a rotor
    with one part of a kind are aliases of the qualified ones); rigid
    (infinite) values and directions (``dx``, ``dy``, ``dz``) left out."""
    params = rotor.retention.params
    qualified = {n.split(".", 1)[1] for n in params if "." in n}
    out = {}
    for name, value in params.items():
        short = _short(name)
        if "." not in name and name in qualified:
            continue
        if not math.isfinite(value) or short in SKIPPED:
            continue
        out[name] = float(value)
    return out


def _blades_from(path) -> int | None:
    """The blade count of a file's ``[aerodynamics]`` table, if any."""
    if path is None:
        return None
    try:
        import tomllib
    except ImportError:  # pragma: no cover - Python 3.10
        return None
    try:
        data = tomllib.loads(pathlib.Path(path).read_text())
    except (OSError, ValueError):
        return None
    b = data.get("aerodynamics", {}).get("blades")
    return int(b) if isinstance(b, int) else None


class Explorer:
    """The design the explorer shows and what it computes for it.

    ``rotor``: the starting design (its ``[operating]`` point, else 300 rpm
    and 0°); ``hub``: a hub dict or TOML path (``[hub]``) for the
    ground-resonance margin, with ``blades`` blades (default the file's
    ``[aerodynamics]`` blade count, else 4); ``rpm_max``: the Campbell
    diagram's top speed (default 1.4 × the operating speed) over
    ``n_speeds`` speeds; ``n_modes`` curves. The divergence speed and the
    ground resonance, which do not depend on the rotor speed, are kept while
    only the rotor speed changes."""

    def __init__(
        self, rotor, hub=None, blades=None, rpm_max=None, n_speeds=17, n_modes=6, source=None
    ):
        from .ground_resonance import load_hub

        self.base = rotor
        self.source = source
        op = rotor.operating
        rpm = float(op["rpm"]) if op["rpm"] else 300.0
        if isinstance(hub, (str, pathlib.Path)):
            hub = load_hub(hub)
        self.hub = hub
        self.blades = blades if blades is not None else (_blades_from(source) or 4)
        if self.blades < 1:
            raise _core.InputError(f"invalid value for `blades`: {self.blades} (at least 1)")
        if hub is not None and self.blades < 3:
            raise _core.InputError(
                f"invalid value for `blades`: {self.blades} (ground resonance needs at least 3)"
            )
        self.rpm_max = float(rpm_max) if rpm_max else 1.4 * rpm
        self.n_speeds = int(n_speeds)
        self.n_modes = int(n_modes)
        self.parameters: dict[str, Parameter] = {}
        units = rotor.retention.param_units
        for name, value in design_parameters(rotor).items():
            self.parameters[name] = parameter_range(name, value, unit=units.get(name))
        self.parameters["rpm"] = Parameter("rpm", rpm, 0.3 * rpm, self.rpm_max, False)
        coll, con = float(op["collective_deg"]), float(op["coning_deg"])
        self.parameters["collective_deg"] = Parameter(
            "collective_deg", coll, min(-5.0, coll - 10), max(15.0, coll + 10), False
        )
        self.parameters["coning_deg"] = Parameter(
            "coning_deg", con, min(-3.0, con - 5), max(8.0, con + 5), False
        )
        self.last_seconds = float("nan")
        self._cache: dict = {}

    @property
    def values(self) -> dict[str, float]:
        """The current value of every slider."""
        return {n: p.value for n, p in self.parameters.items()}

    def set(self, name: str, value: float) -> None:
        """Sets one parameter (an unknown name is an ``InputError``)."""
        if name not in self.parameters:
            raise _core.InputError(
                f"invalid value for `name`: {name!r} (one of {', '.join(self.parameters)})"
            )
        self.parameters[name].value = float(value)

    def rotor(self):
        """The current design (the retention's parameters applied)."""
        changed = {
            n: p.value
            for n, p in self.parameters.items()
            if n not in ("rpm", "collective_deg", "coning_deg")
            and p.value != self.base.retention.params[n]
        }
        return self.base.with_params(**changed) if changed else self.base

    @property
    def operating(self) -> dict[str, float]:
        """The current operating point: rpm, collective_deg, coning_deg."""
        return {n: self.parameters[n].value for n in ("rpm", "collective_deg", "coning_deg")}

    def compute(self) -> dict:
        """Everything the page shows for the current design: ``campbell``
        (:class:`rotormodes.Campbell` over 0 to ``rpm_max``), ``modes``
        (``Rotor.modes`` at the operating point), ``rows`` (the mode table),
        ``delta3`` and ``alpha2`` (achieved ratios, None where undefined),
        ``divergence_rpm`` (None when none), ``ground_resonance`` (with a
        hub: the least damping ratio of the coupled modes over the diagram's
        speeds, where and which, and the unstable bands) and ``seconds``
        (the time this took)."""
        import warnings

        t0 = time.perf_counter()
        rotor = self.rotor()
        op = self.operating
        kw = {"collective_deg": op["collective_deg"], "coning_deg": op["coning_deg"]}
        speeds = np.linspace(0.0, self.rpm_max, self.n_speeds)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            campbell = rotor.campbell(
                speeds, n_modes=self.n_modes, operating_rpm=op["rpm"], threads=1, **kw
            )
            modes = rotor.modes(rpm=op["rpm"], **kw)
            delta3 = rotor.effective_delta3_ratio(op["rpm"], **kw)
            alpha2 = rotor.effective_alpha2_ratio(op["rpm"], **kw)
            # what does not depend on the rotor speed is kept while only it moves
            key = (
                tuple(sorted(rotor.retention.params.items())),
                kw["collective_deg"],
                kw["coning_deg"],
            )
            if self._cache.get("key") != key:
                self._cache = {"key": key, "divergence_rpm": rotor.divergence_rpm(**kw)}
            div = self._cache["divergence_rpm"]
        out = {
            "campbell": campbell,
            "modes": modes,
            "rows": mode_rows(modes, self.n_modes),
            "delta3": delta3,
            "alpha2": alpha2,
            "divergence_rpm": div,
            "ground_resonance": None,
        }
        if self.hub is not None:
            if "ground_resonance" not in self._cache:
                self._cache["ground_resonance"] = self._ground_resonance(rotor, speeds, kw)
            out["ground_resonance"] = self._cache["ground_resonance"]
        self.last_seconds = out["seconds"] = time.perf_counter() - t0
        return out

    def _ground_resonance(self, rotor, speeds, kw) -> dict:
        from .ground_resonance import GroundResonance

        gr = GroundResonance(rotor, self.blades, self.hub, **kw)
        c = gr.coleman(speeds[speeds > 0])
        zeta = np.where(np.isfinite(c.damping_ratio), c.damping_ratio, np.inf)
        i, j = np.unravel_index(int(np.argmin(zeta)), zeta.shape)
        return {
            "least_damping_ratio": float(c.damping_ratio[i, j]),
            "rpm": float(c.rpm[i]),
            "mode": c.labels[j],
            "bands": c.bands,
            "coleman": c,
        }

    def to_toml(self) -> str:
        """The current design as an input file (docs/input-format.md): the
        rotor's TOML with the retention's parameters and the ``[operating]``
        point set here, followed by the source file's tables the rotor does
        not hold (``[aerodynamics]``: the blade count and the hover inputs),
        as written there."""
        text = self.rotor().to_toml()
        op = self.operating
        table = (
            "[operating]\n"
            f"rpm = {op['rpm']!r}\n"
            f"collective_deg = {op['collective_deg']!r}\n"
            f"coning_deg = {op['coning_deg']!r}\n"
        )
        lines, out, skip = text.splitlines(keepends=True), [], False
        for line in lines:
            s = line.strip()
            if s.startswith("["):
                skip = s == "[operating]"
            if not skip:
                out.append(line)
        body = "".join(out).rstrip("\n")
        kept = _other_tables(
            self.source, {_top(s) for s in map(str.strip, lines) if s.startswith("[")}
        )
        return f"{body}\n\n{table}" + (f"\n{kept}" if kept else "")

    def save(self, path) -> pathlib.Path:
        """Writes :meth:`to_toml` to ``path``; returns the path."""
        path = pathlib.Path(path)
        path.write_text(self.to_toml())
        return path


def mode_rows(modes, n=None) -> list[dict]:
    """The explorer's mode table: per mode its name, frequency (rad/s,
    three decimals), per rev (three decimals), damping ratio (four
    decimals) and stability."""
    per_rev = modes.per_rev
    rows = []
    for i in range(len(modes) if n is None else min(n, len(modes))):
        rows.append(
            {
                "mode": modes.labels[i],
                "frequency (rad/s)": f"{modes.frequency[i]:.3f}",
                "per rev": "—" if per_rev is None else f"{per_rev[i]:.3f}",
                "damping ratio": f"{modes.damping_ratio[i] + 0.0:.4f}".replace("-0.0000", "0.0000"),
                "stability": "stable" if modes.stable[i] else "UNSTABLE",
            }
        )
    return rows


def _top(header: str) -> str:
    """The top-level table of a TOML header line (``[[retention]]`` →
    ``retention``, ``[blade.uniform]`` → ``blade``)."""
    return header.strip("[] \t").split(".")[0].strip()


def _other_tables(source, skip: set[str]) -> str:
    """The text of the tables of the file ``source`` (None: none) whose
    top-level name is not in ``skip``, in the file's order."""
    if not source:
        return ""
    out, keep = [], False
    for line in pathlib.Path(source).read_text().splitlines(keepends=True):
        s = line.strip()
        if s.startswith("["):
            keep = _top(s.split("#")[0]) not in skip
        if keep:
            out.append(line)
    return "".join(out).strip("\n") + "\n" if out else ""
