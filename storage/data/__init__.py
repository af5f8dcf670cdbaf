"""Data functions: each takes a SQLAlchemy session and never commits; the caller owns the transaction.

One module per concern, all names re-exported here so that callers write ``data.<function>``: ``codec`` (the
stored arrays and episode ids), ``games`` (sessions and the live server's writes), ``demonstrations`` (stored
episodes as demonstrations) and ``summaries`` (counts for the stats route and the dashboards).
"""

from demoshape.storage.data.batches import StoredEpisode, iter_episode_batches
from demoshape.storage.data.codec import INT_FIELDS, arrays_of, episode_id, pack, split_episode_id, unpack
from demoshape.storage.data.demonstrations import (
    DemoFilter,
    count_demonstrations,
    delete_demonstration,
    demonstrations_by_ids,
    episode_ids_matching,
    existing_game_ids,
    get_demonstration,
    import_demonstrations,
    iter_demonstrations,
    list_demonstrations,
    to_demonstration,
)
from demoshape.storage.data.games import (
    FinishedEpisode,
    NewGame,
    create_session,
    episodes_of_player,
    games_of_player,
    get_game,
    iter_games,
    mark_failed,
    mark_interrupted,
    session_by_token_hash,
    write_batch,
)
from demoshape.storage.data.summaries import episode_outcomes, player_counts, stats

__all__ = [
    "INT_FIELDS",
    "DemoFilter",
    "FinishedEpisode",
    "NewGame",
    "StoredEpisode",
    "arrays_of",
    "count_demonstrations",
    "create_session",
    "delete_demonstration",
    "demonstrations_by_ids",
    "episode_id",
    "episode_ids_matching",
    "episode_outcomes",
    "episodes_of_player",
    "existing_game_ids",
    "games_of_player",
    "get_demonstration",
    "get_game",
    "import_demonstrations",
    "iter_demonstrations",
    "iter_episode_batches",
    "iter_games",
    "list_demonstrations",
    "mark_failed",
    "mark_interrupted",
    "pack",
    "player_counts",
    "session_by_token_hash",
    "split_episode_id",
    "stats",
    "to_demonstration",
    "unpack",
    "write_batch",
]
