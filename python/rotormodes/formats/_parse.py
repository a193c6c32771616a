"""What the readers of :mod:`rotormodes.formats` share: the typed
:class:`~rotormodes.InputError` naming the file, line, field and value; the
checked conversion of a token to a number, an integer or a station count;
BModes' line-ordered reader; and the constructor call whose errors are
placed on the file's lines."""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np

from .. import _core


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


def _construct(ctor, file, kwargs, basis, lines=None):
    """``ctor(**kwargs)``, its errors on ``file``; an error on station ``i``
    of a column (``mass[3]``) at ``lines[i]`` when the stations' lines are
    given."""
    from ..io import _from_file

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
