from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="PlaySessionOut")



@_attrs_define
class PlaySessionOut:
    """ 
        Attributes:
            session_id (str):
            token (str): Opens /api/play?v=2&session=<id>&token=<token>; shown only once
            player (str):
            source (str):
            play_path (str):
            tick_rate (float):
     """

    session_id: str
    token: str
    player: str
    source: str
    play_path: str
    tick_rate: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        session_id = self.session_id

        token = self.token

        player = self.player

        source = self.source

        play_path = self.play_path

        tick_rate = self.tick_rate


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "session_id": session_id,
            "token": token,
            "player": player,
            "source": source,
            "play_path": play_path,
            "tick_rate": tick_rate,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        session_id = d.pop("session_id")

        token = d.pop("token")

        player = d.pop("player")

        source = d.pop("source")

        play_path = d.pop("play_path")

        tick_rate = d.pop("tick_rate")

        play_session_out = cls(
            session_id=session_id,
            token=token,
            player=player,
            source=source,
            play_path=play_path,
            tick_rate=tick_rate,
        )


        play_session_out.additional_properties = d
        return play_session_out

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
