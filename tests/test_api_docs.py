"""The API reference (docs/api.rst, built from the docstrings) leaves nothing
public out: every public class, function, method and property of
``rotormodes`` (``__all__``, and the modules docs/api.rst documents) has a
docstring, every argument of a callable is named in its docstring (for a
class, in the class's docstring or its constructor's), and a physical
argument's docstring states its SI unit."""

import dataclasses
import inspect
import re

import pytest

import rotormodes as rm
from rotormodes import distributed, formats, ground_resonance, io, paper

MODULES = [rm, formats, ground_resonance, paper, distributed]
EXTRA = [  # public, documented in docs/api.rst, not in a module's __all__
    ground_resonance.GroundResonanceModes,
    ground_resonance.Coleman,
    ground_resonance.LagDamping,
    ground_resonance.load_hub,
    formats.BModesDeck,
    formats.blade_from_bmodes,
    formats.rotor_from_bmodes,
    formats.blade_to_bmodes,
    formats.blade_from_elastodyn,
    io.load,
    io.save,
    paper.case,
]


def public_objects():
    seen = {}
    for mod in MODULES:
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if inspect.isclass(obj) or inspect.isroutine(obj):
                seen[id(obj)] = (f"{mod.__name__}.{name}", obj)
    for obj in EXTRA:
        seen[id(obj)] = (f"{obj.__module__}.{obj.__qualname__}", obj)
    return sorted(seen.values(), key=lambda x: x[0])


def arguments(func):
    """The argument names of a callable (Python or PyO3 text signature)."""
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return None
    return [
        p.name
        for p in sig.parameters.values()
        if p.name not in ("self", "cls") and not p.name.startswith("_")
    ]


def members(cls):
    """Public attributes defined on the class (or one of its package bases)."""
    out = {}
    for klass in reversed(cls.__mro__):
        if klass.__module__.split(".")[0] != "rotormodes":
            continue
        for name, attr in vars(klass).items():
            if not name.startswith("_"):
                out[name] = attr
    return out


def named(doc, names):
    return [n for n in names if not re.search(rf"(?<![\w.]){re.escape(n)}(?!\w)", doc)]


def gaps():
    problems = []
    for qual, obj in public_objects():
        doc = inspect.getdoc(obj) or ""
        if not doc.strip():
            problems.append(f"{qual}: no docstring")
        if inspect.isclass(obj):
            if issubclass(obj, BaseException):
                continue
            init = [
                getattr(obj, "__new__", None),
                getattr(obj, "__init__", None),
            ]
            ctor_doc = doc + "".join(
                (f.__doc__ or "") for f in init if getattr(f, "__module__", "") != "builtins"
            )
            args = arguments(obj) or []
            if dataclasses.is_dataclass(obj):
                args = [f.name for f in dataclasses.fields(obj) if not f.name.startswith("_")]
            for a in named(ctor_doc, args):
                problems.append(f"{qual}(): argument {a!r} not in the docstring")
            for name, attr in members(obj).items():
                fn = attr.__func__ if isinstance(attr, (staticmethod, classmethod)) else attr
                if isinstance(attr, property):
                    fn = attr.fget
                elif not callable(fn) and not inspect.isgetsetdescriptor(fn):
                    continue  # a dataclass field's default: the class docstring names it
                d = inspect.getdoc(fn) or ""
                if not d.strip():
                    problems.append(f"{qual}.{name}: no docstring")
                    continue
                if callable(fn) and not isinstance(attr, property):
                    for a in named(d, arguments(fn) or []):
                        problems.append(f"{qual}.{name}: argument {a!r} not in the docstring")
        elif callable(obj):
            for a in named(doc, arguments(obj) or []):
                problems.append(f"{qual}: argument {a!r} not in the docstring")
    return problems


# The SI unit each physical argument name stands for (README: SI units,
# degrees only where the name says `_deg`): a docstring naming the argument
# must state it. Names that carry their unit (`*_deg`, `*rpm`, `*_rad_s`)
# state it by their name.
UNITS = {
    **dict.fromkeys(["radius", "attachment", "span", "length", "lever", "h"], "m"),
    **dict.fromkeys(["e_theta", "eps_xi"], "m"),
    "mass": "kg/m",
    **dict.fromkeys(["i_yy", "i_zz"], "kg·m"),
    **dict.fromkeys(["ei_flap", "ei_lag", "gj"], "N·m²"),
    **dict.fromkeys(["k_y", "k_z", "k_c", "k_sxi", "k_sbeta"], "N/m"),
    **dict.fromkeys(["k_xi", "k_beta", "k_theta"], "N·m/rad"),
    "c_xi": "N·s/m",
    "max_frequency": "rad/s",
}
# Where a name means another quantity: a lumped mass, not one per length.
UNITS_OF = {"rotormodes.Retention.mass": {"mass": "kg"}}


def states_unit(doc, unit):
    return re.search(rf"[(\s,;]{re.escape(unit)}(?![\w/·²])", doc) is not None


def unit_gaps():
    problems = []
    for qual, obj in public_objects():
        items = [(qual, obj)]
        if inspect.isclass(obj):
            for name, attr in members(obj).items():
                fn = attr.__func__ if isinstance(attr, (staticmethod, classmethod)) else attr
                if callable(fn) and not isinstance(attr, property):
                    items.append((f"{qual}.{name}", fn))
        for q, fn in items:
            doc = inspect.getdoc(fn) or ""
            if inspect.isclass(fn) and dataclasses.is_dataclass(fn):
                continue  # fields, not arguments: their units are in the prose
            for a in arguments(fn) or []:
                unit = UNITS_OF.get(q, {}).get(a, UNITS.get(a))
                if unit and not states_unit(doc, unit):
                    problems.append(f"{q}: argument {a!r} without its unit {unit!r}")
    return problems


def test_every_physical_argument_states_its_unit():
    problems = unit_gaps()
    assert not problems, "\n".join(problems)


def test_the_walk_sees_the_extension_classes_and_their_signatures():
    # The check would pass vacuously if PyO3's text signatures were not read.
    names = {q for q, _ in public_objects()}
    assert {"rotormodes.Blade", "rotormodes.Rotor", "rotormodes.Modes"} <= names
    assert "rpm" in arguments(rm.Rotor.modes)
    assert "radius" in arguments(rm.Blade.uniform)
    assert "blade" in arguments(rm.Rotor)


def test_every_public_item_and_argument_is_documented():
    problems = gaps()
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize(
    "doc, names, missing",
    [("Modes at `rpm` (rev/min).", ["rpm"], []), ("rpm_max in rpm.", ["rpm_max", "n"], ["n"])],
)
def test_the_name_check_itself(doc, names, missing):
    assert named(doc, names) == missing


@pytest.mark.parametrize(
    "doc, unit, stated",
    [
        ("radius: rotor radius R (m).", "m", True),
        ("radius: rotor radius R.", "m", False),
        ("mass: mass per length (kg/m).", "kg/m", True),
        ("mass: point mass (kg).", "kg/m", False),
        ("k_y: spring (N/m; inf for rigid).", "N/m", True),
        ("k_xi: spring (N·m/rad).", "N/m", False),
    ],
)
def test_the_unit_check_itself(doc, unit, stated):
    assert states_unit(doc, unit) is stated
