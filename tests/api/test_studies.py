"""Studies and their participants through the real app (SQLite file, the play socket in this process): creating
and validating studies, consent versions, joining, the server's own count, completion, resume, repeat visits,
the cap, closed studies, time-limit screen-out, the study filter of the demonstrations, the participants table."""

from __future__ import annotations

import hashlib
import time
import uuid
from pathlib import Path
from typing import Any

from demoshape.core.demonstrator import Demonstrator, Skill, view_of
from demoshape.core.flappy import Game, Physics
from tests.api.conftest import AUTH, TICK_RATE, TestClient, open_client, play_path

PERFECT = Skill(skill=1.0, miss=0.0, spurious=0.0)
PID = "5f3c2a1b9e8d7c6b5a4f3e2d"  # a Prolific-style id: 24 hex characters


def study_body(slug: str, **changes: Any) -> dict[str, Any]:
    body: dict[str, Any] = {
        "slug": slug,
        "name": f"Study {slug}",
        "consent_text": "We record your key presses and the game's states for research.",
        "rule": {"min_successes": 1},
        "completion": {"code": "C0MPLETE", "url": "https://app.prolific.com/submissions/complete?cc=C0MPLETE"},
        "screen_out": {"code": "SCREENED"},
    }
    return body | changes


def new_study(client: TestClient, **changes: Any) -> dict[str, Any]:
    slug = changes.pop("slug", f"s-{uuid.uuid4().hex[:10]}")
    r = client.post("/api/studies", json=study_body(slug, **changes), headers=AUTH)
    assert r.status_code == 201, r.text
    return r.json()


def join(client: TestClient, slug: str, pid: str | None = PID, version: int = 1, **panel: str) -> Any:
    ids = {"participant": pid, **panel} if pid is not None else panel
    return client.post(f"/api/studies/{slug}/participants", json={"panel": ids, "consent_version": version})


