"""Demonstrations: stored episodes with their game and player, filtered, listed, exported, imported, deleted."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any, TypeVar

from sqlalchemy import Select, delete, false, func, select
from sqlalchemy.orm import Session, aliased

from demoshape.core.demos_format import Demonstration
from demoshape.core.flappy import TRAJECTORY_FIELDS, Physics
from demoshape.core.replay_check import check_replays
from demoshape.storage.data.codec import arrays_of, episode_id, pack, split_episode_id
from demoshape.storage.db import rows_changed
from demoshape.storage.models import (
    GAME_LABEL,
    EndReason,
    EpisodeRecord,
    GameRecord,
    GameStatus,
    Label,
    Participant,
    Player,
    Study,
    utcnow,
)


@dataclass(frozen=True)
class DemoFilter:
    player: str | None = None
    success: bool | None = None
    source: str | None = None
    since: datetime | None = None
    until: datetime | None = None
    min_length: int | None = None
    game_id: str | None = None
    study: str | None = None
    """A study's slug: only the episodes of its participants (issue 12)."""
    session_id: str | None = None
    include_excluded: bool = False
    """Excluded episodes (their label or their game's) are left out unless this is set: analyses never set it."""
    excluded: bool | None = None
    """Only the excluded (True) or the included (False) episodes; True implies ``include_excluded``."""
    quality: str | None = None
    """Only the episodes of this effective quality (``none``: without one)."""


_EPISODE_LABEL = aliased(Label, name="episode_label")
_GAME_LABEL = aliased(Label, name="game_label")
effective_excluded = func.coalesce(_EPISODE_LABEL.excluded, _GAME_LABEL.excluded, false())
"""An episode's effective exclusion: its own label's, else its game's, else included."""
effective_quality = func.coalesce(_EPISODE_LABEL.quality, _GAME_LABEL.quality)


_Select = TypeVar("_Select", bound="Select[*tuple[Any, ...]]")
"""Any SELECT: the demonstration filter keeps the statement's own row type."""


def _filtered(stmt: _Select, f: DemoFilter) -> _Select:
    stmt = stmt.join(GameRecord, EpisodeRecord.game_id == GameRecord.id).join(Player, GameRecord.player_id == Player.id)
    if f.player is not None:
        stmt = stmt.where(Player.name == f.player)
    if f.success is not None:
        stmt = stmt.where(EpisodeRecord.success == f.success)
    if f.source is not None:
        stmt = stmt.where(GameRecord.source == f.source)
    if f.since is not None:
        stmt = stmt.where(EpisodeRecord.created_at >= f.since)
    if f.until is not None:
        stmt = stmt.where(EpisodeRecord.created_at < f.until)
    if f.min_length is not None:
        stmt = stmt.where(EpisodeRecord.length >= f.min_length)
    if f.game_id is not None:
        stmt = stmt.where(EpisodeRecord.game_id == f.game_id)
    if f.study is not None:
        stmt = (
            stmt.join(Participant, Participant.player_id == Player.id)
            .join(Study, Study.id == Participant.study_id)
            .where(Study.slug == f.study)
        )
    if f.session_id is not None:
        stmt = stmt.where(GameRecord.session_id == f.session_id)
    return _labelled(stmt, f)


def _labelled(stmt: _Select, f: DemoFilter) -> _Select:
    """The label filters; the two outer joins only when a label filter needs them."""
    if f.include_excluded and f.excluded is None and f.quality is None:
        return stmt
    stmt = stmt.outerjoin(
        _EPISODE_LABEL,
        (_EPISODE_LABEL.game_id == EpisodeRecord.game_id) & (_EPISODE_LABEL.episode_index == EpisodeRecord.index),
    ).outerjoin(_GAME_LABEL, (_GAME_LABEL.game_id == EpisodeRecord.game_id) & (_GAME_LABEL.episode_index == GAME_LABEL))
    if f.excluded is not None:
        stmt = stmt.where(effective_excluded == f.excluded)
    elif not f.include_excluded:
        stmt = stmt.where(effective_excluded == false())
    if f.quality == "none":
        stmt = stmt.where(effective_quality.is_(None))
    elif f.quality is not None:
        stmt = stmt.where(effective_quality == f.quality)
    return stmt


def keys_in_games(db: Session, f: DemoFilter, game_ids: Sequence[str]) -> set[tuple[str, int]]:
    """(game id, index) of the episodes of these games that the filter selects."""
    stmt = _filtered(select(EpisodeRecord.game_id, EpisodeRecord.index), f).where(EpisodeRecord.game_id.in_(game_ids))
    return {(g, i) for g, i in db.execute(stmt)}


def count_demonstrations(db: Session, f: DemoFilter) -> int:
    return int(db.scalar(_filtered(select(func.count(EpisodeRecord.id)), f)) or 0)


def list_demonstrations(
    db: Session, f: DemoFilter, *, limit: int | None, offset: int = 0
) -> list[tuple[EpisodeRecord, GameRecord, str]]:
    stmt = (
        _filtered(select(EpisodeRecord, GameRecord, Player.name), f)
        .order_by(EpisodeRecord.created_at, EpisodeRecord.id)
        .offset(offset)
    )
    if limit is not None:
        stmt = stmt.limit(limit)
    return [(e, g, name) for e, g, name in db.execute(stmt)]


