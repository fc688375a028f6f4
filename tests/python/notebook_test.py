"""examples/quickstart.ipynb runs headless (nbconvert --execute with python3-ipykernel's
kernel, the package from PYTHONPATH) without an error cell, every code cell executed, and its
precision/recall plot written."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

pytest.importorskip("nbconvert")
pytest.importorskip("ipykernel")
pytest.importorskip("matplotlib")
nbformat = pytest.importorskip("nbformat")

NOTEBOOK = SOURCE_DIR / "examples" / "quickstart.ipynb"


def test_quickstart_runs_without_errors(tmp_path):
    out, plot = tmp_path / "executed.ipynb", tmp_path / "pr.png"
    # The kernel draws with its inline backend (no display needed; MPLBACKEND would override it).
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    # The heaps go under pytest's tmp_path (pruned by pytest), not a new /tmp folder per run.
    work = tmp_path / "work"
    env.update(SUPPORTBENCH_QUICKSTART_PLOT=str(plot), SUPPORTBENCH_QUICKSTART_OUT=str(work),
               PYDEVD_DISABLE_FILE_VALIDATION="1")
    r = subprocess.run(
        [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
         "--ExecutePreprocessor.timeout=240", "--output", str(out), str(NOTEBOOK)],
        capture_output=True, text=True, env=env, cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr[-4000:]
    nb = nbformat.read(str(out), as_version=4)
    cells = [c for c in nb.cells if c.cell_type == "code"]
    assert len(cells) >= 8
    errors = [o for c in cells for o in c.outputs if o.output_type == "error"]
    assert not errors, [(o.ename, o.evalue) for o in errors]
    assert all(c.execution_count is not None for c in cells)
    images = [o for c in cells for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(images) == 3  # depth and labels, the graph, precision/recall
    assert plot.stat().st_size > 10_000
    assert len(list((work / "heaps" / "scenes").iterdir())) == 5
    # The robot task ran: its report says the lift was checked and executed.
    robot = "".join(o.get("data", {}).get("text/plain", "") for o in cells[-2].outputs)
    assert "'action': 'lift'" in robot and "'executed'" in robot
