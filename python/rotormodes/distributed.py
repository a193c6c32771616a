"""Design-space studies beyond one machine, on Dask (optional extra:
``pip install 'rotormodes[distributed]'``).

A study is a table of designs (a full-factorial ``grid`` or a sampled
``designs`` table, e.g. Latin hypercube or Monte Carlo) times rotor speeds,
split into chunks that each run one :meth:`Rotor.batch` (Rust, parallel,
GIL released). The rotor is scattered once per worker, so its blade's modal
matrices are built once per worker, never per task. Without a client the
same chunks run in this process, with bit-identical results; results never
depend on the chunking or the number of workers.

With ``store="study.zarr"`` every finished chunk is written to a Zarr store
as it completes, with the study's definition in the store's attributes;
calling again with the same store (or ``resume=True``) computes only the
chunks it lacks, so a study survives the death of its own driver.

>>> import numpy as np, rotormodes as rm
>>> from rotormodes import distributed
>>> ds = distributed.sweep(rm.paper.case("I"), {"k_y": [1.7e5, 3.4e5], "k_c": [1e6, 2e6]},
...                        rpm=[250.0, 286.0], n_modes=3)
>>> ds.frequency.dims
('k_y', 'k_c', 'rpm', 'mode')
"""

from __future__ import annotations

import hashlib
import itertools
import os

import numpy as np

from . import _core, _store
from ._output import Progress
from ._store import StoreDamageWarning

__all__ = ["StoreDamageWarning", "sweep"]


def _input_error(cls, message, field, value):
    """``cls`` (``InputError`` or ``InputTypeError``) with ``.field`` and
    ``.value`` set."""
    err = cls(message)
    err.field, err.value = field, None if value is None else str(value)
    return err


def _table(grid, designs):
    if (grid is None) == (designs is None):
        raise _core.InputError("give exactly one of `grid` (dict of values) or `designs` (table)")
    if grid is not None:
        names = list(grid)
        axes = [np.asarray(grid[k], dtype=float).ravel() for k in names]
        for k, a in zip(names, axes, strict=True):
            if a.size == 0:
                raise _input_error(_core.InputError, f"`grid[{k!r}]` is empty", f"grid.{k}", "[]")
        prod = list(itertools.product(*axes))
        rows = np.array(prod, dtype=float).reshape(len(prod), len(names))
        return names, rows, axes
    names = list(designs)
    cols = [np.asarray(designs[k], dtype=float).ravel() for k in names]
    if not cols:
        raise _input_error(_core.InputError, "`designs` has no columns", "designs", "{}")
    for k, c in zip(names, cols, strict=True):
        if c.size == 0:
            raise _input_error(_core.InputError, f"`designs[{k!r}]` is empty", f"designs.{k}", "[]")
    n = {c.size for c in cols}
    if len(n) != 1:
        raise _core.InputError(f"`designs` columns differ in length: {sorted(n)}")
    return names, np.stack(cols, axis=1), None


def _chunk_size(v) -> int:
    """``chunk_size`` as a count of solves (an integer >= 1)."""
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
        raise _input_error(
            _core.InputTypeError,
            f"`chunk_size`: expected an integer number of solves, got {type(v).__name__}",
            "chunk_size",
            repr(v),
        )
    if v < 1:
        raise _input_error(
            _core.InputError,
            f"invalid value for `chunk_size`: {v} (at least 1 solve a chunk)",
            "chunk_size",
            v,
        )
    return int(v)


def _run_chunk(rotor, names, rows, rpms, n_modes, with_kind, method):
    """One task: every design of ``rows`` at every speed, as one batch."""
    nd, nr = len(rows), len(rpms)
    params = {k: np.repeat(rows[:, j], nr) for j, k in enumerate(names)}
    rpm = np.tile(rpms, nd)
    out = rotor.batch(rpm, params, n_modes=n_modes, vectors=with_kind, method=method)
    kind = None
    if with_kind:
        kind = np.array([(m.kind + [""] * n_modes)[:n_modes] for m in out["modes"]], dtype=object)
        kind = kind.reshape(nd, nr, n_modes)
    return (
        out["frequency"].reshape(nd, nr, n_modes),
        out["damping_ratio"].reshape(nd, nr, n_modes),
        kind,
    )


