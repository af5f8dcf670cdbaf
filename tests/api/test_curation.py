"""Curation and withdrawal in this process, on a real SQLite file: labels and their audit entries, exclusion in the
filters and in new analyses (which record the labels state), and a withdrawal's deletions, marks and idempotency."""

from __future__ import annotations

import typing
from collections.abc import Iterator
from typing import Any

import pytest
from starlette.websockets import WebSocketDisconnect

from demoshape.core.demonstrator import play
from demoshape.core.demos_format import dumps, from_game
from demoshape.server.api.routes.demonstration_models import Quality
from demoshape.storage.labels import ids_digest
from demoshape.storage.models import QUALITIES
from tests.api.conftest import AUTH, TestClient, error, new_session, open_client

ANN = from_game(play(11, 12, max_ticks=3000), "game-ann", "ann", "human")
BOB = from_game(play(15, 16, max_ticks=3000), "game-bob", "bob", "bot")
CAT = from_game(play(17, 18, max_ticks=3000), "game-cat", "cat", "human")
RUN = {"maze": "cliff-walk", "conditions": ["none", "init"], "demos": [1], "radii": [2], "runs": 2, "episodes": 5}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with open_client(tmp_path_factory.mktemp("curation")) as c:
        r = c.post("/api/demonstrations/import", content=dumps(ANN + BOB + CAT), headers=AUTH)
        assert r.status_code == 201, r.text
        yield c


def _ids(client: TestClient, **params: Any) -> list[str]:
    body = client.get("/api/demonstrations", params={"limit": 500, **params}, headers=AUTH).json()
    return [i["episode_id"] for i in body["items"]]


def _label(client: TestClient, path: str, body: dict[str, Any], **headers: str) -> Any:
    return client.put(path, json=body, headers={**AUTH, **headers})


def test_the_quality_vocabulary_is_one() -> None:
    assert typing.get_args(Quality) == QUALITIES


def test_a_label_is_audited_with_before_and_after(client: TestClient) -> None:
    target = BOB[0].episode_id
    r = _label(client, f"/api/episodes/{target}/label", {"excluded": True, "reason": "bot warm-up"})
    assert r.status_code == 200, r.text
    first = r.json()
    assert {k: first[k] for k in ("target", "game_id", "episode_id", "excluded", "quality", "reason")} == {
        "target": "episode",
        "game_id": "game-bob",
        "episode_id": target,
        "excluded": True,
        "quality": None,
        "reason": "bot warm-up",
    }
    r = _label(
        client,
        f"/api/episodes/{target}/label",
        {"excluded": True, "quality": "poor", "reason": "still warm-up"},
        **{"X-Demoshape-Actor": "ann.lab@uni"},
    )
    assert r.status_code == 200
    audit = client.get("/api/audit", params={"action": "label"}, headers=AUTH).json()
    newest, older = audit["items"][0], audit["items"][1]
    assert audit["latest_id"] == newest["id"] == r.json()["audit_id"] and older["id"] == first["audit_id"]
    assert (older["actor"], older["target"], older["before"]) == ("researcher", f"episode:{target}", None)
    assert older["after"] == {"excluded": True, "quality": None, "reason": "bot warm-up"}
    assert (newest["actor"], newest["before"]) == ("researcher:ann.lab@uni", older["after"])
    assert newest["after"] == {"excluded": True, "quality": "poor", "reason": "still warm-up"}
    labels = client.get("/api/labels", params={"excluded": "true"}, headers=AUTH).json()
    assert [i["episode_id"] for i in labels["items"]] == [target]


@pytest.mark.parametrize(
    ("path", "body", "headers", "status", "code"),
    [
        ("/api/episodes/game-bob:0/label", {"quality": "great"}, {}, 422, "invalid_request"),
        ("/api/episodes/game-bob:0/label", {"reason": "x" * 501}, {}, 422, "invalid_request"),
        ("/api/episodes/game-bob:0/label", {"excluded": "perhaps"}, {}, 422, "invalid_request"),
        ("/api/episodes/game-bob:0/label", {}, {"X-Demoshape-Actor": "<script>"}, 422, "invalid_request"),
        ("/api/episodes/game-bob:0/label", {}, {"X-Demoshape-Actor": " "}, 422, "invalid_request"),
        ("/api/episodes/game-bob:999/label", {}, {}, 404, "not_found"),
        ("/api/episodes/garbage/label", {}, {}, 404, "not_found"),
        ("/api/games/nogame/label", {}, {}, 404, "not_found"),
    ],
)
def test_a_bad_label_is_refused(
    client: TestClient, path: str, body: Any, headers: dict[str, str], status: int, code: str
) -> None:
    before = client.get("/api/audit", headers=AUTH).json()["total"]
    r = _label(client, path, body, **headers)
    assert (r.status_code, r.json()["error"]["code"]) == (status, code)
    assert client.get("/api/audit", headers=AUTH).json()["total"] == before