def iter_demonstrations(db: Session, f: DemoFilter, batch: int = 500) -> Iterator[Demonstration]:
    stmt = (
        _filtered(select(EpisodeRecord, GameRecord, Player.name), f)
        .order_by(EpisodeRecord.created_at, EpisodeRecord.id)
        .execution_options(yield_per=batch)
    )
    for e, g, name in db.execute(stmt):
        yield to_demonstration(e, g, name)


def get_demonstration(db: Session, game_id: str, index: int) -> tuple[EpisodeRecord, GameRecord, str] | None:
    row = db.execute(
        select(EpisodeRecord, GameRecord, Player.name)
        .join(GameRecord, EpisodeRecord.game_id == GameRecord.id)
        .join(Player, GameRecord.player_id == Player.id)
        .where(EpisodeRecord.game_id == game_id, EpisodeRecord.index == index)
    ).first()
    return None if row is None else (row[0], row[1], row[2])


def delete_demonstration(db: Session, game_id: str, index: int) -> bool:
    deleted = delete(EpisodeRecord).where(EpisodeRecord.game_id == game_id, EpisodeRecord.index == index)
    return bool(rows_changed(db, deleted))


def to_demonstration(e: EpisodeRecord, g: GameRecord, player: str) -> Demonstration:
    return Demonstration(
        episode_id=episode_id(g.id, e.index),
        game_id=g.id,
        player=player,
        source=g.source,
        success=e.success,
        physics=Physics.from_dict(g.physics),
        seed=g.seed,
        arrays=arrays_of(e),
        episode_index=e.index,
        complete=e.complete,
    )


def existing_game_ids(db: Session, ids: Iterable[str]) -> list[str]:
    ids = list(ids)
    found: list[str] = []
    for i in range(0, len(ids), 500):
        found += db.scalars(select(GameRecord.id).where(GameRecord.id.in_(ids[i : i + 500]))).all()
    return found


def import_demonstrations(db: Session, demos: Sequence[Demonstration]) -> int:
    """Stores validated demonstrations as imported games (one per ``game_id``, one player per name).

    Every game is replayed from its seed, physics and inputs first (:func:`check_replays`): demonstrations that
    are not what the physics produces raise :class:`NotReplayable` before anything is added to the session.
    """
    check_replays(demos)
    players: dict[str, int] = {}
    games: dict[str, GameRecord] = {}
    for d in demos:
        if d.player not in players:
            p = Player(name=d.player)
            db.add(p)
            db.flush()
            players[d.player] = p.id
        g = games.get(d.game_id)
        if g is None:
            g = GameRecord(
                id=d.game_id,
                session_id=None,
                player_id=players[d.player],
                source=d.source,
                seed=d.seed,
                physics=d.physics.to_dict(),
                flap_ticks=[],
                n_ticks=0,
                status=GameStatus.IMPORTED,
                end_reason=EndReason.IMPORTED,
                ended_at=utcnow(),
            )
            games[d.game_id] = g
            db.add(g)
        t = d.arrays["t"]
        flaps = sorted(set(g.flap_ticks) | {int(x) for x in t[d.arrays["flap"] == 1]})
        g.flap_ticks = flaps
        g.n_ticks = max(g.n_ticks, int(t[-1]))
        db.add(
            EpisodeRecord(
                game_id=d.game_id,
                index=d.episode_index,
                success=d.success,
                complete=d.complete,
                length=d.length,
                start_tick=int(t[0]),
                window_middle=float(d.arrays["y"][0] - d.arrays["dy"][0]),
                **{name: pack(name, d.arrays[name]) for name in TRAJECTORY_FIELDS},
            )
        )
    db.flush()
    return len(demos)


def episode_ids_matching(db: Session, f: DemoFilter) -> list[str]:
    """Ids of the demonstrations a filter selects, in the export's order (oldest first)."""
    stmt = _filtered(select(EpisodeRecord.game_id, EpisodeRecord.index), f).order_by(
        EpisodeRecord.created_at, EpisodeRecord.id
    )
    return [episode_id(g, i) for g, i in db.execute(stmt)]


def demonstrations_by_ids(db: Session, ids: Sequence[str]) -> list[Demonstration]:
    """The demonstrations with these ids, in the order given; ids no longer stored are left out."""
    wanted = [p for p in (split_episode_id(i) for i in ids) if p is not None]
    found: dict[tuple[str, int], Demonstration] = {}
    for start in range(0, len(wanted), 500):
        chunk = wanted[start : start + 500]
        games = {g for g, _ in chunk}
        stmt = _filtered(select(EpisodeRecord, GameRecord, Player.name), DemoFilter(include_excluded=True)).where(
            GameRecord.id.in_(games)
        )
        keys = set(chunk)
        for e, g, name in db.execute(stmt):
            if (g.id, e.index) in keys:
                found[(g.id, e.index)] = to_demonstration(e, g, name)
    return [found[k] for k in wanted if k in found]
