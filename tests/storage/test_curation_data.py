"""Curation and withdrawal data functions on both backends: effective labels in the filters, the audit log, and a
withdrawal's deletions, marks and idempotency."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from sqlalchemy import func, select
from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import from_game
from demoshape.storage import data, jobs, labels, withdrawal
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import GAME_LABEL, AuditEntry, EpisodeRecord, Label, Player, PlaySession

ANN = from_game(play(11, 12, max_ticks=1500), "game-ann", "ann", "human")
BOB = from_game(play(15, 16, max_ticks=1500), "game-bob", "bob", "human")


@pytest.fixture
def sessions(database_url: str) -> Iterator[sessionmaker[Session]]:
    engine = make_engine(database_url)
    upgrade(engine)
    maker = make_sessionmaker(engine)
    with maker.begin() as db:
        data.import_demonstrations(db, ANN + BOB)
    yield maker
    engine.dispose()


def _ids(db: Session, **f: object) -> list[str]:
    return data.episode_ids_matching(db, data.DemoFilter(**f))  # type: ignore[arg-type]  # the test's filters


def test_effective_labels_filter_and_audit(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        labels.set_label(db, "game-ann", GAME_LABEL, excluded=True, quality="poor", reason="game", actor="researcher")
        labels.set_label(db, "game-ann", 0, excluded=False, quality=None, reason="keep", actor="researcher:x")
        labels.set_label(db, "game-bob", 1, excluded=None, quality="good", reason="nice", actor="researcher")
    with sessions.begin() as db:
        every = _ids(db, include_excluded=True)
        assert len(every) == len(ANN) + len(BOB)
        assert _ids(db) == ["game-ann:0"] + [d.episode_id for d in BOB]
        assert _ids(db, excluded=True) == [d.episode_id for d in ANN[1:]]
        assert _ids(db, quality="good") == ["game-bob:1"]
        assert _ids(db, quality="poor") == ["game-ann:0"]  # the game's quality, its own exclusion
        assert len(_ids(db, quality="none")) == len(BOB) - 1
        found = labels.effective(db, [("game-ann", 0), ("game-ann", 1), ("game-bob", 1), ("game-bob", 2)])
        assert found[("game-ann", 0)] == labels.Effective(False, "poor", "keep", "episode")
        assert found[("game-ann", 1)] == labels.Effective(True, "poor", "game", "game")
        assert found[("game-bob", 1)] == labels.Effective(False, "good", "nice", "episode")
        assert ("game-bob", 2) not in found
        assert labels.excluded_count(db) == len(ANN) - 1
        assert labels.usable_ids(db, ["game-ann:1", "game-bob:0", "game-ann:0", "nope:1"]) == [
            "game-bob:0",
            "game-ann:0",
        ]
        total, entries = labels.list_audit(db)
        assert total == 3 and entries[0].id == labels.latest_audit_id(db)
        assert [e.actor for e in entries] == ["researcher", "researcher:x", "researcher"]
        state = labels.selection_state(db, ["game-bob:0"])
        assert state == {
            "audit_id": entries[0].id,
            "excluded_episodes": len(ANN) - 1,
            "episodes": 1,
            "episode_ids_sha256": labels.ids_digest(["game-bob:0"]),
        }


def test_a_withdrawal_deletes_marks_and_is_idempotent(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        data.create_session(
            db, session_id="s-ann", player_name="ann", source="human", token_hash="a" * 64, client_address=None
        )
        labels.set_label(db, "game-ann", 2, excluded=True, quality=None, reason="ann sneezed", actor="researcher")
        both = jobs.create_analysis(db, name="both", params={"episode_ids": _ids(db)}, job_id=None)
        bob = jobs.create_analysis(db, name="bob", params={"episode_ids": _ids(db, player="bob")}, job_id=None)
        run = jobs.create_run(db, name="r", params={"episode_ids": ["game-ann:0"]}, analysis_id=both.id, job_id=None)
        bot = jobs.create_run(db, name="bot", params={"episode_ids": None}, analysis_id=None, job_id=None)
        ids = (both.id, bob.id, run.id, bot.id)
    with sessions.begin() as db:
        players = withdrawal.players_named(db, "player", "ann")
        assert len(players) == 2
        row = withdrawal.withdraw(db, "player", players, "researcher")
        assert row.report["episodes"] == len(ANN) and row.report["sessions"] == 1 and row.report["games"] == 1
        assert row.report["audit_entries_redacted"] == 1
    with sessions.begin() as db:
        assert _ids(db, include_excluded=True) == [d.episode_id for d in BOB]
        assert db.scalar(select(func.count(Label.id))) == 0
        assert db.scalar(select(func.count(PlaySession.id))) == 0
        assert set(db.scalars(select(Player.name))) == {"bob", withdrawal.WITHDRAWN_NAME}
        assert db.scalar(select(func.count(EpisodeRecord.id))) == len(BOB)
        texts = [str((e.target, e.before, e.after)) for e in db.scalars(select(AuditEntry))]
        assert not any("ann" in t for t in texts)
        marks = {**withdrawal.marks_of(db, "analysis", ids), **withdrawal.marks_of(db, "run", ids)}
        assert set(marks) == {ids[0], ids[2]}
        assert marks[ids[0]]["episodes"] == len(ANN) - 1  # the one excluded was not used
        assert marks[ids[2]]["episodes"] == 1
        again = withdrawal.withdraw(db, "player", withdrawal.players_named(db, "player", "ann"), "researcher")
        assert again.report["players"] == again.report["episodes"] == again.report["games"] == 0
        assert withdrawal.marks_made(db, again.id) == []
        assert withdrawal.list_withdrawals(db)[0] == 2
