"""Distributed design studies: pickling, the local path, and a
real 2-worker LocalCluster giving the same numbers bit for bit."""

import pickle

import numpy as np
import pytest

import rotormodes as rm

xr = pytest.importorskip("xarray", reason="xarray (the distributed extra) is not installed")
distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed")

from rotormodes import distributed as rmd  # noqa: E402


@pytest.mark.parametrize("name", rm.paper.CASES)
def test_pickle_round_trip_is_exact(name):
    rotor = rm.paper.case(name, modes=(5, 5, 3), delta3_deg=-10.0)
    back = pickle.loads(pickle.dumps(rotor))
    np.testing.assert_array_equal(back.modes(rpm=286).eigenvalues, rotor.modes(rpm=286).eigenvalues)
    blade = pickle.loads(pickle.dumps(rotor.blade))
    assert (
        blade.cantilever_frequencies()["lag"].tolist()
        == rotor.blade.cantilever_frequencies()["lag"].tolist()
    )
    ret = pickle.loads(pickle.dumps(rotor.retention))
    assert ret.params == rotor.retention.params


def test_grid_and_designs_match_direct_solves():
    rotor = rm.paper.case("I")
    ds = rmd.sweep(
        rotor,
        {"k_y": [1.7e5, 6.79e5], "k_c": [1e6, 2e6, 3e6]},
        rpm=[250.0, 286.0],
        n_modes=4,
        chunk_size=3,
    )
    assert ds.frequency.shape == (2, 3, 2, 4) and ds.attrs["chunks"] > 1
    f = rotor.with_params(k_y=6.79e5, k_c=2e6).modes(rpm=286.0)
    np.testing.assert_allclose(
        ds.frequency.sel(k_y=6.79e5, k_c=2e6, rpm=286.0), f.frequency[:4], rtol=1e-12
    )
    assert list(ds.kind.sel(k_y=6.79e5, k_c=2e6, rpm=286.0).values) == f.kind[:4]
    rng = np.random.default_rng(1)
    mc = {"k_y": 6.79e5 * rng.normal(1, 0.1, 7), "c_xi": 1.5e5 * rng.normal(1, 0.1, 7)}
    d2 = rmd.sweep(rotor, designs=mc, rpm=286.0, n_modes=3, with_kind=False)
    assert d2.frequency.dims == ("design", "rpm", "mode")
    one = rotor.with_params(k_y=mc["k_y"][4], c_xi=mc["c_xi"][4]).modes(rpm=286.0)
    np.testing.assert_allclose(d2.frequency[4, 0], one.frequency[:3], rtol=1e-12)


def test_local_cluster_is_bit_identical_whatever_the_chunking():
    rotor = rm.paper.case("II")
    grid = {"k_c": np.geomspace(1e4, 1e7, 5), "delta3_deg": [-30.0, 0.0, 30.0]}
    local = rmd.sweep(rotor, grid, rpm=[200.0, 286.0], n_modes=5, chunk_size=4)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = rmd.sweep(rotor, grid, rpm=[200.0, 286.0], n_modes=5, client=client, chunk_size=6)
        other = rmd.sweep(rotor, grid, rpm=[200.0, 286.0], n_modes=5, client=client, chunk_size=30)
    for ds in (remote, other):
        np.testing.assert_array_equal(ds.frequency.values, local.frequency.values)
        np.testing.assert_array_equal(ds.damping_ratio.values, local.damping_ratio.values)
        assert (ds.kind.values == local.kind.values).all()


def test_failed_chunks_are_reported():
    rotor = rm.paper.case("II")
    with pytest.raises(rm.InputError, match="k_c"):
        rmd.sweep(rotor, {"k_c": [1e6, -1.0]}, rpm=286.0, n_modes=3)
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        with pytest.raises(rm.SolverError, match="chunks failed"):
            rmd.sweep(
                rotor,
                {"k_c": [1e6, -1.0]},
                rpm=286.0,
                n_modes=3,
                client=client,
                chunk_size=1,
                retries=1,
            )