def bearer(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def play(client: TestClient, session: dict[str, Any], successes: int) -> int:
    """Plays one game with the perfect demonstrator until ``successes`` tubes are passed, then ends it; returns
    the episodes stored (every ``stored`` acknowledgement awaited)."""
    physics = Physics(tick_rate=TICK_RATE)
    with client.websocket_connect(play_path(session)) as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text('{"type":"start"}')
        frame = ws.receive_json()
        game = Game(frame["seed"], physics)
        player = Demonstrator(3, PERFECT, physics)
        stored = passed = 0
        ended = False
        if player.decide(view_of(game)):
            ws.send_text('{"type":"flap"}')
        while True:
            msg = ws.receive_json()
            if msg["type"] == "stored":
                stored += 1
                continue
            if msg["type"] == "over":
                break
            game.tick(bool(msg["f"]))
            if msg.get("ep", [0, False])[1]:
                passed += 1
            if not ended and passed >= successes:
                ws.send_text('{"type":"end"}')
                ended = True
            elif not ended and not game.over and player.decide(view_of(game)):
                ws.send_text('{"type":"flap"}')
        expected = msg["episodes"]
        while stored < expected:
            if ws.receive_json()["type"] == "stored":
                stored += 1
    return stored


def test_creating_a_study_is_validated_and_needs_the_researcher_token(client: TestClient) -> None:
    assert client.post("/api/studies", json=study_body("abc")).status_code == 401
    bad = [
        study_body("Has Caps"),
        study_body("-dash"),
        study_body("x" * 65),
        study_body("ok-slug", rule={}),
        study_body("ok-slug", rule={"min_successes": 0}),
        study_body("ok-slug", rule={"min_play_minutes": -1}),
        study_body("ok-slug", completion={}),
        study_body("ok-slug", completion={"url": "javascript:alert(1)"}),
        study_body("ok-slug", completion={"code": "has space"}),
        study_body("ok-slug", panel_params={"participant": "A", "study": "A", "session": "B"}),
        study_body("ok-slug", panel_params={"participant": "1bad"}),
        study_body("ok-slug", inactivity={"idle_seconds": 1}),
        study_body("ok-slug", participant_cap=0),
        study_body("ok-slug", name="bell\x07"),
        study_body("ok-slug", surprise=True),
    ]
    for body in bad:
        r = client.post("/api/studies", json=body, headers=AUTH)
        assert r.status_code == 422, (body, r.text)
        assert r.json()["error"]["code"] == "invalid_request"
    s = new_study(client, slug="validated", rule={"min_successes": 2, "min_play_minutes": 0.5, "combine": "any"})
    assert (
        s["link"]
        == "/study/validated?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}"
    )
    assert s["rule"] == {"min_successes": 2, "min_play_minutes": 0.5, "combine": "any"}
    assert s["consent"]["version"] == 1 and s["open"] is True
    assert s["participants"] == dict.fromkeys(["consented", "playing", "completed", "screened_out", "withdrawn"], 0)
    again = client.post("/api/studies", json=study_body("validated"), headers=AUTH)
    assert (again.status_code, again.json()["error"]["code"]) == (409, "study_exists")
    assert client.get("/api/studies/validated", headers=AUTH).json() == s
    assert "validated" in [x["slug"] for x in client.get("/api/studies", headers=AUTH).json()["items"]]
    assert client.get("/api/studies/nope", headers=AUTH).status_code == 404
    assert client.get("/api/studies/validated").status_code == 401


def test_nothing_is_recorded_before_consent(client: TestClient) -> None:
    s = new_study(client)
    before = client.get("/api/stats").json()
    page = client.get(f"/study/{s['slug']}?PROLIFIC_PID={PID}&STUDY_ID=abc&SESSION_ID=def")
    assert page.status_code == 200 and "study.js" in page.text
    public = client.get(f"/api/studies/{s['slug']}/public").json()
    assert public["consent"] == s["consent"] and "completion" not in public and public["full"] is False
    bad = [
        join(client, s["slug"], pid=None),
        join(client, s["slug"], pid="has space"),
        join(client, s["slug"], version=7),
    ]
    assert [r.status_code for r in bad] == [422, 422, 409]
    assert [r.json()["error"]["code"] for r in bad] == ["missing_panel_id", "invalid_panel_id", "consent_not_current"]
    assert bad[2].json()["error"]["current_version"] == 1
    assert join(client, s["slug"], STUDY_ID="x y").status_code == 422  # a malformed study id too
    assert client.get("/api/stats").json() == before
    assert client.get("/study/no-such-study").status_code == 404


def test_a_participant_plays_as_their_panel_id_and_completes_on_the_servers_count(client: TestClient) -> None:
    s = new_study(client)
    slug = s["slug"]
    r = join(client, slug, study="STUDY1", session="SESS1")
    assert r.status_code == 201, r.text
    me = r.json()
    assert (me["status"], me["panel_id"], me["consent_version"], me["resumed"]) == ("consented", PID, 1, False)
    assert me["session"]["player"] == PID and me["completion"] is None
    h = bearer(me["token"])
    early = client.post(f"/api/studies/{slug}/participants/me/complete", headers=h)
    assert (early.status_code, early.json()["error"]["code"]) == (409, "rule_not_met")
    assert early.json()["error"]["progress"]["successes"] == 0
    stored = play(client, me["session"], successes=1)
    now = client.get(f"/api/studies/{slug}/participants/me", headers=h).json()
    assert now["status"] == "playing" and now["rule_met"] is True
    assert now["progress"]["successes"] == 1 and now["progress"]["episodes"] == stored
    assert now["progress"]["fraction"] == 1.0 and now["completion"] is None
    done = client.post(f"/api/studies/{slug}/participants/me/complete", headers=h)
    assert done.status_code == 200
    assert done.json()["status"] == "completed" and done.json()["completion"] == s["completion"]
    assert client.post(f"/api/studies/{slug}/participants/me/complete", headers=h).json() == done.json()
    repeat = join(client, slug)
    assert (repeat.status_code, repeat.json()["error"]["code"]) == (409, "already_completed")
    no_more = client.post(f"/api/studies/{slug}/participants/me/session", headers=h)
    assert (no_more.status_code, no_more.json()["error"]["code"]) == (409, "already_completed")
    demos = client.get(f"/api/demonstrations?study={slug}").json()
    assert demos["total"] == stored and {d["player"] for d in demos["items"]} == {PID}
    assert client.get("/api/demonstrations?study=other-study").json()["total"] == 0


def test_a_return_visit_resumes_the_same_participant_and_counts_nothing_twice(client: TestClient) -> None:
    s = new_study(client, rule={"min_successes": 3})
    slug = s["slug"]
    first = join(client, slug).json()
    play(client, first["session"], successes=1)
    again = client.post(f"/api/studies/{slug}/participants/me/session", headers=bearer(first["token"]))
    assert again.status_code == 201 and again.json()["player"] == PID
    play(client, again.json(), successes=1)
    resumed = join(client, slug)  # the same panel id from another browser: no stored token
    assert resumed.status_code == 200, resumed.text
    r = resumed.json()
    assert r["resumed"] is True and r["participant_id"] == first["participant_id"]
    assert r["progress"]["successes"] == 2 and r["progress"]["games"] == 2
    old = client.get(f"/api/studies/{slug}/participants/me", headers=bearer(first["token"]))
    assert (old.status_code, old.json()["error"]["code"]) == (403, "invalid_participant_token")
    table = client.get(f"/api/studies/{slug}/participants", headers=AUTH).json()
    assert len(table["items"]) == 1 and table["counts"]["playing"] == 1
    row = table["items"][0]
    assert row["panel"] == hashlib.sha256(PID.encode()).hexdigest()[:12] and table["hashed"] is True
    assert row["successes"] == 2 and sum(row["outcomes"]) == 2 and len(row["outcomes"]) == row["episodes"]
    revealed = client.get(f"/api/studies/{slug}/participants?reveal=true", headers=AUTH).json()
    assert revealed["items"][0]["panel"] == PID


def test_the_cap_a_closed_study_and_consent_versions(client: TestClient) -> None:
    s = new_study(client, participant_cap=1)
    slug = s["slug"]
    a = join(client, slug, pid="aaaa1111").json()
    full = join(client, slug, pid="bbbb2222")
    assert (full.status_code, full.json()["error"]["code"]) == (409, "study_full")
    assert client.get(f"/api/studies/{slug}/public").json()["full"] is True
    v2 = client.post(f"/api/studies/{slug}/consent", json={"text": "Version two."}, headers=AUTH)
    assert v2.status_code == 201 and v2.json()["version"] == 2
    versions = client.get(f"/api/studies/{slug}/consent", headers=AUTH).json()
    assert versions["current"] == 2
    assert [(v["version"], v["text"]) for v in versions["versions"]] == [(1, s["consent"]["text"]), (2, "Version two.")]
    assert client.get(f"/api/studies/{slug}/participants/me", headers=bearer(a["token"])).json()["consent_version"] == 1
    stale = join(client, slug, pid="aaaa1111", version=1)
    assert (stale.status_code, stale.json()["error"]["code"]) == (409, "consent_not_current")
    closed = client.patch(f"/api/studies/{slug}", json={"open": False, "clear_cap": True}, headers=AUTH)
    assert closed.status_code == 200 and closed.json()["open"] is False and closed.json()["participant_cap"] is None
    shut = join(client, slug, pid="cccc3333", version=2)
    assert (shut.status_code, shut.json()["error"]["code"]) == (409, "study_closed")
    back = join(client, slug, pid="aaaa1111", version=2)  # a participant already in may carry on
    assert back.status_code == 200 and back.json()["consent_version"] == 1


def test_forged_requests_are_refused(client: TestClient) -> None:
    one, two = new_study(client), new_study(client)
    a = join(client, one["slug"]).json()
    url = f"/api/studies/{two['slug']}/participants/me"
    assert client.get(url).status_code == 401
    for headers in (bearer(a["token"]), bearer("x" * 43), bearer("x" * 500), {"Authorization": a["token"]}):
        r = client.post(f"{url}/complete", headers=headers)
        assert (r.status_code, r.json()["error"]["code"]) == (403, "invalid_participant_token")
    assert client.get("/api/studies/no-such/participants/me", headers=bearer(a["token"])).status_code == 404
    assert client.post(f"/api/studies/{one['slug']}/participants", json={"consent_version": "one"}).status_code == 422


def test_the_time_limit_screens_out_with_the_screen_out_code(client: TestClient) -> None:
    s = new_study(client, inactivity={"max_minutes": 0.01}, panel_required=False)
    slug = s["slug"]
    me = join(client, slug, pid=None)
    assert me.status_code == 201 and me.json()["panel_id"].startswith("anon-")
    time.sleep(0.8)
    h = bearer(me.json()["token"])
    now = client.get(f"/api/studies/{slug}/participants/me", headers=h).json()
    assert (now["status"], now["screen_out_reason"]) == ("screened_out", "time_limit")
    assert now["screen_out"] == {"code": "SCREENED", "url": None} and now["completion"] is None
    r = client.post(f"/api/studies/{slug}/participants/me/complete", headers=h)
    assert (r.status_code, r.json()["error"]["code"]) == (409, "screened_out")
    assert client.get(f"/api/studies/{slug}", headers=AUTH).json()["participants"]["screened_out"] == 1


def test_the_journey_on_both_backends(database_url: str, tmp_path: Path) -> None:
    """Join, play, resume by panel id, complete, and the repeat refused, on SQLite and on PostgreSQL (the join
    locks the study's row there, and a duplicate panel id is caught by a savepoint)."""
    with open_client(tmp_path, database_url=database_url) as client:
        s = new_study(client, participant_cap=2)
        slug = s["slug"]
        me = join(client, slug, study="S1", session="X1").json()
        assert play(client, me["session"], successes=1) >= 1
        again = join(client, slug)
        assert again.status_code == 200 and again.json()["participant_id"] == me["participant_id"]
        h = bearer(again.json()["token"])
        assert client.post(f"/api/studies/{slug}/participants/me/complete", headers=h).json()["status"] == "completed"
        assert join(client, slug).json()["error"]["code"] == "already_completed"
        assert join(client, slug, pid="other999").status_code == 201
        assert join(client, slug, pid="third999").json()["error"]["code"] == "study_full"
        assert client.get(f"/api/demonstrations?study={slug}").json()["total"] >= 1
