"""No source file a newcomer cannot hold in their head: every Rust and Python
file under ``src/`` and ``python/`` has at most 600 lines, so a concept that
grows past that is split into modules of its own (as ``rotormodes.formats``
is, one module per file format).

The type stubs of the native module (``python/rotormodes/_core.pyi``) are not
counted: they are one declaration per binding of the whole native module,
checked against it by stubtest, not code read as a unit."""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIMIT = 600
SUFFIXES = (".rs", ".py")


def source_files():
    for top in ("src", "python"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.suffix in SUFFIXES and path.is_file():
                yield path


def too_long(paths, root=ROOT) -> list[str]:
    """``"path: N lines"`` for each of ``paths`` over the limit."""
    out = []
    for p in paths:
        n = len(p.read_text(encoding="utf-8").splitlines())
        if n > LIMIT:
            out.append(f"{p.relative_to(root).as_posix()}: {n} lines")
    return out


def test_the_sources_are_found():
    names = {p.relative_to(ROOT).as_posix() for p in source_files()}
    assert "src/lib.rs" in names
    assert "python/rotormodes/__init__.py" in names


def test_no_source_file_over_600_lines():
    long = too_long(source_files())
    assert not long, f"files over {LIMIT} lines (split them by concept):\n" + "\n".join(long)


def test_a_long_file_is_named_with_its_count(tmp_path):
    (tmp_path / "short.py").write_text("x = 1\n" * LIMIT)
    (tmp_path / "long.rs").write_text("// x\n" * (LIMIT + 1))
    paths = sorted(tmp_path.iterdir())
    assert too_long(paths, root=tmp_path) == [f"long.rs: {LIMIT + 1} lines"]