def test_module_docstring_example_runs():
    import doctest

    assert doctest.testmod(rmd).failed == 0


def test_lazy_results_compute_to_the_eager_ones():
    import dask.array as da

    rotor = rm.paper.case("I")
    grid = {"k_y": [1.7e5, 6.79e5], "k_c": [1e6, 2e6, 3e6]}
    eager = rmd.sweep(rotor, grid, rpm=[250.0, 286.0], n_modes=4, with_kind=False, chunk_size=4)
    lazy = rmd.sweep(rotor, grid, rpm=[250.0, 286.0], n_modes=4, chunk_size=4, lazy=True)
    assert isinstance(lazy.frequency.data, da.Array)
    np.testing.assert_array_equal(lazy.frequency.values, eager.frequency.values)
    np.testing.assert_array_equal(lazy.damping_ratio.values, eager.damping_ratio.values)


# ---- Studies kept in a Zarr store -------------------------------------------
@pytest.fixture
def zarr_store():
    pytest.importorskip("zarr", reason="zarr (the distributed extra) is not installed")


_GRID = {"k_c": [1e5, 3e5, 1e6, 3e6, 1e7, 3e7], "delta3_deg": [-20.0, 20.0]}
_RPM = [250.0, 286.0]
# 12 designs x 2 speeds, chunk_size 4 -> 2 designs a chunk -> 6 chunks.
_KW = {"rpm": _RPM, "n_modes": 4, "chunk_size": 4, "progress": False}

_CHILD = r"""
import os, sys, time
import rotormodes as rm
from rotormodes import distributed as rmd

log, ready, store, grid = sys.argv[1], sys.argv[2], sys.argv[3], eval(sys.argv[4])
run, commit = rmd._run_chunk, rmd._commit

def counted(rotor, names, rows, *rest):
    out = run(rotor, names, rows, *rest)
    with open(log, "a") as f:
        f.write(repr(tuple(rows[0].tolist())) + "\n")
    return out

n_stored = [0]

def commit_then_hang(*args):
    commit(*args)
    n_stored[0] += 1
    if n_stored[0] == 3:
        open(ready, "w").close()
        time.sleep(600)  # killed here by the test, with SIGKILL

rmd._run_chunk, rmd._commit = counted, commit_then_hang
rmd.sweep(rm.paper.case("II"), grid, store=store, rpm=[250.0, 286.0], n_modes=4,
          chunk_size=4, progress=False)
"""


def _counting(monkeypatch, seen):
    run = rmd._run_chunk

    def counted(rotor, names, rows, *rest):
        seen.append(tuple(rows[0].tolist()))
        return run(rotor, names, rows, *rest)

    monkeypatch.setattr(rmd, "_run_chunk", counted)


def test_sigkilled_study_resumes_to_the_uninterrupted_result(zarr_store, tmp_path, monkeypatch):
    import signal
    import subprocess
    import sys
    import time

    rotor = rm.paper.case("II")
    store, log, ready = tmp_path / "study.zarr", tmp_path / "chunks.log", tmp_path / "ready"
    child = subprocess.Popen(
        [sys.executable, "-c", _CHILD, str(log), str(ready), str(store), repr(_GRID)]
    )
    try:
        deadline = time.monotonic() + 120
        while not ready.exists():
            assert child.poll() is None, "the study process ended before it was killed"
            assert time.monotonic() < deadline, "the study process never stored 3 chunks"
            time.sleep(0.05)
        child.send_signal(signal.SIGKILL)
        assert child.wait(timeout=30) == -signal.SIGKILL
    finally:
        if child.poll() is None:
            child.kill()
    before = [eval(line) for line in log.read_text().splitlines()]
    assert len(before) == 3
    assert int(xr.open_zarr(store, consolidated=False).chunk_done.sum()) == 3

    again = []
    _counting(monkeypatch, again)
    resumed = rmd.sweep(rotor, _GRID, store=store, resume=True, **_KW)
    # Every one of the 6 chunks computed exactly once over the two runs.
    assert len(again) == 3 and resumed.attrs["chunks_stored"] == 3
    assert sorted(before + again) == sorted(set(before + again)) and len(set(before + again)) == 6

    monkeypatch.undo()
    whole = rmd.sweep(rotor, _GRID, **_KW)
    assert resumed.frequency.dims == whole.frequency.dims
    np.testing.assert_array_equal(resumed.frequency.values, whole.frequency.values)
    np.testing.assert_array_equal(resumed.damping_ratio.values, whole.damping_ratio.values)
    assert (resumed.kind.values == whole.kind.values).all()
    # A study already complete computes nothing more.
    none = []
    _counting(monkeypatch, none)
    rmd.sweep(rotor, _GRID, store=store, **_KW)
    assert none == []


