"""The study store of :func:`rotormodes.distributed.sweep`: a Zarr store
(format 2, xarray's Zarr backend) that never returns damaged data.

Layout: the results over a flat ``design`` dimension (the rows of the design
table, one Zarr chunk per study chunk, the design values as
``param_<name>``), and per chunk a ``chunk_done`` flag and the SHA-256 of
the chunk's results as written (``chunk_sha256``), both set after the
chunk's data. The store is created beside its path and renamed into place,
so a store at the path always has every variable; a process writes it only
while it holds the lock file ``<store>.lock`` beside it.
"""

from __future__ import annotations

import contextlib
import hashlib
import inspect
import json
import os
import shutil
import socket
import warnings

import numpy as np

from . import _core

STUDY_ATTR = "rotormodes_study"
KIND_WIDTH = 64  # characters kept of a mode name (the longest is under 50)
FORMAT = 2  # 1: no chunk checksums (refused: its chunks cannot be verified)


class StoreDamageWarning(UserWarning):
    """A stored chunk was missing, unreadable or not what was written (its
    checksum differs); it is recomputed, never returned."""


def _err(path, msg) -> _core.InputError:
    return _core.InputError(f"`store` {path!r}: {msg}")


def _zarr_v2() -> dict:
    """``to_zarr`` keywords for a format-2 store on this xarray (older
    releases write format 2 and have no ``zarr_format``)."""
    import xarray as xr

    params = inspect.signature(xr.Dataset.to_zarr).parameters
    return {"zarr_format": 2} if "zarr_format" in params else {}


# ---- The lock ----------------------------------------------------------------
@contextlib.contextmanager
def locked(path):
    """Holds the exclusive lock of the store at ``path`` (the file
    ``<path>.lock`` beside it, locked with ``flock``/``LockFileEx``: released
    by the OS when its process dies). A second process raises ``InputError``
    at once, naming the one holding it."""
    lock = path.rstrip("/\\") + ".lock"
    os.makedirs(os.path.dirname(os.path.abspath(lock)), exist_ok=True)
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            _lock(fd)
        except OSError:
            with contextlib.suppress(OSError):
                holder = os.pread(fd, 200, 0).decode(errors="replace").strip() or "unknown"
            raise _err(
                path,
                f"in use by another process ({holder}); two drivers must not write one "
                "store: wait for it to finish (or stop it), then resume",
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()} on {socket.gethostname()}".encode(), 0)
        yield
    finally:
        os.close(fd)  # closing releases the lock


def _lock(fd):
    try:
        import fcntl
    except ImportError:  # Windows
        import msvcrt

        msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        return
    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)


# ---- Checksums ---------------------------------------------------------------
def digest(freq, zeta, kind) -> str:
    """SHA-256 of a chunk's results in their stored form (little-endian
    float64, NaNs made canonical; mode names as fixed-width UTF-32)."""
    h = hashlib.sha256()
    for a in (freq, zeta):
        a = np.asarray(a, dtype="<f8")
        h.update(np.ascontiguousarray(np.where(np.isnan(a), np.nan, a)).tobytes())
    if kind is not None:
        h.update(np.ascontiguousarray(np.asarray(kind).astype(f"<U{KIND_WIDTH}")).tobytes())
    return h.hexdigest()


# ---- Opening, creating --------------------------------------------------------
def _partial(path):
    head, tail = os.path.split(path.rstrip("/\\"))
    return os.path.join(head, f".{tail}.creating")


