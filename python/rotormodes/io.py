"""Input files (TOML; see docs/input-format.md) and the shipped examples."""

from __future__ import annotations

import pathlib
import warnings
from importlib import resources

from . import _core

#: The paper's cases shipped as input files, by case name.
EXAMPLES = {
    "I": "case_I.toml",
    "II": "case_II.toml",
    "III": "case_III.toml",
    "I-special": "case_I-special.toml",
}
#: Design examples beyond the paper, shipped as input files, by name
#: (docs/bearingless-example.md).
DESIGN_EXAMPLES = {"bearingless": "bearingless.toml"}


def read_toml_text(path: pathlib.Path) -> str:
    """The text of the TOML file ``path`` (UTF-8, as TOML requires); a file
    that cannot be read or is not UTF-8 raises :class:`rotormodes.InputError`
    naming the file (and the line and byte that are not UTF-8)."""

    def error(msg, line=None, value=None):
        err = _core.InputError(f"{path}: " + (f"line {line}: " if line else "") + msg)
        err.field, err.value, err.line, err.file = "path", value, line, str(path)
        return err

    try:
        raw = path.read_bytes()
    except OSError as e:
        raise error(f"cannot read the file ({e.strerror})", value=str(path)) from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw.count(b"\n", 0, e.start) + 1
        col = e.start - (raw.rfind(b"\n", 0, e.start) + 1) + 1
        byte = f"0x{raw[e.start]:02x}"
        raise error(
            f"byte {byte} at column {col} is not UTF-8 text (TOML files are UTF-8; "
            "re-save the file as UTF-8)",
            line=line,
            value=byte,
        ) from None


def _from_file(path, make):
    """``make()``, its plausibility warnings re-issued naming ``path`` and
    attributed to the first caller outside the package."""
    from ._keywords import stacklevel

    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always", _core.PlausibilityWarning)
        out = make()
    for w in seen:
        m = w.message
        if isinstance(m, _core.PlausibilityWarning):
            again = _core.PlausibilityWarning(f"{path}: {m}")
            for k in ("field", "value", "unit", "usual"):
                setattr(again, k, getattr(m, k))
            warnings.warn(again, stacklevel=stacklevel())
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return out


def load(path) -> _core.Rotor:
    """Reads a rotor from the TOML input file ``path``. A file that is
    missing, unreadable, not UTF-8 or malformed raises
    :class:`rotormodes.InputError` naming the file (and the key path and
    line where there is one)."""
    path = pathlib.Path(path)
    text = read_toml_text(path)
    try:
        return _from_file(path, lambda: _core.Rotor.from_toml(text))
    except _core.InputError as e:
        err = _core.InputError(f"{path}: {e}")
        err.field, err.value, err.line, err.file = e.field, e.value, e.line, str(path)
        raise err from None


def save(rotor: _core.Rotor, path) -> None:
    """Writes ``rotor`` to the TOML input file ``path`` (``Rotor.to_toml``)."""
    pathlib.Path(path).write_text(rotor.to_toml())


def _example_file(name: str) -> str:
    files = {**EXAMPLES, **DESIGN_EXAMPLES}
    if name not in files:
        raise _core.InputError(f"unknown example `{name}`; expected one of: {', '.join(files)}")
    return files[name]


def example_text(name: str) -> str:
    """The TOML text of a shipped example: a paper case (``"I"``, ``"II"``,
    ``"III"``, ``"I-special"``) or a design example (``"bearingless"``)."""
    return resources.files("rotormodes").joinpath("examples", _example_file(name)).read_text()


def example_path(name: str) -> pathlib.Path:
    """Path of a shipped example file."""
    return pathlib.Path(
        str(resources.files("rotormodes").joinpath("examples", _example_file(name)))
    )


def load_example(name: str) -> _core.Rotor:
    """A shipped paper case as a Rotor (the same as ``paper.case(name)``)."""
    return _core.Rotor.from_toml(example_text(name))