def test_store_of_a_different_study_is_refused(zarr_store, tmp_path):
    rotor = rm.paper.case("I")
    store = tmp_path / "s.zarr"
    grid = {"k_y": [1.7e5, 6.79e5]}
    rmd.sweep(rotor, grid, store=store, **_KW)
    with pytest.raises(rm.InputError, match="`rpm` differs"):
        rmd.sweep(rotor, grid, store=store, **{**_KW, "rpm": [286.0]})
    with pytest.raises(rm.InputError, match="`rotor_toml` differs"):
        rmd.sweep(rm.paper.case("II"), grid, store=store, **_KW)
    with pytest.raises(rm.InputError, match="`grid` differs"):
        rmd.sweep(rotor, {"k_y": [1.7e5, 7e5]}, store=store, **_KW)
    with pytest.raises(rm.InputError, match="`n_modes` differs"):
        rmd.sweep(rotor, grid, store=store, **{**_KW, "n_modes": 3})
    with pytest.raises(rm.InputError, match="exists"):
        rmd.sweep(rotor, grid, store=store, resume=False, **_KW)
    with pytest.raises(rm.InputError, match="no such store"):
        rmd.sweep(rotor, grid, store=tmp_path / "none.zarr", resume=True, **_KW)
    (tmp_path / "junk").mkdir()
    with pytest.raises(rm.InputError, match="not a rotormodes study store"):
        rmd.sweep(rotor, grid, store=tmp_path / "junk", **_KW)
    designs = {"k_y": [1.7e5, 6.79e5, 3e5]}
    rmd.sweep(rotor, designs=designs, store=tmp_path / "d.zarr", **_KW)
    with pytest.raises(rm.InputError, match="`designs_sha256` differs"):
        rmd.sweep(rotor, designs={"k_y": [1.7e5, 6.79e5, 3.1e5]}, store=tmp_path / "d.zarr", **_KW)


def test_store_records_the_study_definition(zarr_store, tmp_path):
    import json

    rotor = rm.paper.case("I")
    ds = rmd.sweep(rotor, {"k_y": [1.7e5, 6.79e5]}, store=tmp_path / "s.zarr", **_KW)
    z = xr.open_zarr(tmp_path / "s.zarr", consolidated=False)
    d = json.loads(z.attrs["rotormodes_study"])
    assert d["rotormodes_version"] == rm.__version__
    assert rm.Rotor.from_toml(d["rotor_toml"]).to_toml() == rotor.to_toml()
    assert d["grid"] == {"k_y": [1.7e5, 6.79e5]} and d["rpm"] == _RPM
    np.testing.assert_array_equal(z.param_k_y.values, [1.7e5, 6.79e5])
    assert ds.attrs["chunks_stored"] == 0