def test_labels_need_the_researcher_token(client: TestClient) -> None:
    player = new_session(client, "labeller")
    for headers in ({}, {"Authorization": f"Bearer {player['token']}"}):
        assert client.put("/api/games/game-bob/label", json={}, headers=headers).status_code in (401, 403)
        assert client.get("/api/audit", headers=headers).status_code in (401, 403)
        assert client.get("/api/labels", headers=headers).status_code in (401, 403)


def test_a_game_label_applies_to_its_episodes_and_an_episode_label_wins(client: TestClient) -> None:
    r = _label(client, "/api/games/game-cat/label", {"excluded": True, "quality": "ok", "reason": "cat's game"})
    assert r.status_code == 200 and r.json()["target"] == "game"
    kept = CAT[1].episode_id
    assert _label(client, f"/api/episodes/{kept}/label", {"excluded": False, "reason": "this one is fine"}).is_success
    assert _ids(client, player="cat") == [kept]
    every = client.get("/api/demonstrations", params={"player": "cat", "include_excluded": "true"}, headers=AUTH)
    by_id = {i["episode_id"]: i["label"] for i in every.json()["items"]}
    assert len(by_id) == len(CAT)
    assert by_id[kept] == {"excluded": False, "quality": "ok", "reason": "this one is fine", "source": "episode"}
    assert by_id[CAT[0].episode_id] == {"excluded": True, "quality": "ok", "reason": "cat's game", "source": "game"}
    assert _ids(client, player="cat", excluded="true") == [d.episode_id for d in CAT if d.episode_id != kept]
    assert _ids(client, player="cat", quality="ok", include_excluded="true") == [d.episode_id for d in CAT]
    assert _ids(client, player="cat", quality="none") == []
    exported = client.get("/api/demonstrations/export.jsonl", params={"player": "cat"}, headers=AUTH).text
    assert exported.count("\n") == 1  # the export leaves the excluded out too


def test_a_new_analysis_leaves_the_excluded_out_and_records_the_labels_state(client: TestClient) -> None:
    r = client.post("/api/analyses", json={"radii": [2], "filter": {"success": None}}, headers=AUTH)
    assert r.status_code == 202, r.text
    analysis = client.get(r.json()["links"]["analysis"], headers=AUTH).json()
    used = analysis["params"]["episode_ids"]
    assert BOB[0].episode_id not in used and CAT[0].episode_id in _ids(client, excluded="true")
    assert not set(used) & set(_ids(client, excluded="true"))
    assert used == _ids(client)
    state = analysis["params"]["labels"]
    assert state == {
        "audit_id": client.get("/api/audit", headers=AUTH).json()["latest_id"],
        "excluded_episodes": len(_ids(client, excluded="true")),
        "episodes": len(used),
        "episode_ids_sha256": ids_digest(used),
    }
    assert analysis["withdrawn"] is None


