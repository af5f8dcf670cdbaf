"""An app made in this process (no ``serve``, so no instance name set) records its games under ``<host>:<pid>``,
keeps its liveness row fresh while it runs, and removes it when it stops (``docs/operations.md``)."""

from __future__ import annotations

import os
import socket
import time
from pathlib import Path
from typing import TypeVar

import pytest
from pydantic import ValidationError
from sqlalchemy.orm import Session

from demoshape import protocol
from demoshape.server.instances import instance_name
from demoshape.server.settings import Settings
from demoshape.storage.db import make_engine
from demoshape.storage.models import GameRecord, ServerInstance
from tests.api.conftest import new_session, open_client, play_path

M = TypeVar("M", GameRecord, ServerInstance)


def _read(data_dir: Path, model: type[M], key: str) -> M | None:
    engine = make_engine(f"sqlite:///{data_dir / 'demoshape.sqlite3'}")
    try:
        with Session(engine, expire_on_commit=False) as db:
            return db.get(model, key)
    finally:
        engine.dispose()


def test_an_in_process_app_plays_as_host_pid_beats_and_forgets_itself(tmp_path: Path) -> None:
    name = f"{socket.gethostname()}:{os.getpid()}"
    with open_client(tmp_path, instance_heartbeat_seconds=0.1, instance_stale_seconds=0.5) as client:
        session = new_session(client)
        with client.websocket_connect(play_path(session)) as ws:
            assert ws.receive_json()["type"] == "hello"
            ws.send_text(protocol.START)
            while (msg := ws.receive_json())["type"] != "game":
                pass
            ws.send_text(protocol.PAUSE)
            deadline = time.monotonic() + 30
            while (game := _read(tmp_path, GameRecord, msg["game_id"])) is None:
                assert time.monotonic() < deadline
                time.sleep(0.05)
            assert isinstance(game, GameRecord) and (game.server_instance, game.status) == (name, "playing")
            first = _read(tmp_path, ServerInstance, name)
            assert isinstance(first, ServerInstance) and first.pid == os.getpid()
            while (row := _read(tmp_path, ServerInstance, name)) is not None and row.last_seen == first.last_seen:
                assert time.monotonic() < deadline  # the heartbeat thread refreshes it
                time.sleep(0.05)
            time.sleep(1.0)  # past the stale threshold: a process never takes itself for dead
            game = _read(tmp_path, GameRecord, msg["game_id"])
            assert isinstance(game, GameRecord) and game.status == "playing"
    assert _read(tmp_path, ServerInstance, name) is None
    game = _read(tmp_path, GameRecord, msg["game_id"])
    assert isinstance(game, GameRecord) and (game.status, game.end_reason) == ("ended", "disconnected")  # socket first


def test_instance_names_fit_the_column_and_stay_distinct() -> None:
    assert instance_name(Settings(instance="app1")) == "app1"
    long = [instance_name(Settings.model_construct(instance="h" * 80 + f":{port}")) for port in (8001, 8002)]
    assert [len(n) for n in long] == [64, 64] and long[0] != long[1]


def test_a_stale_threshold_under_three_heartbeats_is_refused() -> None:
    with pytest.raises(ValidationError, match="at least 3 x"):
        Settings(instance_heartbeat_seconds=2, instance_stale_seconds=5)
