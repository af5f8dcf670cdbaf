"""The Python examples of docs/gymnasium-minari.md run as written (each in a fresh interpreter)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from demoshape.cli import main
from demoshape.core.demonstrator import play
from tests.support.recorded import record_game, sqlite_sessions

DOC = Path(__file__).resolve().parents[2] / "docs" / "gymnasium-minari.md"
BLOCKS = re.findall(r"```python\n(.*?)```", DOC.read_text(), re.S)


def _run(code: str, **env: str) -> str:
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env={**os.environ, **env}
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_the_tabular_agent_finds_the_bfs_optimum_of_cliff_walk() -> None:
    [block] = [b for b in BLOCKS if "tabular" in b or "q = np.zeros" in b]
    greedy, optimum = _run(block).split()
    assert greedy == optimum


def test_the_minari_example_loads_recovers_and_replays(tmp_path: Path) -> None:
    sessions = sqlite_sessions(str(tmp_path / "demoshape.sqlite3"))
    record_game(sessions, "game-ann", play(61, 62, max_ticks=3000), "ann", "human")
    root = tmp_path / "datasets"
    assert main(["export", "--format", "minari", "--out", str(root), "--data-dir", str(tmp_path)]) == 0
    [block] = [b for b in BLOCKS if "recover_environment" in b]
    printed = _run(block, MINARI_DATASETS_PATH=str(root)).split()
    assert printed[:2] == ["game-ann", "ann"]