def sweep(
    rotor,
    grid=None,
    *,
    designs=None,
    rpm,
    n_modes=8,
    client=None,
    chunk_size=2000,
    with_kind=True,
    method="lagrange",
    retries=2,
    progress=True,
    lazy=False,
    store=None,
    resume=None,
):
    """Runs a design study and returns an ``xarray.Dataset``.

    ``grid``: dict of parameter name -> values (a full-factorial grid; each
    parameter becomes a dimension); or ``designs``: dict of name -> equal-length
    arrays (sampled designs; dimension ``design``). Names are any retention
    parameter or ``collective_deg``/``coning_deg``. ``rpm``: a number or array
    (dimension ``rpm``). Variables: ``frequency`` (rad/s), ``damping_ratio``
    and, with ``with_kind``, ``kind`` (mode names), over ``mode`` (the lowest
    ``n_modes`` oscillatory modes of each solve, NaN-padded). ``client``: a
    ``distributed.Client`` (None: run here). ``chunk_size``: solves per task.
    Failed chunks are retried ``retries`` times, then reported by raising.
    ``method`` is the solver's, as in :meth:`Rotor.modes`; ``progress``
    shows a progress bar of the chunks on stderr.
    ``lazy=True`` returns the Dataset backed by dask arrays (one block per
    chunk) for results larger than memory: nothing runs until computed or
    written (``to_zarr``), on the active client if any; mode names need the
    eager path (``with_kind`` is ignored).

    ``store``: a directory path; each finished chunk is written there (a Zarr
    store, xarray's Zarr backend) as it completes, and the study's definition
    (rotor as TOML, grid or a digest of the designs, speeds, ``n_modes``,
    ``with_kind``, ``method``, chunking, package version) goes in its
    attributes. If the store exists and holds the same study, only its missing
    chunks are computed; a store of a different study is refused
    (``InputError`` naming the field that differs). ``resume``: ``None``
    (default) creates or continues; ``True`` requires the store to exist;
    ``False`` requires it not to. A resumed study keeps the store's chunking
    (results do not depend on it). With a store the result is read back from
    it (kept backed by the store with ``lazy=True``); its attribute
    ``chunks_stored`` counts the chunks found already done.

    The store never returns damaged data: each chunk's results carry a
    SHA-256 written beside its done flag, checked when the store is resumed
    and whenever results are read from it. A chunk that is missing,
    unreadable or altered is recomputed on resume (with a
    :class:`StoreDamageWarning` naming it); on reading, it raises
    ``InputError`` naming the store and the chunk. The store is created
    beside its path and renamed into place (a driver killed while creating
    it leaves nothing to repair), and one driver at a time writes it (the
    lock file ``<store>.lock``: a second one raises ``InputError`` at once).
    ``chunk_size`` is an integer >= 1.
    """
    names, rows, axes = _table(grid, designs)
    rpms = np.atleast_1d(np.asarray(rpm, dtype=float))
    if rpms.size == 0:
        raise _core.InputError("`rpm` is empty: give at least one rotor speed")
    per = max(1, _chunk_size(chunk_size) // len(rpms))
    chunks = [rows[i : i + per] for i in range(0, len(rows), per)]
    if store is not None:
        return _stored(
            rotor, names, rows, axes, chunks, per, rpms, n_modes, with_kind, method,
            client, retries, progress, lazy, store, resume,
        )  # fmt: skip
    if lazy:
        return _lazy(rotor, names, rows, axes, chunks, rpms, n_modes, method)
    parts = [None] * len(chunks)

    def keep(i, part):
        parts[i] = part

    _compute(
        rotor, names, chunks, range(len(chunks)), rpms, n_modes, with_kind, method,
        client, retries, Progress(len(chunks), "sweep", "chunk", show=progress), keep,
    )  # fmt: skip
    return _dataset(
        names,
        rows,
        axes,
        rpms,
        n_modes,
        len(chunks),
        np.concatenate([p[0] for p in parts]),
        np.concatenate([p[1] for p in parts]),
        np.concatenate([p[2] for p in parts]) if with_kind else None,
    )


def _compute(
    rotor, names, chunks, todo, rpms, n_modes, with_kind, method, client, retries, bar, done
):
    """Runs the chunks numbered ``todo``, here or on ``client``, calling
    ``done(i, part)`` as each one finishes; failed chunks raise at the end."""
    todo = list(todo)
    if not todo:
        return
    if client is None:
        with bar:
            for i in todo:
                done(i, _run_chunk(rotor, names, chunks[i], rpms, n_modes, with_kind, method))
                bar.step()
        return
    from distributed import as_completed

    remote = client.scatter(rotor, broadcast=True, hash=False)
    n = len(todo)
    futures = client.map(
        _run_chunk,
        [remote] * n,
        [names] * n,
        [chunks[i] for i in todo],
        [rpms] * n,
        [n_modes] * n,
        [with_kind] * n,
        [method] * n,
        retries=retries,
        pure=False,
    )
    index = {f.key: i for i, f in zip(todo, futures, strict=True)}
    failed = []
    with bar:
        for f in as_completed(futures):
            if f.status == "error":
                failed.append((index[f.key], repr(f.exception())))
            else:
                done(index[f.key], f.result())
            bar.step()
    if failed:
        raise _core.SolverError(
            f"{len(failed)} of {len(chunks)} chunks failed after "
            f"{retries} retries: " + "; ".join(f"chunk {i}: {e}" for i, e in failed[:5])
        )


def _lazy(rotor, names, rows, axes, chunks, rpms, n_modes, method):
    import dask
    import dask.array as da

    shared = dask.delayed(rotor, traverse=False)
    run = dask.delayed(_run_chunk, pure=True, nout=3)
    blocks = [run(shared, names, c, rpms, n_modes, False, method) for c in chunks]
    shape = lambda c: (len(c), len(rpms), n_modes)  # noqa: E731
    freq = da.concatenate(
        [da.from_delayed(b[0], shape(c), float) for b, c in zip(blocks, chunks, strict=True)]
    )
    zeta = da.concatenate(
        [da.from_delayed(b[1], shape(c), float) for b, c in zip(blocks, chunks, strict=True)]
    )
    return _dataset(names, rows, axes, rpms, n_modes, len(chunks), freq, zeta, None)


def _dataset(names, rows, axes, rpms, n_modes, n_chunks, freq, zeta, kind):
    import xarray as xr

    if axes is not None:
        dims = (*names, "rpm", "mode")
        shape = (*[len(a) for a in axes], len(rpms), n_modes)
        coords = {k: a for k, a in zip(names, axes, strict=True)}
    else:
        dims = ("design", "rpm", "mode")
        shape = (len(rows), len(rpms), n_modes)
        coords = {"design": np.arange(len(rows))}
        coords.update({k: ("design", rows[:, j]) for j, k in enumerate(names)})
    coords.update({"rpm": rpms, "mode": np.arange(n_modes)})
    data = {
        "frequency": (dims, freq.reshape(shape), {"units": "rad/s"}),
        "damping_ratio": (dims, zeta.reshape(shape), {"units": "1"}),
    }
    if kind is not None:
        data["kind"] = (dims, kind.reshape(shape).astype(str))
    return xr.Dataset(data, coords=coords, attrs={"chunks": n_chunks})


# The study store (``_store``): results over a flat ``design`` dimension,
# one Zarr chunk per study chunk, a ``chunk_done`` flag and a checksum per
# chunk written after the chunk's data.
_STUDY_ATTR = _store.STUDY_ATTR


def _definition(rotor, names, rows, axes, per, rpms, n_modes, with_kind, method):
    """The study's definition as stored: what makes its results what they are."""
    from . import __version__

    table = np.ascontiguousarray(rows, dtype="<f8")
    return {
        "format": _store.FORMAT,
        "rotormodes_version": __version__,
        "rotor_toml": rotor.to_toml(),
        "parameters": list(names),
        "grid": None if axes is None else {k: a.tolist() for k, a in zip(names, axes, strict=True)},
        "n_designs": len(rows),
        "designs_sha256": hashlib.sha256(table.tobytes()).hexdigest(),
        "rpm": rpms.tolist(),
        "n_modes": int(n_modes),
        "with_kind": bool(with_kind),
        "method": str(method),
        "designs_per_chunk": int(per),
    }


def _differs(stored, given):
    """The first field in which two study definitions differ, or None (the
    chunking is not one: results do not depend on it)."""
    for k in given:
        if k != "designs_per_chunk" and stored.get(k) != given[k]:
            return k
    return None


def _commit(path, i, per, part):
    """Writes chunk ``i``'s results into the store, then its checksum and
    done flag."""
    _store.commit(path, i, per, part)


def _stored(
    rotor, names, rows, axes, chunks, per, rpms, n_modes, with_kind, method,
    client, retries, progress, lazy, path, resume,
):  # fmt: skip
    path = os.fspath(path)
    # Names, values and counts checked by the core on the first design
    # before anything is written.
    first = {k: rows[:1, j] for j, k in enumerate(names)}
    rotor.batch(rpms[:1], first, n_modes=n_modes, method=method)
    definition = _definition(rotor, names, rows, axes, per, rpms, n_modes, with_kind, method)
    with _store.locked(path):
        found = _store.open_study(path, definition, resume, _differs)
        if found is None:
            _store.create(path, definition, names, rows, rpms, n_modes, with_kind, per, len(chunks))
            done = np.zeros(len(chunks), dtype=bool)
        else:  # the store's chunking, whatever `chunk_size` says now
            done, per = found
            chunks = [rows[i : i + per] for i in range(0, len(rows), per)]
        before = int(done.sum())
        todo = np.flatnonzero(~done)
        desc = "sweep" if before == 0 else f"sweep ({before} of {len(chunks)} chunks stored)"
        _compute(
            rotor, names, chunks, todo, rpms, n_modes, with_kind, method, client, retries,
            Progress(len(todo), desc, "chunk", show=progress),
            lambda i, part: _commit(path, i, per, part),
        )  # fmt: skip
        freq, zeta, kind = _store.read(path, len(rows), per, with_kind, lazy, rpms, n_modes)
    ds = _dataset(names, rows, axes, rpms, n_modes, len(chunks), freq, zeta, kind)
    ds.attrs.update({"chunks_stored": before, "store": path})
    return ds