def test_store_resumes_on_a_local_cluster_to_the_local_result(zarr_store, tmp_path, monkeypatch):
    rotor = rm.paper.case("II")
    store = tmp_path / "study.zarr"
    local = rmd.sweep(rotor, _GRID, **_KW)
    # A partial store: the first run stops after 2 chunks.
    commit, calls = rmd._commit, []

    def commit_twice(*args):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(args[1])
        commit(*args)

    monkeypatch.setattr(rmd, "_commit", commit_twice)
    with pytest.raises(KeyboardInterrupt):
        rmd.sweep(rotor, _GRID, store=store, **_KW)
    monkeypatch.undo()
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        ds = rmd.sweep(rotor, _GRID, store=store, client=client, **_KW)
        lazy = rmd.sweep(rotor, _GRID, store=store, client=client, lazy=True, **_KW)
    assert ds.attrs["chunks_stored"] == 2 and lazy.attrs["chunks_stored"] == 6
    np.testing.assert_array_equal(ds.frequency.values, local.frequency.values)
    np.testing.assert_array_equal(ds.damping_ratio.values, local.damping_ratio.values)
    assert (ds.kind.values == local.kind.values).all()
    np.testing.assert_array_equal(lazy.frequency.values, local.frequency.values)


def test_resumed_study_keeps_the_store_chunking(zarr_store, tmp_path):
    rotor = rm.paper.case("I")
    store = tmp_path / "s.zarr"
    first = rmd.sweep(rotor, {"k_y": [1.7e5, 3e5, 6.79e5]}, store=store, **_KW)
    again = rmd.sweep(
        rotor, {"k_y": [1.7e5, 3e5, 6.79e5]}, store=store, **{**_KW, "chunk_size": 99}
    )
    assert again.attrs["chunks"] == first.attrs["chunks"] == again.attrs["chunks_stored"] == 2
    np.testing.assert_array_equal(again.frequency.values, first.frequency.values)


# ---- Store faults: every damaged chunk recomputed, never returned -----------
# Each test injects one fault into a finished (or interrupted) store and
# compares what the store then gives with an uninterrupted run, bit for bit.
def _chunk_file(store, var, i):
    """Chunk ``i`` of ``var`` in the store's Zarr format-2 layout."""
    f = store / var / (f"{i}" if var.startswith("chunk_") else f"{i}.0.0")
    assert f.is_file(), f
    return f


