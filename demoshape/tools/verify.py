"""``demoshape verify``: replay every stored game from (seed, physics, inputs) and compare bit for bit."""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np
from sqlalchemy.orm import Session

from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics, replay
from demoshape.server.settings import Settings
from demoshape.storage import data
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import GameRecord, GameStatus


@dataclass(frozen=True)
class GameCheck:
    game_id: str
    ok: bool
    episodes: int
    problem: str | None = None
    skipped: bool = False


def check_game(g: GameRecord) -> GameCheck:
    """Whether the stored episodes of ``g`` are exactly those of its replay (bar the one in flight)."""
    stored = list(g.episodes)
    if g.status == GameStatus.IMPORTED:
        indices = [e.index for e in stored]
        if indices != list(range(len(indices))):
            return GameCheck(g.id, True, len(stored), "partial import: not replayable", skipped=True)
    try:
        game = replay(g.seed, Physics.from_dict(g.physics), list(g.flap_ticks), n_ticks=g.n_ticks)
    except (ValueError, TypeError) as exc:
        return GameCheck(g.id, False, len(stored), f"cannot replay: {exc}")
    replayed = {e.index: e for e in game.episodes}
    for e in stored:
        r = replayed.get(e.index)
        if r is None:
            return GameCheck(g.id, False, len(stored), f"episode {e.index} is not in the replay")
        if (r.success, r.complete) != (e.success, e.complete):
            return GameCheck(g.id, False, len(stored), f"episode {e.index}: success/complete differ")
        for name in TRAJECTORY_FIELDS:
            mine = data.unpack(name, getattr(e, name))
            theirs = np.asarray(getattr(r, name), dtype=mine.dtype)
            if mine.shape != theirs.shape or not np.array_equal(mine, theirs):
                return GameCheck(g.id, False, len(stored), f"episode {e.index}: {name} differs from the replay")
    missing = [i for i, r in replayed.items() if i not in {e.index for e in stored} and r.complete]
    if missing and g.status != GameStatus.IMPORTED:
        return GameCheck(g.id, False, len(stored), f"complete episodes missing from the database: {missing}")
    return GameCheck(g.id, True, len(stored))


def verify_database(db: Session) -> list[GameCheck]:
    return [check_game(g) for g in data.iter_games(db)]


def run_verify(settings: Settings, as_json: bool = False) -> int:
    engine = make_engine(settings.resolved_database_url())
    upgrade(engine)
    with make_sessionmaker(engine).begin() as db:
        checks = verify_database(db)
    engine.dispose()
    bad = [c for c in checks if not c.ok]
    episodes = sum(c.episodes for c in checks)
    if as_json:
        print(
            json.dumps(
                {
                    "games": len(checks),
                    "episodes": episodes,
                    "failed": [c.__dict__ for c in bad],
                    "skipped": sum(c.skipped for c in checks),
                }
            )
        )
    else:
        for c in bad:
            print(f"FAILED {c.game_id}: {c.problem}")
        print(
            f"verified {len(checks)} games ({episodes} episodes): "
            + ("all replay bit-exactly" if not bad else f"{len(bad)} do not replay")
        )
    return 1 if bad else 0