def test_a_withdrawal_deletes_marks_and_is_idempotent(client: TestClient) -> None:
    def analysis(player: str | None) -> str:
        r = client.post("/api/analyses", json={"radii": [2], "filter": {"player": player}}, headers=AUTH)
        assert r.status_code == 202, r.text
        return str(r.json()["links"]["analysis"].rsplit("/", 1)[1])

    with_ann, without_ann = analysis(None), analysis("bob")
    run = client.post("/api/runs", json={**RUN, "analysis_id": with_ann}, headers=AUTH)
    other_run = client.post("/api/runs", json={**RUN, "analysis_id": without_ann}, headers=AUTH)
    assert run.status_code == other_run.status_code == 202, run.text
    run_id, other_id = (r.json()["links"]["run"].rsplit("/", 1)[1] for r in (run, other_run))
    ann_episode = ANN[2].episode_id
    assert _label(
        client, f"/api/episodes/{ann_episode}/label", {"quality": "good", "reason": "ann played well"}
    ).is_success
    session = new_session(client, "ann")  # a second player called ann, with a session

    r = client.post("/api/withdrawals", json={"player": "ann"}, headers={**AUTH, "X-Demoshape-Actor": "dpo"})
    assert r.status_code == 200, r.text
    done = r.json()
    assert done["report"] == {
        "players": 2,
        "players_renamed": 2,
        "sessions": 1,
        "games": 1,
        "episodes": len(ANN),
        "audit_entries_redacted": 1,
        "analyses_marked": 2,  # the earlier test's analysis of every episode used ann's too
        "runs_marked": 1,
        "sweeps_marked": 0,
    }
    assert done["nothing_left"] is False and done["actor"] == "researcher:dpo" and done["subject"] == "player"
    marks = {(m["kind"], m["id"]): m["episodes"] for m in done["marked"]}
    assert ("analysis", without_ann) not in marks and ("run", other_id) not in marks
    wins = sum(d.success for d in ANN)  # an analysis counts the successful episodes by default
    assert marks[("analysis", with_ann)] == marks[("run", run_id)] == wins
    assert done["unreachable"]

    assert _ids(client, player="ann", include_excluded="true") == []
    assert client.get(f"/api/demonstrations/{ann_episode}", headers=AUTH).status_code == 404
    assert client.get("/api/games/game-ann", headers=AUTH).status_code == 404
    text = client.get("/api/audit", params={"limit": 500}, headers=AUTH).text
    assert "ann played well" not in text and "game-ann" not in text and '"ann"' not in text
    entry = client.get("/api/audit", params={"action": "withdrawal"}, headers=AUTH).json()["items"][0]
    assert entry["target"] == f"withdrawal:{done['id']}" and entry["after"]["episodes"] == len(ANN)
    socket = client.websocket_connect(f"/api/play?v=2&session={session['session_id']}&token={session['token']}")
    with socket as ws:
        assert ws.receive_json()["error"]["code"] == "invalid_token"  # the session is gone

    marked = client.get(f"/api/analyses/{with_ann}", headers=AUTH).json()["withdrawn"]
    assert marked["built_on_withdrawn_data"] is True and marked["withdrawals"][0]["id"] == done["id"]
    assert client.get(f"/api/analyses/{without_ann}", headers=AUTH).json()["withdrawn"] is None
    assert client.get(f"/api/runs/{run_id}", headers=AUTH).json()["withdrawn"]["episodes"] == marked["episodes"]
    assert client.get(f"/api/runs/{other_id}", headers=AUTH).json()["withdrawn"] is None
    listed = client.get("/api/analyses", headers=AUTH).json()["items"]
    assert {a["id"]: a["withdrawn"] is not None for a in listed}[with_ann] is True

    again = client.post("/api/withdrawals", json={"player": "ann"}, headers=AUTH).json()
    assert again["nothing_left"] is True and again["marked"] == []
    assert again["report"]["games"] == again["report"]["episodes"] == again["report"]["sessions"] == 0
    assert client.get("/api/withdrawals", headers=AUTH).json()["total"] == 2

    r = client.post(f"/api/analyses/{with_ann}/recompute", headers=AUTH)
    assert r.status_code == 202, r.text
    fresh = client.get(r.json()["links"]["analysis"], headers=AUTH).json()
    old = client.get(f"/api/analyses/{with_ann}", headers=AUTH).json()
    assert fresh["params"]["recomputed_from"] == with_ann and fresh["withdrawn"] is None
    assert fresh["params"]["episode_ids"] == [e for e in old["params"]["episode_ids"] if not e.startswith("game-ann:")]
    assert old["params"]["episode_ids"] != fresh["params"]["episode_ids"]  # the old one is kept as it was
    r = client.post(f"/api/runs/{run_id}/recompute", headers=AUTH)
    assert r.status_code == 202, r.text


@pytest.mark.parametrize(
    ("body", "status", "code"),
    [
        ({}, 422, "invalid_request"),
        ({"player": "a", "session_id": "b"}, 422, "invalid_request"),
        ({"player": "a", "extra": 1}, 422, "invalid_request"),
        ({"player_id": 0}, 422, "invalid_request"),
        ({"player": ""}, 422, "invalid_request"),
        ({"player": "x" * 65}, 422, "invalid_request"),
    ],
)
def test_a_bad_withdrawal_is_refused(client: TestClient, body: Any, status: int, code: str) -> None:
    r = client.post("/api/withdrawals", json=body, headers=AUTH)
    assert (r.status_code, r.json()["error"]["code"]) == (status, code)


def test_a_withdrawal_by_session_or_player_id(client: TestClient) -> None:
    s = new_session(client, "dora")
    r = client.post("/api/withdrawals", json={"session_id": s["session_id"]}, headers=AUTH).json()
    assert (r["report"]["players"], r["report"]["sessions"], r["nothing_left"]) == (1, 1, False)
    again = client.post("/api/withdrawals", json={"session_id": s["session_id"]}, headers=AUTH).json()
    assert again["report"]["players"] == 0 and again["nothing_left"] is True
    none = client.post("/api/withdrawals", json={"player_id": 10**6}, headers=AUTH).json()
    assert none["report"]["players"] == 0
    assert client.post("/api/withdrawals", json={"player": "x"}).json() == error(
        "missing_token", "this action needs Authorization: Bearer <researcher token>"
    )


def test_a_withdrawal_during_a_live_game_stops_it_and_leaves_nothing(client: TestClient) -> None:
    s = new_session(client, "erin")
    with client.websocket_connect(f"/api/play?v=2&session={s['session_id']}&token={s['token']}") as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text('{"type":"start"}')
        game_id = ws.receive_json()["game_id"]
        while ws.receive_json()["type"] != "state":
            pass
        r = client.post("/api/withdrawals", json={"session_id": s["session_id"]}, headers=AUTH)
        assert r.status_code == 200 and r.json()["report"]["games"] == 1, r.text
        with pytest.raises(WebSocketDisconnect) as closed:
            while True:  # states already sent may come first
                ws.receive_json()
        assert closed.value.code == 4401
    assert client.get(f"/api/games/{game_id}", headers=AUTH).status_code == 404
    assert (
        client.get("/api/demonstrations", params={"game_id": game_id, "include_excluded": "true"}, headers=AUTH).json()[
            "total"
        ]
        == 0
    )
    assert client.get("/api/health").json()["writes_failed"] == 0
