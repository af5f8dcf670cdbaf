"""Demonstrations over REST in this process: import, list, detail, export (JSON Lines and .npz), delete, games."""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import Demonstration, dumps, from_game, loads
from tests.api.conftest import AUTH, TestClient, error, open_client

GAMES = {"game-ann": play(11, 12, max_ticks=3000), "game-bob": play(15, 16, max_ticks=3000)}
ANN = from_game(GAMES["game-ann"], "game-ann", "ann", "human")
BOB = from_game(GAMES["game-bob"], "game-bob", "bob", "bot")


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    """An app holding the two imported demonstrator games of ann and bob."""
    with open_client(tmp_path_factory.mktemp("demos")) as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN + BOB), headers=AUTH)
        assert (r.status_code, r.json()) == (201, {"imported": len(ANN) + len(BOB), "games": 2})
        yield c


def _summary(d: Demonstration) -> dict[str, Any]:
    """A list item without ``created_at`` (the import's time)."""
    return {
        "episode_id": d.episode_id,
        "game_id": d.game_id,
        "episode_index": d.episode_index,
        "player": d.player,
        "source": d.source,
        "success": d.success,
        "complete": d.complete,
        "length": d.length,
        "start_tick": int(d.arrays["t"][0]),
        "window_middle": float(d.arrays["y"][0] - d.arrays["dy"][0]),  # what an import can know of it
        "label": {"excluded": False, "quality": None, "reason": "", "source": None},  # none yet
    }


def _items(body: dict[str, Any]) -> list[dict[str, Any]]:
    for item in body["items"]:
        assert isinstance(item.pop("created_at"), str)
    return body["items"]


def test_the_list_filters_and_pages_in_import_order(client: TestClient) -> None:
    every = client.get("/api/demonstrations", params={"limit": 500}, headers=AUTH).json()
    assert (every["total"], every["limit"], every["offset"]) == (len(ANN) + len(BOB), 500, 0)
    assert _items(every) == [_summary(d) for d in ANN + BOB]
    page = client.get("/api/demonstrations", params={"limit": 2, "offset": 1}, headers=AUTH).json()
    assert (page["total"], page["limit"], page["offset"]) == (len(ANN) + len(BOB), 2, 1)
    assert _items(page) == [_summary(d) for d in (ANN + BOB)[1:3]]
    bots = client.get(
        "/api/demonstrations", params={"source": "bot", "success": "true", "limit": 500}, headers=AUTH
    ).json()
    assert _items(bots) == [_summary(d) for d in BOB if d.success]
    ann = client.get(
        "/api/demonstrations", params={"player": "ann", "min_length": 81, "limit": 500}, headers=AUTH
    ).json()
    assert _items(ann) == [_summary(d) for d in ANN if d.length >= 81]
    one = client.get("/api/demonstrations", params={"game_id": "game-bob"}, headers=AUTH).json()
    assert one["total"] == len(BOB)
    future = client.get("/api/demonstrations", params={"since": "2999-01-01T00:00:00"}, headers=AUTH).json()
    assert future == {"total": 0, "limit": 50, "offset": 0, "items": []}


def test_one_demonstration_comes_with_its_trajectory(client: TestClient) -> None:
    d = ANN[1]
    body = client.get(f"/api/demonstrations/{d.episode_id}", headers=AUTH).json()
    assert isinstance(body.pop("created_at"), str)
    assert body == {
        **_summary(d),
        "seed": d.seed,
        "physics": d.physics.to_dict(),
        "trajectory": {name: values.tolist() for name, values in d.arrays.items()},
    }


def test_a_game_has_its_seed_and_input_log(client: TestClient) -> None:
    game = GAMES["game-ann"]
    body = client.get("/api/games/game-ann", headers=AUTH).json()
    assert {k: body[k] for k in ("game_id", "source", "seed", "flap_ticks", "episodes")} == {
        "game_id": "game-ann",
        "source": "human",
        "seed": 11,
        "flap_ticks": game.flap_ticks,
        "episodes": len(game.episodes),
    }


def test_the_jsonl_export_is_the_imported_file(client: TestClient) -> None:
    r = client.get("/api/demonstrations/export.jsonl", params={"player": "ann"}, headers=AUTH)
    assert r.headers["content-type"] == "application/x-ndjson"
    assert r.headers["content-disposition"] == 'attachment; filename="demonstrations.jsonl"'
    assert r.text == dumps(ANN)
    assert dumps(loads(client.get("/api/demonstrations/export.jsonl", headers=AUTH).text)) == dumps(ANN + BOB)


def test_the_npz_export_holds_the_same_arrays(client: TestClient) -> None:
    r = client.get("/api/demonstrations/export.npz", params={"source": "bot"}, headers=AUTH)
    assert r.headers["content-type"] == "application/octet-stream"
    npz = np.load(io.BytesIO(r.content))
    assert list(npz["episode_id"]) == [d.episode_id for d in BOB]
    assert list(npz["offsets"]) == [0, *np.cumsum([d.length for d in BOB]).tolist()]
    off = npz["offsets"]
    for i, d in enumerate(BOB):
        for name in ("t", "x", "y", "v", "flap", "dx", "dy"):
            assert np.array_equal(npz[name][off[i] : off[i + 1]], d.arrays[name]), name
    assert list(npz["success"]) == [d.success for d in BOB] and set(npz["player"]) == {"bob"}


def test_a_bad_import_names_its_line_and_stores_nothing(client: TestClient) -> None:
    lines = dumps(from_game(play(21, 22, max_ticks=3000), "game-new", "carl", "human")).splitlines()
    bad = json.loads(lines[1])
    bad["flap"][3] = 2
    before = client.get("/api/stats").json()
    r = client.post("/api/demonstrations/import", content="\n".join([lines[0], json.dumps(bad)]), headers=AUTH)
    assert r.status_code == 422
    assert (r.json()["error"]["code"], r.json()["error"]["line"], r.json()["error"]["field"]) == (
        "invalid_demonstrations",
        2,
        "flap",
    )
    r = client.post("/api/demonstrations/import", content="", headers=AUTH)
    assert (r.status_code, r.json()) == (
        422,
        error("invalid_demonstrations", "the file holds no demonstrations", line=None, field=None),
    )
    r = client.post("/api/demonstrations/import", content=lines[0].replace("game-new", "game-ann"), headers=AUTH)
    assert (r.status_code, r.json()) == (
        409,
        error("conflict", "games already stored: ['game-ann']", game_ids=["game-ann"]),
    )
    assert client.get("/api/stats").json() == before
    assert client.get("/api/games/game-new", headers=AUTH).status_code == 404


def test_an_import_over_the_limit_is_413(tmp_path: Path) -> None:
    with open_client(tmp_path, max_import_bytes=1024) as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN[:1]), headers=AUTH)
        assert (r.status_code, r.json()) == (413, error("too_large", "imports are at most 1024 bytes"))


def test_delete_removes_one_episode(client: TestClient) -> None:
    target = BOB[-1].episode_id
    r = client.delete(f"/api/demonstrations/{target}", headers=AUTH)
    assert (r.status_code, r.json()) == (200, {"deleted": target})
    r = client.get(f"/api/demonstrations/{target}", headers=AUTH)
    assert (r.status_code, r.json()) == (404, error("not_found", f"no demonstration {target!r}"))
    r = client.delete(f"/api/demonstrations/{target}", headers=AUTH)
    assert (r.status_code, r.json()) == (404, error("not_found", f"no demonstration {target!r}"))
