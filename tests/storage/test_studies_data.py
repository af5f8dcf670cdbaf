"""The study rules on both backends, with the clock given: the server's count from stored games, idle strikes (one
per idle stretch, however often it is looked at), screen-out by strikes or by time, and completion on the count."""

from __future__ import annotations

from datetime import timedelta

import pytest
from sqlalchemy.orm import Session, sessionmaker

from demoshape.core.demonstrator import play
from demoshape.storage import data, studies
from demoshape.storage.models import Participant, ParticipantStatus, Player, Study

STUDY = {
    "slug": "rules",
    "name": "rules",
    "is_open": True,
    "min_successes": 3,
    "min_play_seconds": None,
    "rule_combine": "all",
    "completion_code": "DONE",
    "panel_required": True,
    "panel_params": {"participant": "PROLIFIC_PID", "study": "STUDY_ID", "session": "SESSION_ID"},
    "idle_seconds": 60,
    "max_idle_strikes": 2,
    "max_minutes": 30.0,
}


def _setup(db: Session) -> tuple[Study, Participant]:
    s = studies.create_study(db, consent_text="v1", **STUDY)
    p = studies.create_participant(
        db,
        study=s,
        panel_id="abc123",
        panel_study_id=None,
        panel_session_id=None,
        token_hash="0" * 64,
        consent_version=1,
    )
    return s, p


def _store_game(db: Session, p: Participant, game_id: str, seed: int) -> tuple[int, float]:
    """A demonstrator game stored for the participant as the live server stores one; its successes and seconds."""
    game = play(seed, seed + 1, max_ticks=900)
    session = studies.create_play_session(
        db, p, session_id=game_id[:32], token_hash=f"{seed:064d}", client_address=None
    )
    data.write_batch(
        db, [data.NewGame(game_id, session.id, session.player_id, "human", game.seed, game.physics.to_dict())], []
    )
    last = game.episodes[-1]
    data.write_batch(
        db,
        [],
        [
            data.FinishedEpisode(game_id, e, list(game.flap_ticks), last.t[-1], status="over", end_reason="crashed")
            for e in game.episodes
        ],
    )
    return sum(e.success for e in game.episodes), int(last.t[-1]) / game.physics.tick_rate


def test_the_count_comes_from_the_stored_games_and_completion_needs_it(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        s, p = _setup(db)
        assert studies.progress(db, p) == studies.Progress()
        wins, seconds = _store_game(db, p, "g" * 32, 3)
        pr = studies.progress(db, p)
        assert (pr.games, pr.successes, pr.episodes) == (1, wins, len(pr.outcomes))
        assert wins > 0 and pr.play_seconds == pytest.approx(seconds)  # the game's ticks over its tick rate
        studies.refresh(s, p, pr)
        assert p.status == ParticipantStatus.PLAYING
        assert studies.complete(s, p, pr) is (wins >= 3)
        s.min_successes = wins + 1
        assert studies.rule_met(s, pr) is False
        s.min_play_seconds, s.rule_combine = pr.play_seconds, "any"
        assert studies.rule_met(s, pr) is True
        s.rule_combine = "all"
        assert studies.rule_met(s, pr) is False


def test_one_idle_stretch_is_one_strike_and_strikes_or_time_screen_out(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        s, p = _setup(db)
        start = studies.aware(p.consented_at)
        pr = studies.progress(db, p)
        studies.refresh(s, p, pr, start + timedelta(seconds=30))
        assert p.idle_strikes == 0
        for later in (61, 90, 300):  # the same stretch, looked at again and again
            studies.refresh(s, p, pr, start + timedelta(seconds=later))
        assert (p.idle_strikes, p.status) == (1, ParticipantStatus.CONSENTED)
        pr.last_activity = start + timedelta(seconds=400)  # played again (a game or an episode stored)
        studies.refresh(s, p, pr, start + timedelta(seconds=420))
        assert p.idle_strikes == 1
        studies.refresh(s, p, pr, start + timedelta(seconds=461))
        assert (p.idle_strikes, p.status, p.screen_out_reason) == (2, ParticipantStatus.SCREENED_OUT, "inactive")
        studies.refresh(s, p, pr, start + timedelta(hours=5))  # a final status stays
        assert p.idle_strikes == 2 and studies.complete(s, p, pr) is False

    with sessions.begin() as db:
        again = studies.study_by_slug(db, "rules")
        assert again is not None
        s = again
        q = studies.create_participant(
            db,
            study=s,
            panel_id="late",
            panel_study_id=None,
            panel_session_id=None,
            token_hash="1" * 64,
            consent_version=1,
        )
        s.max_idle_strikes = None
        start = studies.aware(q.consented_at)
        pr = studies.Progress(last_activity=start + timedelta(minutes=29, seconds=30))
        studies.refresh(s, q, pr, start + timedelta(minutes=29, seconds=50))
        assert q.status == ParticipantStatus.CONSENTED
        studies.refresh(s, q, pr, start + timedelta(minutes=31))
        assert (q.status, q.screen_out_reason) == (ParticipantStatus.SCREENED_OUT, "time_limit")
        assert studies.admitted(db, s) == 0  # screened-out participants free their place under the cap


def test_a_withdrawal_keeps_the_participant_as_withdrawn(sessions: sessionmaker[Session]) -> None:
    with sessions.begin() as db:
        s, p = _setup(db)
        assert p.player_id is not None
        assert studies.mark_withdrawn(db, [p.player_id]) == 1
        player = db.get(Player, p.player_id)
        db.delete(player)  # what deleting the player's data does to the participant: player_id -> NULL
        db.flush()
        db.expire_all()
        again = db.get(Participant, p.id)
        assert again is not None and (again.status, again.player_id) == (ParticipantStatus.WITHDRAWN, None)
        assert studies.progress(db, again) == studies.Progress()
        assert studies.status_counts(db, [s.id])[s.id]["withdrawn"] == 1 and studies.admitted(db, s) == 0
