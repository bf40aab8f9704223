"""Build the course notebooks from their sources and execute them (development tool).

Each ``tools/notebooks/NN_name.py`` defines ``CELLS``, a list made with ``md(...)``
and ``code(...)``. This script turns each into ``notebooks/NN_name.ipynb`` and
executes it top to bottom in a fresh kernel (working directory ``notebooks/``),
so the committed notebook carries its outputs for nbval to compare::

    .venv/bin/python tools/build_notebooks.py            # all
    .venv/bin/python tools/build_notebooks.py 01 02      # some

Run it twice and ``git diff`` should show nothing but widget ids: the notebooks
are deterministic.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "tools" / "notebooks"
OUT = ROOT / "notebooks"


def md(text: str):
    return nbformat.v4.new_markdown_cell(textwrap.dedent(text).strip("\n"))


def code(text: str):
    return nbformat.v4.new_code_cell(textwrap.dedent(text).strip("\n"))


def load(path: Path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)
    mod.md, mod.code = md, code
    sys.modules[path.stem] = mod
    spec.loader.exec_module(mod)
    return mod.CELLS


def build(path: Path) -> float:
    nb = nbformat.v4.new_notebook()
    nb.cells = load(path)
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}  # fmt: skip
    nb.metadata["language_info"] = {"name": "python"}
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(OUT)}}).execute()  # fmt: skip
    dt = time.perf_counter() - t0
    for cell in nb.cells:  # no execution timestamps in the committed file
        cell.get("metadata", {}).pop("execution", None)
    target = OUT / f"{path.stem}.ipynb"
    nbformat.write(nb, target)
    # the project's lint and format rules cover notebooks too; formatting after the
    # run changes only white space in code cells, never an output
    ruff = Path(sys.executable).with_name("ruff")
    subprocess.run([str(ruff), "format", "-q", str(target)], check=True)
    subprocess.run([str(ruff), "check", "-q", str(target)], check=True)
    return dt


def main(argv):
    wanted = argv[1:]
    for path in sorted(SRC.glob("[0-9][0-9]_*.py")):
        if wanted and not any(path.name.startswith(w) for w in wanted):
            continue
        print(f"{path.stem}: {build(path):.1f} s", flush=True)


if __name__ == "__main__":
    main(sys.argv)
