"""The analysis notebooks run top to bottom from a folder outside the checkout (nbclient, real SUMO).

Each notebook is copied to a temporary folder and executed there, its parameters injected after the cell
tagged ``parameters`` (as papermill does); the test reads back what the notebook really produced: the
figures and batch results in its output folder, and its printed lines.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import nbformat
import pandas as pd
import pytest
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "analysis" / "notebooks").glob("*.ipynb"))


def test_notebooks_are_kept_without_outputs() -> None:
    assert len(NOTEBOOKS) == 3
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type == "code":
                assert not cell.get("outputs"), f"{path.name}: commit notebooks without outputs"
        tagged = [c for c in nb.cells if "parameters" in c.get("metadata", {}).get("tags", [])]
        assert len(tagged) == 1, f"{path.name}: one cell tagged 'parameters'"


def _execute(path: Path, folder: Path, params: dict[str, object]) -> tuple[nbformat.NotebookNode, str]:
    """Run a copy of the notebook in ``folder`` with ``params`` injected; (executed notebook, its stdout)."""
    copy = folder / path.name
    shutil.copy(path, copy)
    nb = nbformat.read(copy, as_version=4)
    k = next(i for i, c in enumerate(nb.cells) if "parameters" in c.get("metadata", {}).get("tags", []))
    src = "\n".join(f"{name} = {json.dumps(value)}" for name, value in params.items())
    nb.cells.insert(k + 1, nbformat.v4.new_code_cell(src, metadata={"tags": ["injected-parameters"]}))
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(folder)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    errors = [o for o in outputs if o.get("output_type") == "error"]
    assert not errors, errors[0].get("evalue") if errors else ""
    text = "".join(o.get("text", "") for o in outputs if o.get("output_type") == "stream")
    return nb, text


def _images(nb: nbformat.NotebookNode) -> int:
    return sum("image/png" in o.get("data", {}) for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_executes_outside_the_checkout(path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    for var in ("COSIM_RESULTS", "COSIM_NOTEBOOK_OUT", "COSIM_TRAIN_LOG", "COSIM_ROOT"):
        monkeypatch.delenv(var, raising=False)
    folder = tmp_path / "elsewhere"
    folder.mkdir()
    assert ROOT not in folder.resolve().parents
    monkeypatch.chdir(folder)
    out = folder / "out"
    if path.stem.startswith("01"):
        nb, text = _execute(path, folder, {})
        assert "ddpg_oval_log.parquet:" in text and " episodes" in text
        assert _images(nb) >= 1
        return
    nb, text = _execute(path, folder, {"OUT": str(out)})
    assert f"figures and runs in {out}" in text
    assert _images(nb) >= 1
    batch = out / ("paper_scenes" if path.stem.startswith("02") else "controllers")
    summary = pd.read_parquet(batch / "summary.parquet")
    # every run finished ("lost" is an outcome: apf_tracking leaves the road in scenes b and c)
    assert len(summary) >= 4 and summary["status"].isin(["ok", "lost"]).all(), summary["status"].value_counts()
    assert (summary["status"] == "ok").sum() >= len(summary) // 2
    assert list(out.glob("*.png")), "no figure written to OUT"
