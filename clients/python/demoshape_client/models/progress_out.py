from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ProgressOut")



@_attrs_define
class ProgressOut:
    """ 
        Attributes:
            games (int):
            episodes (int):
            successes (int):
            play_seconds (float):
            fraction (float): 0..1 towards the completion rule (1: met)
     """

    games: int
    episodes: int
    successes: int
    play_seconds: float
    fraction: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        games = self.games

        episodes = self.episodes

        successes = self.successes

        play_seconds = self.play_seconds

        fraction = self.fraction


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "games": games,
            "episodes": episodes,
            "successes": successes,
            "play_seconds": play_seconds,
            "fraction": fraction,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        games = d.pop("games")

        episodes = d.pop("episodes")

        successes = d.pop("successes")

        play_seconds = d.pop("play_seconds")

        fraction = d.pop("fraction")

        progress_out = cls(
            games=games,
            episodes=episodes,
            successes=successes,
            play_seconds=play_seconds,
            fraction=fraction,
        )


        progress_out.additional_properties = d
        return progress_out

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
