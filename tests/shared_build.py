"""Outputs several tests read, built once per test run (also under pytest-xdist)."""

import contextlib
import fcntl
import os
import shutil


@contextlib.contextmanager
def built_once(tmp_path_factory, name):
    """``(directory, done)`` for an output built once per test run: under
    pytest-xdist the workers share one directory (the run's base temporary
    directory, which they have in common), the first builds it while the
    others wait on a lock, and the rest reuse it (``done`` true). The build
    counts as done when the ``with`` block exits without an error."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent
    out = base / f"shared-{name}"
    with open(base / f"shared-{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        done = (out / ".built").exists()
        if not done:
            shutil.rmtree(out, ignore_errors=True)
            out.mkdir()
        yield out, done
        (out / ".built").touch()
