"""A misspelt keyword argument answers "did you mean", as the input reader
does for a misspelt key: the public methods of the API's classes are
wrapped so that Python's ``TypeError`` for an unexpected keyword names the
nearest accepted one (a third of its letters off at most)."""

from __future__ import annotations

import functools
import inspect
import os
import re
import sys
import types

_UNEXPECTED = re.compile(r"unexpected keyword argument '(\w+)'")
_PACKAGE = os.path.dirname(os.path.abspath(__file__)) + os.sep


def stacklevel() -> int:
    """The ``stacklevel`` for a ``warnings.warn`` by this function's caller
    (or by native code called from the innermost Python frame) that
    attributes the warning to the first frame outside this package: the
    user's line, however many of the package's frames (the keyword check's
    among them) stand between."""
    f = sys._getframe(1)
    n = 1
    while f is not None and f.f_code.co_filename.startswith(_PACKAGE):
        f = f.f_back
        n += 1
    return n


def _distance(a: str, b: str) -> int:
    """Edit distance with adjacent transpositions (``rmp`` is one edit from
    ``rpm``)."""
    d = [[i + j if i * j == 0 else 0 for j in range(len(b) + 1)] for i in range(len(a) + 1)]
    for i in range(1, len(a) + 1):
        for j in range(1, len(b) + 1):
            swap = a[i - 1] != b[j - 1]
            d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + swap)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1)
    return d[-1][-1]


def did_you_mean(name: str, candidates) -> str:
    """``" (did you mean `x`?)"`` for the candidate nearest to ``name`` (at
    most a third of its letters off), else ``""``."""
    scored = [
        (d, c)
        for c in candidates
        if 0 < (d := _distance(name, c)) <= max(max(len(name), len(c)) // 3, 1)
    ]
    return f" (did you mean `{min(scored)[1]}`?)" if scored else ""


def _keywords(func) -> list[str]:
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return []
    kinds = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    return [p.name for p in sig.parameters.values() if p.kind in kinds and p.name != "self"]


def _retyped(err: TypeError, func, where: str) -> TypeError | None:
    m = _UNEXPECTED.search(str(err))
    if m is None:
        return None
    hint = did_you_mean(m.group(1), _keywords(func))
    if not hint:
        return None
    return type(err)(f"{where}() got an unexpected keyword argument '{m.group(1)}'{hint}")


def _wrap(func, where: str):
    @functools.wraps(func)
    def call(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except TypeError as e:
            if not kwargs:
                raise
            new = _retyped(e, func, where)
            if new is None:
                raise
            raise new from None

    call._keywords_checked = True
    return call


def check_keywords(cls) -> None:
    """Wraps the public methods of ``cls`` (instance and static methods,
    and a Python class's ``__init__``) so that a misspelt keyword answers
    "did you mean"."""
    for name, attr in list(vars(cls).items()):
        if name == "__init__" and isinstance(attr, types.FunctionType):
            if not getattr(attr, "_keywords_checked", False):
                setattr(cls, name, _wrap(attr, cls.__name__))
            continue
        if name.startswith("_"):
            continue
        if isinstance(attr, (types.FunctionType, types.MethodDescriptorType)):
            if not getattr(attr, "_keywords_checked", False):
                setattr(cls, name, _wrap(attr, f"{cls.__name__}.{name}"))
        elif isinstance(attr, staticmethod):
            inner = attr.__func__
            if not getattr(inner, "_keywords_checked", False):
                setattr(cls, name, staticmethod(_wrap(inner, f"{cls.__name__}.{name}")))
