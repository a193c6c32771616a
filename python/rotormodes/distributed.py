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
import json
import os

import numpy as np

from . import _core
from ._output import Progress

__all__ = ["sweep"]


def _table(grid, designs):
    if (grid is None) == (designs is None):
        raise _core.InputError("give exactly one of `grid` (dict of values) or `designs` (table)")
    if grid is not None:
        names = list(grid)
        axes = [np.asarray(grid[k], dtype=float).ravel() for k in names]
        for k, a in zip(names, axes, strict=True):
            if a.size == 0:
                raise _core.InputError(f"`grid[{k!r}]` is empty")
        prod = list(itertools.product(*axes))
        rows = np.array(prod, dtype=float).reshape(len(prod), len(names))
        return names, rows, axes
    names = list(designs)
    cols = [np.asarray(designs[k], dtype=float).ravel() for k in names]
    n = {c.size for c in cols}
    if len(n) != 1:
        raise _core.InputError(f"`designs` columns differ in length: {sorted(n)}")
    return names, np.stack(cols, axis=1), None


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
    """
    names, rows, axes = _table(grid, designs)
    rpms = np.atleast_1d(np.asarray(rpm, dtype=float))
    per = max(1, int(chunk_size) // max(1, len(rpms)))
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


# The study store: results over a flat ``design`` dimension (the rows of the
# design table in order), Zarr chunks equal to the study's chunks, and a
# ``chunk_done`` flag per chunk written after the chunk's data, so a chunk
# counts as done only once all of its data is on disk.
_STUDY_ATTR = "rotormodes_study"
_KIND_WIDTH = 64  # characters kept of a mode name (the longest is under 50)


def _definition(rotor, names, rows, axes, per, rpms, n_modes, with_kind, method):
    """The study's definition as stored: what makes its results what they are."""
    from . import __version__

    table = np.ascontiguousarray(rows, dtype="<f8")
    return {
        "format": 1,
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


def _short(v, n=120):
    t = repr(v)
    return t if len(t) <= n else t[: n - 3] + "..."


def _open_study(path, definition, resume):
    """Opens the store at ``path`` for ``definition``: returns the chunks
    already done (a bool array) and the designs per chunk the store uses,
    or None when the store is new."""
    import xarray as xr

    exists = os.path.exists(path)
    if resume is True and not exists:
        raise _core.InputError(f"`store` {str(path)!r}: no such store to resume")
    if not exists:
        return None
    if resume is False:
        raise _core.InputError(
            f"`store` {str(path)!r} exists: resume it (resume=True) or remove it first"
        )
    try:
        z = xr.open_zarr(path, consolidated=False)
        stored = json.loads(z.attrs[_STUDY_ATTR])
    except Exception as e:  # noqa: BLE001 - any unreadable store is refused alike
        raise _core.InputError(
            f"`store` {str(path)!r} is not a rotormodes study store ({type(e).__name__}: {e})"
        ) from None
    field = _differs(stored, definition)
    if field is not None:
        was, now = stored.get(field), definition[field]
        show = (lambda v: "(not the same)") if field == "rotor_toml" else _short
        raise _core.InputError(
            f"`store` {str(path)!r} holds a different study: `{field}` differs "
            f"(stored {show(was)}, given {show(now)})"
        )
    return np.asarray(z["chunk_done"].values, dtype=bool), int(stored["designs_per_chunk"])


def _create_study(path, definition, names, rows, rpms, n_modes, with_kind, per, n_chunks):
    import dask.array as da
    import xarray as xr

    shape = (len(rows), len(rpms), n_modes)
    dims = ("design", "rpm", "mode")
    blocks = (per, len(rpms), n_modes)
    data = {
        "frequency": (dims, da.full(shape, np.nan, chunks=blocks), {"units": "rad/s"}),
        "damping_ratio": (dims, da.full(shape, np.nan, chunks=blocks), {"units": "1"}),
        "chunk_done": (("chunk",), np.zeros(n_chunks, dtype=bool)),
    }
    if with_kind:
        data["kind"] = (dims, da.full(shape, "", dtype=f"<U{_KIND_WIDTH}", chunks=blocks))
    coords = {"design": np.arange(len(rows)), "rpm": rpms, "mode": np.arange(n_modes)}
    coords.update({f"param_{k}": ("design", rows[:, j]) for j, k in enumerate(names)})
    ds = xr.Dataset(data, coords=coords, attrs={_STUDY_ATTR: json.dumps(definition)})
    encoding = {"chunk_done": {"chunks": (1,)}, "design": {"chunks": (per,)}}
    encoding.update({f"param_{k}": {"chunks": (per,)} for k in names})
    ds.to_zarr(path, mode="w-", compute=False, zarr_format=2, consolidated=False, encoding=encoding)


def _commit(path, i, per, part):
    """Writes chunk ``i``'s results into the store, then marks it done."""
    import xarray as xr

    freq, zeta, kind = part
    dims = ("design", "rpm", "mode")
    data = {"frequency": (dims, freq), "damping_ratio": (dims, zeta)}
    if kind is not None:
        if any(len(k) > _KIND_WIDTH for k in kind.ravel()):
            raise _core.SolverError(f"a mode name is longer than {_KIND_WIDTH} characters")
        data["kind"] = (dims, kind.astype(f"<U{_KIND_WIDTH}"))
    rows = slice(i * per, i * per + len(freq))
    xr.Dataset(data).to_zarr(path, region={"design": rows}, consolidated=False)
    flag = xr.Dataset({"chunk_done": (("chunk",), np.ones(1, dtype=bool))})
    flag.to_zarr(path, region={"chunk": slice(i, i + 1)}, consolidated=False)


def _stored(
    rotor, names, rows, axes, chunks, per, rpms, n_modes, with_kind, method,
    client, retries, progress, lazy, path, resume,
):  # fmt: skip
    import xarray as xr

    path = os.fspath(path)
    definition = _definition(rotor, names, rows, axes, per, rpms, n_modes, with_kind, method)
    found = _open_study(path, definition, resume)
    if found is None:
        _create_study(path, definition, names, rows, rpms, n_modes, with_kind, per, len(chunks))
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
    z = xr.open_zarr(path, consolidated=False)
    if not z["chunk_done"].values.all():
        raise _core.SolverError(f"`store` {path!r}: some chunks are still missing")
    pick = (lambda v: v.data) if lazy else (lambda v: v.values)
    ds = _dataset(
        names,
        rows,
        axes,
        rpms,
        n_modes,
        len(chunks),
        pick(z["frequency"]),
        pick(z["damping_ratio"]),
        pick(z["kind"]) if with_kind else None,
    )
    ds.attrs.update({"chunks_stored": before, "store": path})
    return ds
