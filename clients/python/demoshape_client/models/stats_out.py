from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.stats_out_by_source import StatsOutBySource





T = TypeVar("T", bound="StatsOut")



@_attrs_define
class StatsOut:
    """ 
        Attributes:
            players (int):
            sessions (int):
            games (int):
            episodes (int):
            successful_episodes (int):
            success_rate (float | None): null before the first episode
            by_source (StatsOutBySource):
     """

    players: int
    sessions: int
    games: int
    episodes: int
    successful_episodes: int
    success_rate: float | None
    by_source: StatsOutBySource
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.stats_out_by_source import StatsOutBySource # noqa: PLC0415
        players = self.players

        sessions = self.sessions

        games = self.games

        episodes = self.episodes

        successful_episodes = self.successful_episodes

        success_rate: float | None
        success_rate = self.success_rate

        by_source = self.by_source.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "players": players,
            "sessions": sessions,
            "games": games,
            "episodes": episodes,
            "successful_episodes": successful_episodes,
            "success_rate": success_rate,
            "by_source": by_source,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.stats_out_by_source import StatsOutBySource # noqa: PLC0415
        d = dict(src_dict)
        players = d.pop("players")

        sessions = d.pop("sessions")

        games = d.pop("games")

        episodes = d.pop("episodes")

        successful_episodes = d.pop("successful_episodes")

        def _parse_success_rate(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        success_rate = _parse_success_rate(d.pop("success_rate"))


        by_source = StatsOutBySource.from_dict(d.pop("by_source"))




        stats_out = cls(
            players=players,
            sessions=sessions,
            games=games,
            episodes=episodes,
            successful_episodes=successful_episodes,
            success_rate=success_rate,
            by_source=by_source,
        )


        stats_out.additional_properties = d
        return stats_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