def _damage(f, fault):
    data = f.read_bytes()
    if fault == "missing":
        f.unlink()
    elif fault == "truncated":
        f.write_bytes(data[: len(data) // 2])
    else:  # one bit flipped in the middle of the compressed bytes
        i = len(data) // 2
        f.write_bytes(data[:i] + bytes([data[i] ^ 0x10]) + data[i + 1 :])


def _same(ds, whole):
    np.testing.assert_array_equal(ds.frequency.values, whole.frequency.values)
    np.testing.assert_array_equal(ds.damping_ratio.values, whole.damping_ratio.values)
    assert (ds.kind.values == whole.kind.values).all()


@pytest.fixture(scope="module")
def whole():
    """The uninterrupted run, without a store."""
    return rmd.sweep(rm.paper.case("II"), _GRID, **_KW)


@pytest.mark.parametrize("fault", ["missing", "truncated", "bit-flipped"])
@pytest.mark.parametrize("var", ["frequency", "damping_ratio", "kind"])
def test_damaged_chunk_is_recomputed_on_resume(
    zarr_store, tmp_path, monkeypatch, whole, fault, var
):
    rotor, store = rm.paper.case("II"), tmp_path / "s.zarr"
    rmd.sweep(rotor, _GRID, store=store, **_KW)
    _damage(_chunk_file(store, var, 4), fault)
    again = []
    _counting(monkeypatch, again)
    with pytest.warns(rmd.StoreDamageWarning, match=r"chunk 4 \(designs 8-9\)") as w:
        ds = rmd.sweep(rotor, _GRID, store=store, resume=True, **_KW)
    w = [x for x in w if issubclass(x.category, rmd.StoreDamageWarning)]
    assert len(w) == 1 and "recomputing it" in str(w[0].message)
    # Only the damaged chunk was recomputed, and what comes back is the
    # uninterrupted run's.
    assert again == [tuple(rmd._table(_GRID, None)[1][8].tolist())]
    assert ds.attrs["chunks_stored"] == 5
    _same(ds, whole)
    # The store is whole again: read without a warning, nothing recomputed.
    again.clear()
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _same(rmd.sweep(rotor, _GRID, store=store, resume=True, **_KW), whole)
    assert again == []


def test_damaged_flags_count_as_not_done(zarr_store, tmp_path, whole):
    rotor, store = rm.paper.case("II"), tmp_path / "s.zarr"
    rmd.sweep(rotor, _GRID, store=store, **_KW)
    _damage(_chunk_file(store, "chunk_done", 1), "bit-flipped")
    _damage(_chunk_file(store, "chunk_sha256", 3), "missing")
    with pytest.warns(rmd.StoreDamageWarning) as w:
        ds = rmd.sweep(rotor, _GRID, store=store, resume=True, **_KW)
    said = " ".join(str(x.message) for x in w if issubclass(x.category, rmd.StoreDamageWarning))
    assert "chunk 1" in said and "chunk 3" in said
    assert ds.attrs["chunks_stored"] == 4
    _same(ds, whole)


@pytest.mark.parametrize("fault", ["missing", "truncated", "bit-flipped"])
def test_reading_a_damaged_chunk_names_the_store_and_the_chunk(zarr_store, tmp_path, fault):
    rotor, store = rm.paper.case("II"), tmp_path / "s.zarr"
    lazy = rmd.sweep(rotor, _GRID, store=store, lazy=True, **_KW)
    _damage(_chunk_file(store, "frequency", 2), fault)
    with pytest.raises(rm.InputError, match=r"`store` '.*s\.zarr': chunk 2 \(designs 4-5\)"):
        lazy.frequency.values  # noqa: B018 - reading is the test
    # The other chunks (here one k_c value each) still read.
    others = [0, 1, 3, 4, 5]
    np.testing.assert_array_equal(
        lazy.frequency.isel(k_c=others).values,
        rmd.sweep(rotor, _GRID, **_KW).frequency.isel(k_c=others).values,
    )


def test_chunk_damaged_during_the_run_is_not_returned(zarr_store, tmp_path, monkeypatch):
    # The eager result is read back and verified: a chunk damaged after it
    # was written (here by the run itself, between commits) raises.
    rotor, store = rm.paper.case("II"), tmp_path / "s.zarr"
    commit = rmd._commit

    def commit_and_damage(path, i, per, part):
        commit(path, i, per, part)
        if i == 5:
            _damage(_chunk_file(store, "kind", 0), "truncated")

    monkeypatch.setattr(rmd, "_commit", commit_and_damage)
    with pytest.raises(rm.InputError, match=r"chunk 0 \(designs 0-1\) is unreadable"):
        rmd.sweep(rotor, _GRID, store=store, **_KW)


_KILLED_IN_CREATION = r"""
import os, sys, time
import xarray as xr
import rotormodes as rm
from rotormodes import distributed as rmd

ready, store, grid = sys.argv[1], sys.argv[2], eval(sys.argv[3])
write = xr.Dataset.to_zarr

def group_then_hang(self, path, *args, **kw):
    # The store's directory and group with the study's attributes, no
    # variables yet: where a driver killed in its first milliseconds stops.
    write(xr.Dataset(attrs=self.attrs), path, *args, **{**kw, "compute": True, "encoding": {}})
    open(ready, "w").close()
    time.sleep(600)  # killed here by the test, with SIGKILL

xr.Dataset.to_zarr = group_then_hang
rmd.sweep(rm.paper.case("II"), grid, store=store, rpm=[250.0, 286.0], n_modes=4,
          chunk_size=4, progress=False)
"""


def _run_until(script, ready, *args):
    import subprocess
    import sys
    import time

    child = subprocess.Popen([sys.executable, "-c", script, str(ready), *map(str, args)])
    deadline = time.monotonic() + 120
    while not ready.exists():
        assert child.poll() is None, "the study process ended before it was killed"
        assert time.monotonic() < deadline, "the study process never got there"
        time.sleep(0.05)
    return child


def _kill(child):
    import signal

    child.send_signal(signal.SIGKILL)
    assert child.wait(timeout=30) == -signal.SIGKILL


def test_driver_killed_while_creating_the_store_is_resumed(zarr_store, tmp_path, whole):
    store, ready = tmp_path / "s.zarr", tmp_path / "ready"
    _kill(_run_until(_KILLED_IN_CREATION, ready, store, repr(_GRID)))
    # Nothing half-made at the store's path: it was being made beside it.
    assert not store.exists()
    with pytest.warns(rmd.StoreDamageWarning, match="creation was interrupted"):
        ds = rmd.sweep(rm.paper.case("II"), _GRID, store=store, resume=True, **_KW)
    assert ds.attrs["chunks_stored"] == 0
    _same(ds, whole)
    assert [p.name for p in tmp_path.iterdir() if "creating" in p.name] == []


def test_incomplete_store_at_its_path_is_created_anew(zarr_store, tmp_path, whole):
    # A store left with its directory, group and study attributes but no
    # variables (what an interrupted creation left before creation moved
    # beside the path) is completed by resume=True.
    rotor, store = rm.paper.case("II"), tmp_path / "s.zarr"
    rmd.sweep(rotor, _GRID, store=tmp_path / "ref.zarr", **_KW)
    store.mkdir()
    for name in (".zgroup", ".zattrs"):
        (store / name).write_bytes((tmp_path / "ref.zarr" / name).read_bytes())
    with pytest.warns(rmd.StoreDamageWarning, match="creation never finished"):
        ds = rmd.sweep(rotor, _GRID, store=store, resume=True, **_KW)
    _same(ds, whole)
    # A directory that is not a study store is never replaced.
    other = tmp_path / "other.zarr"
    other.mkdir()
    (other / "data.txt").write_text("keep me")
    with pytest.raises(rm.InputError, match="not a rotormodes study store"):
        rmd.sweep(rotor, _GRID, store=other, **_KW)
    assert (other / "data.txt").read_text() == "keep me"


_HOLD = r"""
import sys, time
import rotormodes as rm
from rotormodes import distributed as rmd

ready, store, grid = sys.argv[1], sys.argv[2], eval(sys.argv[3])
commit, n = rmd._commit, [0]

def commit_then_hang(*args):
    commit(*args)
    n[0] += 1
    if n[0] == 2:
        open(ready, "w").close()
        time.sleep(600)  # killed here by the test, with SIGKILL

rmd._commit = commit_then_hang
rmd.sweep(rm.paper.case("II"), grid, store=store, rpm=[250.0, 286.0], n_modes=4,
          chunk_size=4, progress=False)
"""


def test_a_second_resumer_is_refused_while_the_first_writes(
    zarr_store, tmp_path, monkeypatch, whole
):
    store, ready = tmp_path / "s.zarr", tmp_path / "ready"
    child = _run_until(_HOLD, ready, store, repr(_GRID))
    try:
        seen = []
        _counting(monkeypatch, seen)
        with pytest.raises(rm.InputError, match=rf"in use by another process \(pid {child.pid} "):
            rmd.sweep(rm.paper.case("II"), _GRID, store=store, resume=True, **_KW)
        assert seen == []  # refused before computing or writing anything
    finally:
        _kill(child)
    # The lock died with its process: the study resumes to the whole result.
    ds = rmd.sweep(rm.paper.case("II"), _GRID, store=store, resume=True, **_KW)
    assert ds.attrs["chunks_stored"] == 2
    _same(ds, whole)


_RACE = r"""
import sys
import rotormodes as rm
from rotormodes import distributed as rmd

store, grid = sys.argv[1], eval(sys.argv[2])
try:
    ds = rmd.sweep(rm.paper.case("II"), grid, store=store, rpm=[250.0, 286.0], n_modes=4,
                   chunk_size=4, progress=False)
except rm.InputError as e:
    assert "in use by another process" in str(e), e
    sys.exit(3)
"""


def test_two_resumers_started_together_do_not_corrupt_the_store(zarr_store, tmp_path, whole):
    import subprocess
    import sys

    store = tmp_path / "s.zarr"
    big = {**_GRID, "k_c": np.geomspace(1e5, 3e7, 24).tolist()}
    runs = [
        subprocess.Popen([sys.executable, "-c", _RACE, str(store), repr(big)]) for _ in range(2)
    ]
    codes = sorted(p.wait(timeout=300) for p in runs)
    # One wrote the store; the other, if it overlapped, was refused at once.
    assert codes in ([0, 0], [0, 3])
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no chunk is damaged
        ds = rmd.sweep(rm.paper.case("II"), big, store=store, resume=True, **_KW)
    assert ds.attrs["chunks_stored"] == ds.attrs["chunks"]
    ref = rmd.sweep(rm.paper.case("II"), big, **_KW)
    _same(ds, ref)


def test_chunk_size_and_speeds_are_checked(zarr_store, tmp_path):
    rotor = rm.paper.case("I")
    with pytest.raises(rm.InputError, match=r"`chunk_size`: 0 \(at least 1") as e:
        rmd.sweep(rotor, {"k_y": [1.7e5]}, rpm=286.0, chunk_size=0)
    assert (e.value.field, e.value.value) == ("chunk_size", "0")
    with pytest.raises(rm.InputTypeError, match="chunk_size") as e:
        rmd.sweep(rotor, {"k_y": [1.7e5]}, rpm=286.0, chunk_size=2.5)
    assert e.value.field == "chunk_size"
    # An empty axis, of a grid or of a design table, is named.
    with pytest.raises(rm.InputError, match=r"`grid\['k_y'\]` is empty") as e:
        rmd.sweep(rotor, grid={"k_y": []}, rpm=286.0)
    assert e.value.field == "grid.k_y"
    with pytest.raises(rm.InputError, match=r"`designs\['k_y'\]` is empty") as e:
        rmd.sweep(rotor, designs={"k_y": []}, rpm=286.0)
    assert e.value.field == "designs.k_y"
    with pytest.raises(rm.InputError, match="`rpm` is empty"):
        rmd.sweep(rotor, {"k_y": [1.7e5]}, rpm=[])
    # Counts are the core's to check, before any store is made.
    with pytest.raises(rm.InputError, match="n_modes"):
        rmd.sweep(rotor, {"k_y": [1.7e5]}, rpm=286.0, n_modes=0, store=tmp_path / "s.zarr")
    assert not (tmp_path / "s.zarr").exists()


def test_store_in_a_new_directory_is_made_with_its_lock_beside(zarr_store, tmp_path):
    store = tmp_path / "new" / "dir" / "s.zarr"
    ds = rmd.sweep(rm.paper.case("I"), {"k_y": [1.7e5, 3e5]}, store=store, **_KW)
    assert store.is_dir() and (tmp_path / "new" / "dir" / "s.zarr.lock").is_file()
    assert ds.attrs["chunks_stored"] == 0 and ds.attrs["chunks"] == 1


def test_table_scales_are_study_parameters():
    """Tabulated properties as parameters (docs/theory.md §8, "Table
    scales") in a distributed study: a blade scale and a flexbeam scale on
    a grid, each point against the rotor solved directly with them."""
    rotor = rm.io.load_example("bearingless")
    grid = {"blade.mass_scale": [0.9, 1.1], "flexbeam.ei_lag_scale": [0.5, 2.0]}
    ds = rmd.sweep(rotor, grid, rpm=[300.0, 400.0], n_modes=3, chunk_size=2)
    for m in grid["blade.mass_scale"]:
        for e in grid["flexbeam.ei_lag_scale"]:
            point = {"blade.mass_scale": m, "flexbeam.ei_lag_scale": e}
            f = rotor.with_params(**point).modes(rpm=400.0)
            np.testing.assert_allclose(
                ds.frequency.sel(**point, rpm=400.0), f.frequency[:3], rtol=1e-12
            )
