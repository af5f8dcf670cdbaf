"""Parquet export at scale: a synthetic SQLite database of N episodes, then ``demoshape export --format parquet``.

Usage: .venv/bin/python scripts/parquet_bench.py --episodes 10000 100000 [--dir out/parquet-bench]

The database holds copies of real demonstrator games (each copy its own game id, the same seed and inputs, so
every game still replays), bulk-inserted through the storage layer's tables. Each export runs in its own process
(its peak RSS is that process's); the reference is the same process reading the same batches without writing, so
the ratio is the writer's cost. Prints episodes/s, peak RSS and output sizes.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from sqlalchemy import insert

from demoshape.core.demonstrator import play
from demoshape.core.flappy import TRAJECTORY_FIELDS
from demoshape.storage.data import pack
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import EpisodeRecord, GameRecord, Player

TEMPLATES = 200
"""Distinct demonstrator games; the database repeats them under new game ids."""

READ_ONLY = """
import sys, time
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker
engine = make_engine(sys.argv[1]); start = time.perf_counter(); n = 0
with make_sessionmaker(engine).begin() as db:
    for batch in data.iter_episode_batches(db, data.DemoFilter(), 500):
        n += len(batch)
print(n, time.perf_counter() - start)
"""


def build(path: Path, episodes: int) -> int:
    """A database of at least ``episodes`` episodes; returns how many it holds."""
    engine = make_engine(f"sqlite:///{path}")
    upgrade(engine)
    games = [play(1000 + k, 5000 + k, max_ticks=2000) for k in range(TEMPLATES)]
    packed = [
        [(e, {name: pack(name, getattr(e, name)) for name in TRAJECTORY_FIELDS}) for e in g.episodes] for g in games
    ]
    with make_sessionmaker(engine).begin() as db:
        db.execute(insert(Player), [{"id": 1, "name": "bench"}])
        stored, copy = 0, 0
        while stored < episodes:
            game_rows, episode_rows = [], []
            for k, g in enumerate(games):
                if stored >= episodes:
                    break
                gid = f"g{copy:05d}-{k:03d}"
                game_rows.append(
                    {
                        "id": gid,
                        "player_id": 1,
                        "source": "bot",
                        "seed": g.seed,
                        "physics": g.physics.to_dict(),
                        "flap_ticks": list(g.flap_ticks),
                        "n_ticks": int(g.state.t),
                        "status": "over",
                        "end_reason": "crashed",
                    }
                )
                for e, arrays in packed[k][: episodes - stored]:
                    episode_rows.append(
                        {
                            "game_id": gid,
                            "index": e.index,
                            "success": e.success,
                            "complete": e.complete,
                            "length": len(e.t),
                            "start_tick": int(e.t[0]),
                            "window_middle": float(e.y[0] - e.dy[0]),
                            **arrays,
                        }
                    )
                    stored += 1
            db.execute(insert(GameRecord), game_rows)
            for i in range(0, len(episode_rows), 5000):
                db.execute(insert(EpisodeRecord), episode_rows[i : i + 5000])
            copy += 1
    engine.dispose()
    return stored


PEAK = """
import resource, subprocess, sys
out = subprocess.run(sys.argv[1:], check=True, capture_output=True, text=True).stdout
sys.stdout.write(out)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
"""
"""Runs a command in a fresh parent, so that its children's peak RSS is that command's alone."""


def child_run(cmd: list[str]) -> tuple[str, float, int]:
    """stdout, wall seconds and peak RSS (KiB) of a command."""
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", PEAK, *cmd], check=True, capture_output=True, text=True).stdout
    seconds = time.perf_counter() - start
    text, _, peak = out.rstrip("\n").rpartition("\n")
    return text, seconds, int(peak)


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--episodes", type=int, nargs="+", default=[10_000, 100_000])
    p.add_argument("--dir", type=Path, default=Path("out/parquet-bench"))
    args = p.parse_args()
    args.dir.mkdir(parents=True, exist_ok=True)
    results = []
    for n in sorted(args.episodes):
        db = args.dir / f"db-{n}.sqlite3"
        if not db.exists():
            start = time.perf_counter()
            build(db, n)
            print(f"built {db} ({n} episodes) in {time.perf_counter() - start:.1f} s", flush=True)
        url = f"sqlite:///{db}"
        out, _, read_rss = child_run([sys.executable, "-c", READ_ONLY, url])
        out_dir = args.dir / f"parquet-{n}"
        shutil.rmtree(out_dir, ignore_errors=True)
        exe = str(Path(sys.executable).with_name("demoshape"))
        line, write_s, rss = child_run([exe, "export", "--format", "parquet", "--out", str(out_dir), "--database", url])
        info = json.loads((out_dir / "meta" / "info.json").read_text())
        size = sum(f.stat().st_size for f in out_dir.rglob("*") if f.is_file())
        row = {
            "episodes": info["total_episodes"],
            "rows": info["total_frames"],
            "db_MB": round(os.path.getsize(db) / 1e6, 1),
            "parquet_MB": round(size / 1e6, 2),
            "export_s": round(write_s, 2),
            "episodes_per_s": round(n / write_s),
            "read_only_s": round(float(out.split()[1]), 2),
            "export_over_read": round(write_s / float(out.split()[1]), 2),
            "peak_rss_MB": round(rss / 1024, 1),
            "read_only_peak_rss_MB": round(read_rss / 1024, 1),
            "cli_line": line.strip(),
        }
        results.append(row)
        print(json.dumps(row), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
