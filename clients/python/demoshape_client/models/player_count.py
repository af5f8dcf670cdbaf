from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.player_count_source import PlayerCountSource






T = TypeVar("T", bound="PlayerCount")



@_attrs_define
class PlayerCount:
    """ 
        Attributes:
            player (str):
            source (PlayerCountSource):
            episodes (int):
            successful (int):
     """

    player: str
    source: PlayerCountSource
    episodes: int
    successful: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        player = self.player

        source = self.source.value

        episodes = self.episodes

        successful = self.successful


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "player": player,
            "source": source,
            "episodes": episodes,
            "successful": successful,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        player = d.pop("player")

        source = PlayerCountSource(d.pop("source"))




        episodes = d.pop("episodes")

        successful = d.pop("successful")

        player_count = cls(
            player=player,
            source=source,
            episodes=episodes,
            successful=successful,
        )


        player_count.additional_properties = d
        return player_count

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
