"""Export speed and size of each dataset format for N stored demonstrations (default 10,000).

Run: ``nice -n 10 .venv/bin/python scripts/bench_datasets.py [--episodes N] [--dir DIR]``. The demonstrator's
games are written into a SQLite file through the storage layer (as the live server writes them), then each
format exports every demonstration through ``demoshape export``'s code; JSON Lines is the reference the other
formats' times are given against (same run, same machine). Prints one JSON document.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import tempfile
import time
from pathlib import Path

from demoshape.cli.data_commands import FORMATS
from demoshape.core.demonstrator import play
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade


def fill(url: str, episodes: int) -> tuple[int, int]:
    """Demonstrator games until ``episodes`` stretches are stored; returns (games, episodes)."""
    engine = make_engine(url)
    upgrade(engine)
    sessions = make_sessionmaker(engine)
    stored = games = 0
    with sessions.begin() as db:
        players = [
            data.create_session(
                db,
                session_id=f"s{i}",
                player_name=f"player-{i}",
                source="human" if i % 2 else "bot",
                token_hash=hashlib.sha256(f"s{i}".encode()).hexdigest(),
                client_address="127.0.0.1",
            )
            for i in range(10)
        ]
        refs = [(p.id, p.player_id, p.source) for p in players]
    while stored < episodes:
        new, done = [], []
        for _ in range(50):
            game = play(10_000 + games, 20_000 + games, max_ticks=54_000)
            sid, pid, source = refs[games % len(refs)]
            gid = f"bench-{games}"
            new.append(data.NewGame(gid, sid, pid, source, game.seed, game.physics.to_dict()))
            for i, e in enumerate(game.episodes):
                last = i == len(game.episodes) - 1
                done.append(
                    data.FinishedEpisode(
                        gid,
                        e,
                        [t for t in game.flap_ticks if t < e.t[-1]],
                        e.t[-1],
                        status="over" if last else None,
                        end_reason="crashed" if last else None,
                    )
                )
            games += 1
            stored += len(game.episodes)
        with sessions.begin() as db:
            data.write_batch(db, new, [])
            data.write_batch(db, [], done)
    engine.dispose()
    return games, stored


def size(path: Path) -> int:
    return path.stat().st_size if path.is_file() else sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=10_000)
    parser.add_argument("--dir", type=Path, default=None)
    args = parser.parse_args()
    work = args.dir or Path(tempfile.mkdtemp(prefix="demoshape-bench-"))
    url = f"sqlite:///{work / 'bench.sqlite3'}"
    start = time.perf_counter()
    games, episodes = fill(url, args.episodes)
    out: dict[str, object] = {"games": games, "episodes": episodes, "fill_s": round(time.perf_counter() - start, 1)}
    engine = make_engine(url)
    sessions = make_sessionmaker(engine)
    ns = argparse.Namespace(dataset_id="demoshape/FlappyBeacon/bench-v0", description=None)
    results: dict[str, dict[str, float]] = {}
    for name, fmt in FORMATS.items():
        target = work / f"export-{name}"
        start = time.perf_counter()
        with sessions.begin() as db:
            fmt.export(db, data.DemoFilter(), target, ns)
        seconds = time.perf_counter() - start
        results[name] = {
            "seconds": round(seconds, 2),
            "episodes_per_s": round(episodes / seconds, 1),
            "mb": round(size(target) / 1e6, 2),
        }
    for r in results.values():
        r["time_vs_jsonl"] = round(r["seconds"] / results["jsonl"]["seconds"], 2)
    out["formats"] = results
    out["sqlite_mb"] = round(size(work / "bench.sqlite3") / 1e6, 2)
    engine.dispose()
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
