"""``demoshape sweep``: the files it writes, resuming from its folder, and bad input (exit 2 naming the field)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from demoshape import cli
from demoshape.cli.sweep_commands import parse_grid
from demoshape.core.sweep import SweepError, document_key

BASE = ["--maze", "cliff-walk", "--conditions", "none,reward-only", "--runs", "2", "--episodes", "3", "--quiet"]


def test_sweep_writes_every_cell_and_resumes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "s"
    assert cli.main(["sweep", *BASE, "--grid", "alpha=0.1,0.3", "--grid", "epsilon=0.05,0.2", "--out", str(out)]) == 0
    first = capsys.readouterr()
    doc = json.loads((out / "sweep.json").read_text())
    assert (doc["done"], doc["total"]) == (4, 4)
    assert doc["factors"] == {"alpha": [0.1, 0.3], "epsilon": [0.05, 0.2]}
    assert doc["base"]["learning"]["runs"] == 2
    for cell in doc["cells"]:
        results = json.loads((out / cell["results"]).read_text())
        assert document_key(results["config"]) == cell["key"]
        assert results["config"]["learning"]["alpha"] == cell["settings"]["alpha"]
        assert cell["summary"]["conditions"][0]["auc"] == results["scorecard"]["conditions"][0]["auc"]
    assert "0 already finished" in first.err
    assert "alpha  epsilon  condition" in first.out and first.out.count("reward-only") >= 4
    before = {c["key"]: (out / c["results"]).stat().st_mtime_ns for c in doc["cells"]}

    # one more alpha: the four cells are kept, two run
    assert (
        cli.main(["sweep", *BASE, "--grid", "alpha=0.1,0.3,0.5", "--grid", "epsilon=0.05,0.2", "--out", str(out)]) == 0
    )
    assert "6 cells, 4 already finished" in capsys.readouterr().err
    again = json.loads((out / "sweep.json").read_text())
    assert (again["done"], again["total"]) == (6, 6)
    assert {k: (out / "cells" / k / "results.json").stat().st_mtime_ns for k in before} == before
    old = {c["key"]: c["summary"] for c in doc["cells"]}
    assert all(c["summary"] == old[c["key"]] for c in again["cells"] if c["key"] in old)


def test_a_cut_off_cell_file_is_run_again(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "s"
    argv = ["sweep", *BASE, "--grid", "seed=1,2", "--out", str(out)]
    assert cli.main(argv) == 0
    doc = json.loads((out / "sweep.json").read_text())
    broken = out / doc["cells"][1]["results"]
    text = broken.read_text()
    broken.write_text(text[: len(text) // 2])  # a crash while writing
    capsys.readouterr()
    assert cli.main(argv) == 0
    assert "2 cells, 1 already finished" in capsys.readouterr().err
    rerun, first = json.loads(broken.read_text()), json.loads(text)
    assert rerun["scorecard"] == first["scorecard"]
    assert [c["per_run"] for c in rerun["conditions"]] == [c["per_run"] for c in first["conditions"]]


@pytest.mark.parametrize(
    ("grid", "field"),
    [
        (["alfa=0.1"], "alfa"),
        (["alpha=0"], "alpha"),
        (["alpha=x"], "alpha"),
        (["alpha"], "alpha"),
        (["maze=no-such-maze"], "maze"),
        (["baseline=init"], "baseline"),
        ([], "grid"),
    ],
)
def test_bad_input_exits_2_naming_the_field(
    grid: list[str], field: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["sweep", *BASE, *[x for g in grid for x in ("--grid", g)], "--out", str(tmp_path / "o")]
    assert cli.main(argv) == 2
    assert capsys.readouterr().err.startswith(f"demoshape: {field}")
    assert not (tmp_path / "o").exists()  # nothing was written


def test_parse_grid_types_values_as_their_setting() -> None:
    assert parse_grid(["demos=5+20,100", "radius=2,5", "l-model=ridge", "runs=3"]) == {
        "demos": [[5, 20], [100]],
        "radius": [2.0, 5.0],
        "l_model": ["ridge"],
        "runs": [3],
    }
    with pytest.raises(SweepError, match=r"^alpha: given twice"):
        parse_grid(["alpha=0.1", "alpha=0.2"])


def test_an_explicit_list_of_cells_from_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cells = tmp_path / "cells.json"
    cells.write_text(json.dumps([{"alpha": 0.2}, {"radius": 5, "demos": [3]}]))
    out = tmp_path / "s"
    assert cli.main(["sweep", *BASE, "--cells-file", str(cells), "--out", str(out)]) == 0
    doc = json.loads((out / "sweep.json").read_text())
    assert [c["settings"] for c in doc["cells"]] == [{"alpha": 0.2}, {"radius": 5.0, "demos": [3]}]
    assert doc["done"] == 2
    cells.write_text("{")
    capsys.readouterr()
    assert cli.main(["sweep", *BASE, "--cells-file", str(cells), "--out", str(out)]) == 2
    assert capsys.readouterr().err.startswith("demoshape: cells:")
    both = ["sweep", *BASE, "--cells-file", str(cells), "--grid", "seed=1", "--out", str(out)]
    assert cli.main(both) == 2
    assert capsys.readouterr().err.startswith("demoshape: grid:")


@pytest.mark.parametrize("cells", ["0", "9"])
def test_the_sweep_bench_refuses_a_cell_count_it_has_no_values_for(
    cells: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(["bench", "sweep", "--cells", cells]) == 2
    assert f"--cells: 1 to 8, got {cells}" in capsys.readouterr().err
