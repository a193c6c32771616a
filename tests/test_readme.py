"""The examples in the README and docs run as written."""

import pathlib
import re

import pytest

import rotormodes as rm

ROOT = pathlib.Path(__file__).resolve().parents[1]


def python_blocks(path):
    return re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.S)


def run(path):
    blocks = python_blocks(path)
    assert blocks, f"{path.name} has a Python example"
    for code in blocks:
        exec(compile(code, str(path), "exec"), {"print": lambda *a, **k: None})


def test_readme_python_blocks_run():
    run(ROOT / "README.md")


def test_distributed_doc_example_runs():
    pytest.importorskip("distributed", reason="dask.distributed is not installed")
    run(ROOT / "docs" / "distributed.md")


def test_input_format_doc_example_parses():
    text = (ROOT / "docs" / "input-format.md").read_text()
    first = re.findall(r"```toml\n(.*?)```", text, flags=re.S)[0]
    rotor = rm.Rotor.from_toml(first)
    assert rotor.operating["rpm"] == 286.0
    assert rotor.retention.part_names == ["root_springs"]
    assert rotor.blade.total_mass == pytest.approx(14.34 * (6.096 - 1.6383) + 2.0)
