"""Re-executes the example notebooks and saves them with their new outputs
(tests/test_notebooks.py fails on a stale saved output): run after a change
that alters what a notebook prints, with the package installed.

    python3 examples/refresh_outputs.py [NOTEBOOK.ipynb ...]
"""

import pathlib
import sys
import tempfile

import nbclient
import nbformat

HERE = pathlib.Path(__file__).resolve().parent


def refresh(path: pathlib.Path) -> None:
    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory() as d:
        nbclient.NotebookClient(
            nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": d}}
        ).execute()
    nbformat.write(nb, path)
    print(f"{path.name}: saved with fresh outputs")


if __name__ == "__main__":
    for p in [pathlib.Path(a) for a in sys.argv[1:]] or sorted(HERE.glob("*.ipynb")):
        refresh(p)