def _attrs(path):
    """The store's group attributes (format 2 layout), or None if absent."""
    try:
        with open(os.path.join(path, ".zattrs"), encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        return None


def _incomplete(path) -> bool:
    """Whether ``path`` is a store whose creation never finished: a Zarr
    group with no ``chunk_done`` array (so no chunk can be done), whose
    attributes are empty or a rotormodes study's. Nothing else is ever
    replaced."""
    if not os.path.isfile(os.path.join(path, ".zgroup")):
        return False
    if os.path.isfile(os.path.join(path, "chunk_done", ".zarray")):
        return False
    try:
        attrs = _attrs(path)
    except (OSError, ValueError):
        return False
    return attrs in (None, {}) or set(attrs) == {STUDY_ATTR}


def open_study(path, definition, resume, differs):
    """Opens the store at ``path`` for ``definition`` (the lock held):
    returns ``(done, designs_per_chunk)`` with ``done`` the chunks whose
    stored results are verified, or None when the store is to be created.
    Damaged chunks are reported (:class:`StoreDamageWarning`) and left
    undone."""
    import xarray as xr

    partial = _partial(path)
    if os.path.exists(partial):  # a creation that never finished (the lock is ours)
        shutil.rmtree(partial)
        if not os.path.exists(path):
            warnings.warn(
                StoreDamageWarning(
                    f"`store` {path!r}: its creation was interrupted; the study starts anew"
                ),
                stacklevel=4,
            )
            return None
    exists = os.path.exists(path)
    if resume is True and not exists:
        raise _err(path, "no such store to resume")
    if not exists:
        return None
    if resume is False:
        raise _err(path, "exists: resume it (resume=True) or remove it first")
    if _incomplete(path):
        stored = (_attrs(path) or {}).get(STUDY_ATTR)
        if stored is not None:
            _refuse_other(path, stored, definition, differs)
        warnings.warn(
            StoreDamageWarning(
                f"`store` {path!r}: its creation never finished (no `chunk_done`); "
                "the study starts anew"
            ),
            stacklevel=4,
        )
        shutil.rmtree(path)
        return None
    try:
        z = xr.open_zarr(path, consolidated=False, chunks=None)
        text = z.attrs[STUDY_ATTR]
    except Exception as e:  # noqa: BLE001 - any unreadable store is refused alike
        raise _err(
            path, f"is not a rotormodes study store ({type(e).__name__}: {_one_line(e)})"
        ) from None
    _refuse_other(path, text, definition, differs)
    stored = json.loads(text)
    missing = [v for v in _variables(definition) if v not in z.variables]
    if missing:
        raise _err(path, f"the variable `{missing[0]}` is missing (the store was altered)")
    per = int(stored["designs_per_chunk"])
    n_chunks = -(-int(definition["n_designs"]) // per)
    done, sha = _flags(z, n_chunks, path)
    for i in np.flatnonzero(done):
        reason = _damage(z, int(i), per, definition["with_kind"], sha[i])
        if reason is not None:
            warnings.warn(
                StoreDamageWarning(
                    f"`store` {path!r}: chunk {i} ({_rows(int(i), per, z)}) {reason}; "
                    "recomputing it"
                ),
                stacklevel=4,
            )
            done[i] = False
    return done, per


def _refuse_other(path, text, definition, differs):
    try:
        stored = json.loads(text)
        if not isinstance(stored, dict):
            raise ValueError("not a JSON object")
    except ValueError as e:
        raise _err(
            path, f"the study definition (attribute `{STUDY_ATTR}`) is unreadable ({e})"
        ) from None
    if stored.get("format") != definition["format"]:
        raise _err(
            path,
            f"format {stored.get('format')} (written by rotormodes "
            f"{stored.get('rotormodes_version')}; format 1 has no chunk checksums): "
            f"this version writes format {definition['format']}; remove the store and rerun",
        )
    field = differs(stored, definition)
    if field is not None:
        was, now = stored.get(field), definition[field]
        show = (lambda v: "(not the same)") if field == "rotor_toml" else _short
        raise _err(
            path,
            f"holds a different study: `{field}` differs (stored {show(was)}, given {show(now)})",
        )


def _variables(definition):
    v = ["frequency", "damping_ratio", "chunk_done", "chunk_sha256"]
    return v + ["kind"] if definition["with_kind"] else v


def _flags(z, n_chunks, path):
    """``chunk_done`` and ``chunk_sha256``, element by element where a
    flag's chunk is unreadable (that chunk then counts as not done)."""
    try:
        done = np.asarray(z["chunk_done"].values, dtype=bool)
        sha = np.asarray(z["chunk_sha256"].values).astype(str)
        if done.shape == sha.shape == (n_chunks,):
            return done.copy(), sha
    except Exception:  # noqa: BLE001, S110 - read each flag alone below
        pass
    done, sha = np.zeros(n_chunks, dtype=bool), np.full(n_chunks, "", dtype=object)
    for i in range(n_chunks):
        try:
            done[i], sha[i] = _flag(z, i)
        except Exception as e:  # noqa: BLE001
            warnings.warn(
                StoreDamageWarning(
                    f"`store` {path!r}: the flags of chunk {i} are unreadable "
                    f"({type(e).__name__}); recomputing it"
                ),
                stacklevel=5,
            )
            done[i] = False
    return done, sha


def _flag(z, i):
    """Chunk ``i``'s done flag and checksum (read as one-element slices:
    zarr 2.18 cannot decode a scalar selection of a compressed chunk)."""
    sl = slice(i, i + 1)
    return bool(z["chunk_done"][sl].values[0]), str(z["chunk_sha256"][sl].values[0])


def _rows(i, per, z):
    n = z.sizes["design"]
    return f"designs {i * per}-{min((i + 1) * per, n) - 1}"


def read_chunk(z, i, per, with_kind):
    """Chunk ``i``'s results as stored (raises what the codec raises)."""
    sub = z.isel(design=slice(i * per, (i + 1) * per))
    freq = np.asarray(sub["frequency"].values, dtype=float)
    zeta = np.asarray(sub["damping_ratio"].values, dtype=float)
    kind = np.asarray(sub["kind"].values).astype(f"<U{KIND_WIDTH}") if with_kind else None
    return freq, zeta, kind


def _damage(z, i, per, with_kind, sha):
    """Why chunk ``i`` cannot be returned, or None when it verifies."""
    try:
        part = read_chunk(z, i, per, with_kind)
    except Exception as e:  # noqa: BLE001 - whatever the codec raises on bad bytes
        return f"is unreadable ({type(e).__name__}: {_one_line(e)})"
    if digest(*part) != sha:
        return "differs from what was written (checksum mismatch: missing or altered)"
    return None


def create(path, definition, names, rows, rpms, n_modes, with_kind, per, n_chunks):
    """Creates the store beside ``path`` and renames it into place."""
    import dask.array as da
    import xarray as xr

    shape = (len(rows), len(rpms), n_modes)
    dims = ("design", "rpm", "mode")
    blocks = (per, len(rpms), n_modes)
    data = {
        "frequency": (dims, da.full(shape, np.nan, chunks=blocks), {"units": "rad/s"}),
        "damping_ratio": (dims, da.full(shape, np.nan, chunks=blocks), {"units": "1"}),
        "chunk_done": (("chunk",), np.zeros(n_chunks, dtype=bool)),
        "chunk_sha256": (("chunk",), np.full(n_chunks, "", dtype="<U64")),
    }
    if with_kind:
        data["kind"] = (dims, da.full(shape, "", dtype=f"<U{KIND_WIDTH}", chunks=blocks))
    coords = {"design": np.arange(len(rows)), "rpm": rpms, "mode": np.arange(n_modes)}
    coords.update({f"param_{k}": ("design", rows[:, j]) for j, k in enumerate(names)})
    ds = xr.Dataset(data, coords=coords, attrs={STUDY_ATTR: json.dumps(definition)})
    encoding = {
        "chunk_done": {"chunks": (1,)},
        "chunk_sha256": {"chunks": (1,)},
        "design": {"chunks": (per,)},
    }
    encoding.update({f"param_{k}": {"chunks": (per,)} for k in names})
    partial = _partial(path)
    ds.to_zarr(
        partial, mode="w-", compute=False, consolidated=False, encoding=encoding, **_zarr_v2()
    )
    if os.path.exists(path):  # an incomplete store (see `_incomplete`), removed
        shutil.rmtree(path)
    os.rename(partial, path)


def commit(path, i, per, part):
    """Writes chunk ``i``'s results, then its checksum and done flag."""
    import xarray as xr

    freq, zeta, kind = part
    dims = ("design", "rpm", "mode")
    data = {"frequency": (dims, freq), "damping_ratio": (dims, zeta)}
    if kind is not None:
        if any(len(k) > KIND_WIDTH for k in kind.ravel()):
            raise _core.SolverError(f"a mode name is longer than {KIND_WIDTH} characters")
        kind = kind.astype(f"<U{KIND_WIDTH}")
        data["kind"] = (dims, kind)
    rows = slice(i * per, i * per + len(freq))
    xr.Dataset(data).to_zarr(path, region={"design": rows}, consolidated=False)
    flag = xr.Dataset(
        {
            "chunk_done": (("chunk",), np.ones(1, dtype=bool)),
            "chunk_sha256": (("chunk",), np.array([digest(freq, zeta, kind)], dtype="<U64")),
        }
    )
    flag.to_zarr(path, region={"chunk": slice(i, i + 1)}, consolidated=False)


# ---- Reading back -------------------------------------------------------------
def _verified(path, i, per, with_kind, z=None):
    """Chunk ``i`` read from the store (opened as ``z`` if given) and checked
    against its checksum; ``InputError`` naming the store and the chunk
    otherwise."""
    import xarray as xr

    if z is None:
        z = xr.open_zarr(path, consolidated=False, chunks=None)
    try:
        done, sha = _flag(z, i)
    except Exception as e:  # noqa: BLE001
        raise _err(
            path, f"chunk {i}: its flags are unreadable ({type(e).__name__}: {_one_line(e)})"
        ) from None
    if not done:
        raise _err(path, f"chunk {i} ({_rows(i, per, z)}) is not computed yet")
    try:
        part = read_chunk(z, i, per, with_kind)
    except Exception as e:  # noqa: BLE001 - whatever the codec raises on bad bytes
        raise _err(
            path,
            f"chunk {i} ({_rows(i, per, z)}) is unreadable ({type(e).__name__}: "
            f"{_one_line(e)}); resume the study to recompute it",
        ) from None
    if digest(*part) != sha:
        raise _err(
            path,
            f"chunk {i} ({_rows(i, per, z)}) differs from what was written (checksum "
            "mismatch); resume the study to recompute it",
        )
    return part


def read(path, n_designs, per, with_kind, lazy, rpms, n_modes):
    """The whole study, every chunk verified: numpy arrays, or dask arrays
    (one block per chunk, verified as it is computed) with ``lazy``."""
    import xarray as xr

    n_chunks = -(-n_designs // per)
    if not lazy:
        z = xr.open_zarr(path, consolidated=False, chunks=None)
        parts = [_verified(path, i, per, with_kind, z) for i in range(n_chunks)]
        kind = np.concatenate([p[2] for p in parts]) if with_kind else None
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]), kind
    import dask
    import dask.array as da

    run = dask.delayed(_verified, pure=True, nout=3)
    blocks = [run(path, i, per, with_kind) for i in range(n_chunks)]
    rows = [min(per, n_designs - i * per) for i in range(n_chunks)]

    def stack(k, dtype):
        return da.concatenate(
            [
                da.from_delayed(b[k], (r, len(rpms), n_modes), dtype)
                for b, r in zip(blocks, rows, strict=True)
            ]
        )

    kind = stack(2, f"<U{KIND_WIDTH}") if with_kind else None
    return stack(0, float), stack(1, float), kind


def _short(v, n=120):
    t = repr(v)
    return t if len(t) <= n else t[: n - 3] + "..."


def _one_line(e, n=160):
    t = " ".join(str(e).split())
    return t if len(t) <= n else t[: n - 3] + "..."
