"""`rotormodes sweep --store DIR [--resume]`: the sweep as a study kept in a
Zarr store (docs/distributed.md, "Studies that survive their driver")."""

import numpy as np
import pytest

import rotormodes as rm
from rotormodes import cli

xr = pytest.importorskip("xarray", reason="xarray (the distributed extra) is not installed")
pytest.importorskip("zarr", reason="zarr (the distributed extra) is not installed")


def test_sweep_store_and_resume(tmp_path, capsys):
    store = str(tmp_path / "s.zarr")
    args = ["sweep", "--case", "I", "--param", "k_c", "--values", "log:1e4:1e7:7"]
    args += ["--rpm", "286", "--n-modes", "4", "--store", store, "--chunk-size", "2"]
    assert cli.main(args) == 0
    assert "4 chunks (0 found stored, 4 computed)" in capsys.readouterr().out
    assert cli.main([*args, "--resume"]) == 0
    assert "4 chunks (4 found stored, 0 computed)" in capsys.readouterr().out
    # What the store holds is the direct solve of each design.
    z = xr.open_zarr(store, consolidated=False)
    k_c = np.geomspace(1e4, 1e7, 7)
    np.testing.assert_allclose(z.param_k_c.values, k_c, rtol=1e-15)
    one = rm.paper.case("I").with_params(k_c=k_c[5]).modes(rpm=286.0)
    np.testing.assert_allclose(z.frequency.values[5, 0], one.frequency[:4], rtol=1e-12)
    assert list(z.kind.values[5, 0]) == one.kind[:4]


def test_sweep_store_refusals(tmp_path, capsys):
    store = str(tmp_path / "s.zarr")
    base = ["sweep", "--case", "I", "--param", "k_c", "--values", "1e5,1e6", "--rpm", "286"]
    assert cli.main([*base, "--resume"]) == 2
    assert "--resume needs --store" in capsys.readouterr().err
    assert cli.main([*base, "--store", store, "--resume"]) == 2
    assert "no such store" in capsys.readouterr().err
    assert cli.main([*base, "--store", store, "--csv", str(tmp_path / "x.csv")]) == 2
    assert cli.main([*base, "--store", store]) == 0
    assert cli.main([*base[:-1], "250", "--store", store]) == 2
    assert "`rpm` differs" in capsys.readouterr().err


def test_sweep_store_over_rpm(tmp_path, capsys):
    store = str(tmp_path / "r.zarr")
    args = ["sweep", "--case", "II", "--param", "rpm", "--values", "0:300:4", "--n-modes", "3"]
    assert cli.main([*args, "--store", store]) == 0
    z = xr.open_zarr(store, consolidated=False)
    one = rm.paper.case("II").modes(rpm=200.0)
    np.testing.assert_allclose(z.frequency.values[0, 2], one.frequency[:3], rtol=1e-12)


# ---- Faults of the store on the command line ---------------------------------
_ARGS = ["sweep", "--case", "II", "--param", "k_c", "--values", "log:1e4:1e7:7"]
_ARGS += ["--rpm", "286", "--n-modes", "4", "--chunk-size", "2"]


def _flip(f):
    data = f.read_bytes()
    i = len(data) // 2
    f.write_bytes(data[:i] + bytes([data[i] ^ 0x10]) + data[i + 1 :])


@pytest.mark.parametrize("fault", ["missing", "truncated", "bit-flipped"])
def test_resume_recomputes_damaged_chunks_one_line_each(tmp_path, capsys, fault):
    store, ref = tmp_path / "s.zarr", tmp_path / "ref.zarr"
    assert cli.main([*_ARGS, "--store", str(ref)]) == 0
    assert cli.main([*_ARGS, "--store", str(store)]) == 0
    capsys.readouterr()
    for i in (0, 2):
        f = store / "frequency" / f"{i}.0.0"
        if fault == "missing":
            f.unlink()
        elif fault == "truncated":
            f.write_bytes(f.read_bytes()[:10])
        else:
            _flip(f)
    assert cli.main([*_ARGS, "--store", str(store), "--resume"]) == 0
    out = capsys.readouterr()
    lines = out.err.splitlines()
    assert len(lines) == 2 and all(x.startswith("rotormodes: warning: `store` ") for x in lines)
    assert "chunk 0 " in lines[0] and "chunk 2 " in lines[1] and "recomputing it" in lines[0]
    assert "4 chunks (2 found stored, 2 computed)" in out.out
    a, b = (xr.open_zarr(p, consolidated=False) for p in (store, ref))
    np.testing.assert_array_equal(a.frequency.values, b.frequency.values)
    np.testing.assert_array_equal(a.damping_ratio.values, b.damping_ratio.values)
    assert (a.kind.values == b.kind.values).all()


def test_store_faults_that_cannot_be_repaired_exit_2_with_one_line(tmp_path, capsys):
    store = tmp_path / "s.zarr"
    assert cli.main([*_ARGS, "--store", str(store)]) == 0
    capsys.readouterr()
    # The study definition (the group's attributes) damaged: refused, kept.
    attrs = store / ".zattrs"
    good = attrs.read_bytes()
    attrs.write_bytes(good[:40])
    assert cli.main([*_ARGS, "--store", str(store), "--resume"]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.startswith("rotormodes: error: `store` ")
    attrs.write_bytes(good)
    # A variable removed: refused.
    import shutil

    shutil.copytree(store, tmp_path / "t.zarr")
    shutil.rmtree(tmp_path / "t.zarr" / "damping_ratio")
    assert cli.main([*_ARGS, "--store", str(tmp_path / "t.zarr"), "--resume"]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "`damping_ratio` is missing" in err
    # A chunk count that is not one.
    assert cli.main([*_ARGS[:-1], "0", "--store", str(tmp_path / "u.zarr")]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "`chunk_size`: 0" in err


def test_store_in_use_exits_2_with_one_line(tmp_path, capsys):
    import fcntl
    import os

    store = tmp_path / "s.zarr"
    fd = os.open(f"{store}.lock", os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        os.write(fd, b"pid 12345 on elsewhere")
        assert cli.main([*_ARGS, "--store", str(store)]) == 2
        err = capsys.readouterr().err
        assert len(err.splitlines()) == 1
        assert "in use by another process (pid 12345 on elsewhere)" in err
        assert not store.exists()
    finally:
        os.close(fd)
    assert cli.main([*_ARGS, "--store", str(store)]) == 0
