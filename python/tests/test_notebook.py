"""The example notebook runs: its code cells executed in order in one
namespace, figures drawn off screen (no Jupyter needed)."""

import json
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "examples" / "thesis_examples.ipynb"


def test_the_example_notebook_runs(monkeypatch):
    monkeypatch.chdir(ROOT / "examples")
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    namespace = {"__name__": "__notebook__"}
    ran = 0
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "code":
            continue
        source = "".join(cell["source"])
        exec(compile(source, f"{NOTEBOOK.name} cell {i}", "exec"), namespace)
        ran += 1
    assert ran >= 8
    # What the notebook shows came out of the runs.
    assert namespace["runs"]["esc"].summary["failures"] == 0
    assert namespace["adaptive"].summary["horizon"]["mean"] < 25
    assert (namespace["sweep"]["status"] == "optimal").all()
    assert len(namespace["own"]) == 10
