"""Input files (TOML; see docs/input-format.md) and the shipped examples."""

from __future__ import annotations

import pathlib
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


def load(path) -> _core.Rotor:
    """Reads a rotor from the TOML input file ``path``. A malformed file raises
    :class:`rotormodes.InputError` naming the file, the key path and line."""
    path = pathlib.Path(path)
    text = path.read_text()
    try:
        return _core.Rotor.from_toml(text)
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
