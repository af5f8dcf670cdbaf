"""Which games a process marks interrupted when several share one database (``storage.instances``), on both
backends, with the clock handed in: no test waits for time to pass."""

from __future__ import annotations

import uuid
from datetime import datetime, timedelta

from sqlalchemy import select
from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.flappy import Physics
from demoshape.storage import data, instances
from demoshape.storage.models import GameRecord, GameStatus, ServerInstance, utcnow

STALE = 30.0
T0 = utcnow()


def at(seconds: float) -> datetime:
    return T0 + timedelta(seconds=seconds)


def new_game(sessions: sessionmaker[Session], instance: str | None, status: str = GameStatus.PLAYING) -> str:
    """A game row as the writer inserts it, played by ``instance``; ``status`` other than playing: it ended."""
    game_id = uuid.uuid4().hex
    with sessions.begin() as db:
        s = data.create_session(
            db, session_id=game_id, player_name="p", source="bot", token_hash=game_id * 2, client_address=None
        )
        data.write_batch(db, [data.NewGame(game_id, s.id, s.player_id, "bot", 1, Physics().to_dict(), instance)], [])
        if status != GameStatus.PLAYING:
            row = db.get(GameRecord, game_id)
            assert row is not None
            row.status = status
    return game_id


def statuses(sessions: sessionmaker[Session]) -> dict[str, tuple[str, str | None]]:
    with sessions() as db:
        return {
            g: (st, why) for g, st, why in db.execute(select(GameRecord.id, GameRecord.status, GameRecord.end_reason))
        }


def live(sessions: sessionmaker[Session], name: str, seconds: float, pid: int = 1) -> None:
    """``name`` registered (first call) or beating at ``T0 + seconds``."""
    with sessions.begin() as db:
        if db.get(ServerInstance, name) is None:
            instances.register(db, name, "host", pid, at(seconds), STALE)
        else:
            instances.beat(db, name, "host", pid, at(seconds))


def start(sessions: sessionmaker[Session], name: str, seconds: float) -> instances.Swept:
    with sessions.begin() as db:
        instances.register(db, name, "host", 99, at(seconds), STALE)
        return instances.sweep_at_start(db, name, at(seconds), STALE)


def test_a_start_marks_its_own_previous_run_and_the_dead_never_a_live_peer(sessions: sessionmaker[Session]) -> None:
    live(sessions, "a", 0)
    live(sessions, "b", 0)
    live(sessions, "dead", 0)
    mine, peer, dead, unknown = (new_game(sessions, n) for n in ("a", "b", "dead", "never-registered"))
    over = new_game(sessions, "dead", status=GameStatus.OVER)
    live(sessions, "b", 40)  # b beats on; "dead" last beat 40 s ago

    swept = start(sessions, "a", 40)  # a restarts (its previous run died)

    assert (swept.own, swept.dead, swept.legacy) == (1, 2, 0)
    got = statuses(sessions)
    interrupted = ("interrupted", "server_stopped")
    assert got[mine] == got[dead] == got[unknown] == interrupted
    assert got[peer] == ("playing", None)
    assert got[over] == ("over", None)  # an ended game is never touched


def test_games_without_an_instance_are_marked_only_when_no_other_instance_lives(
    sessions: sessionmaker[Session],
) -> None:
    old = new_game(sessions, None)  # stored before migration 0007
    live(sessions, "b", 0)
    assert start(sessions, "a", 10).legacy == 0  # b is alive: the game may be its
    assert statuses(sessions)[old] == ("playing", None)
    assert start(sessions, "a", 31).legacy == 1  # b went stale
    assert statuses(sessions)[old] == ("interrupted", "server_stopped")


def test_a_legacy_game_is_marked_by_the_first_process_on_the_database(sessions: sessionmaker[Session]) -> None:
    old = new_game(sessions, None)
    assert start(sessions, "a", 0) == instances.Swept(legacy=1)
    assert statuses(sessions)[old][0] == "interrupted"


def test_the_periodic_sweep_marks_a_peer_only_once_it_went_stale(sessions: sessionmaker[Session]) -> None:
    live(sessions, "a", 0)
    live(sessions, "b", 0)
    mine, theirs = new_game(sessions, "a"), new_game(sessions, "b")
    for t in (10, 20, 30):  # a beats; b last beat at 0, within the threshold until 30
        live(sessions, "a", t)
        with sessions.begin() as db:
            assert instances.sweep_dead(db, "a", at(t), STALE) == {}
    assert statuses(sessions)[theirs] == ("playing", None)

    live(sessions, "a", 31)
    with sessions.begin() as db:
        assert instances.sweep_dead(db, "a", at(31), STALE) == {"b": 1}
        assert instances.alive_instances(db, at(31), STALE) == {"a"}
        assert db.get(ServerInstance, "b") is None  # its row goes with its games
    got = statuses(sessions)
    assert got[theirs] == ("interrupted", "server_stopped") and got[mine] == ("playing", None)

    live(sessions, "b", 32)  # b was only slow: its next beat puts its row back
    with sessions.begin() as db:
        assert instances.alive_instances(db, at(32), STALE) == {"a", "b"}
        assert instances.sweep_dead(db, "a", at(32), STALE) == {}


def test_a_process_never_sweeps_itself_and_a_stop_marks_and_forgets(sessions: sessionmaker[Session]) -> None:
    live(sessions, "a", 0)
    mine = new_game(sessions, "a")
    with sessions.begin() as db:
        assert instances.sweep_dead(db, "a", at(100), STALE) == {}  # its own row is stale, but it is running
    assert statuses(sessions)[mine] == ("playing", None)
    with sessions.begin() as db:
        assert instances.forget(db, "a", at(100)) == 1
        assert db.get(ServerInstance, "a") is None
    assert statuses(sessions)[mine] == ("interrupted", "server_stopped")


def test_register_says_when_a_fresh_row_of_the_name_is_another_process(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        assert not instances.register(db, "a", "host", 1, at(0), STALE).previous_alive
        assert not instances.register(db, "a", "host", 1, at(1), STALE).previous_alive  # the same process
        assert instances.register(db, "a", "host", 2, at(2), STALE).previous_alive
        assert not instances.register(db, "a", "host", 3, at(40), STALE).previous_alive  # pid 2 went stale
        row = db.get(ServerInstance, "a")
        assert row is not None and row.pid == 3
