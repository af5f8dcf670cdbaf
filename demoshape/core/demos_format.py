"""Demonstrations as JSON Lines, one episode per line (the format of ``docs/formats.md``).

The same format is written by ``demoshape reproduce``, exported and imported by the server, and read by
``demoshape analyze``. Reading validates every line whole and names the first bad line and field.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from demoshape.core.flappy import TRAJECTORY_FIELDS, Episode, Game, Physics

SOURCES = ("human", "bot")
_INT_FIELDS = ("t", "flap")


class DemosFormatError(ValueError):
    """A line that is not a demonstration; ``line`` is 1-based, ``field`` the offending key (or None)."""

    def __init__(self, line: int, field: str | None, message: str) -> None:
        self.line = line
        self.field = field
        where = f"line {line}" + (f", field {field!r}" if field else "")
        super().__init__(f"{where}: {message}")


@dataclass(frozen=True)
class Demonstration:
    """One recorded episode with its provenance and per-tick arrays."""

    episode_id: str
    game_id: str
    player: str
    source: str
    success: bool
    physics: Physics
    seed: int
    arrays: dict[str, np.ndarray]
    episode_index: int = 0
    complete: bool = True

    @property
    def length(self) -> int:
        """Ticks recorded (states visited)."""
        return len(self.arrays["t"])

    def counting_states(self) -> np.ndarray:
        """The (dx, dy) states visited, ``(n, 2)``: what the visit counts are made of."""
        return np.column_stack([self.arrays["dx"], self.arrays["dy"]])

    def to_json(self) -> dict[str, Any]:
        """One JSON Lines record (docs/formats.md); integer fields stay integers."""
        out: dict[str, Any] = {
            "episode_id": self.episode_id,
            "game_id": self.game_id,
            "player": self.player,
            "source": self.source,
            "success": self.success,
            "physics": self.physics.to_dict(),
            "seed": self.seed,
            "episode_index": self.episode_index,
            "complete": self.complete,
        }
        for name in TRAJECTORY_FIELDS:
            values = self.arrays[name]
            out[name] = [int(v) for v in values] if name in _INT_FIELDS else [float(v) for v in values]
        return out


def from_game(game: Game, game_id: str, player: str, source: str) -> list[Demonstration]:
    """Every finished episode of a game, as demonstrations (successful or not)."""
    return [from_episode(e, game.seed, game.physics, game_id, player, source) for e in game.episodes]


def from_episode(e: Episode, seed: int, physics: Physics, game_id: str, player: str, source: str) -> Demonstration:
    """One episode of a game with its provenance; its id is ``game_id:index``."""
    arrays = {
        name: np.asarray(values, dtype=np.int64 if name in _INT_FIELDS else float)
        for name, values in e.arrays().items()
    }
    return Demonstration(
        episode_id=f"{game_id}:{e.index}",
        game_id=game_id,
        player=player,
        source=source,
        success=e.success,
        physics=physics,
        seed=seed,
        arrays=arrays,
        episode_index=e.index,
        complete=e.complete,
    )


def dumps(demos: Iterable[Demonstration]) -> str:
    """JSON Lines text, one compact record per line."""
    return "".join(json.dumps(d.to_json(), separators=(",", ":")) + "\n" for d in demos)


def write(path: str, demos: Iterable[Demonstration]) -> None:
    """Save :func:`dumps` to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8") as f:
        f.write(dumps(demos))


def parse_line(raw: str, line: int) -> Demonstration:
    """One line to a demonstration, or :class:`DemosFormatError` naming the line and field."""
    try:
        obj = json.loads(raw)
    except (json.JSONDecodeError, RecursionError) as exc:
        raise DemosFormatError(line, None, f"not valid JSON ({exc})") from None
    if not isinstance(obj, dict):
        raise DemosFormatError(line, None, f"expected a JSON object, got {type(obj).__name__}")

    def need(key: str, kinds: tuple[type, ...], what: str) -> Any:
        if key not in obj:
            raise DemosFormatError(line, key, "missing")
        value = obj[key]
        if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
            raise DemosFormatError(line, key, f"expected {what}, got {type(value).__name__}")
        return value

    episode_id = need("episode_id", (str,), "a string")
    game_id = need("game_id", (str,), "a string")
    player = need("player", (str,), "a string")
    source = need("source", (str,), "a string")
    if source not in SOURCES:
        raise DemosFormatError(line, "source", f"expected one of {list(SOURCES)}, got {source!r}")
    success = need("success", (bool,), "true or false")
    seed = need("seed", (int,), "an integer")
    if not 0 <= seed < 2**63:
        raise DemosFormatError(line, "seed", f"expected 0 <= seed < 2**63, got {seed}")
    raw_physics = need("physics", (dict,), "an object")
    try:
        physics = Physics.from_dict({k: v for k, v in raw_physics.items()})
    except (TypeError, ValueError) as exc:
        raise DemosFormatError(line, "physics", str(exc)) from None
    for key, value in physics.to_dict().items():
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise DemosFormatError(line, "physics", f"{key} must be a finite number, got {value!r}")
    arrays: dict[str, np.ndarray] = {}
    length: int | None = None
    for name in TRAJECTORY_FIELDS:
        values = need(name, (list,), "a list of numbers")
        if length is None:
            length = len(values)
            if length == 0:
                raise DemosFormatError(line, name, "an episode has at least one state")
        elif len(values) != length:
            raise DemosFormatError(line, name, f"has {len(values)} entries, 't' has {length}")
        for v in values:
            ok = isinstance(v, int) if name in _INT_FIELDS else isinstance(v, int | float)
            if isinstance(v, bool) or not ok or (isinstance(v, float) and not math.isfinite(v)):
                kind = "integers" if name in _INT_FIELDS else "finite numbers"
                raise DemosFormatError(line, name, f"expected {kind}, found {v!r}")
        arrays[name] = np.asarray(values, dtype=np.int64 if name in _INT_FIELDS else float)
    if not np.isin(arrays["flap"], (0, 1)).all():
        raise DemosFormatError(line, "flap", "entries must be 0 or 1")
    index = obj.get("episode_index", 0)
    complete = obj.get("complete", True)
    if isinstance(index, bool) or not isinstance(index, int) or index < 0:
        raise DemosFormatError(line, "episode_index", "expected a non-negative integer")
    if not isinstance(complete, bool):
        raise DemosFormatError(line, "complete", "expected true or false")
    return Demonstration(
        episode_id=episode_id,
        game_id=game_id,
        player=player,
        source=source,
        success=success,
        physics=physics,
        seed=seed,
        arrays=arrays,
        episode_index=index,
        complete=complete,
    )


def iter_lines(text: str) -> Iterator[tuple[int, str]]:
    """The non-blank lines with their 1-based numbers, so errors can name the line."""
    for number, raw in enumerate(text.splitlines(), start=1):
        if raw.strip():
            yield number, raw


def loads(text: str) -> list[Demonstration]:
    """All demonstrations of a JSON Lines text; blank lines are skipped, a bad line raises."""
    return [parse_line(raw, number) for number, raw in iter_lines(text)]


def read(path: str) -> list[Demonstration]:
    """Load a JSON Lines file written by :func:`write` (or exported by the server)."""
    with open(path, encoding="utf-8") as f:
        return loads(f.read())
