from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ByPlayerName")



@_attrs_define
class ByPlayerName:
    """ 
        Attributes:
            player (str): every player of this name
     """

    player: str





    def to_dict(self) -> dict[str, Any]:
        player = self.player


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "player": player,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        player = d.pop("player")

        by_player_name = cls(
            player=player,
        )

        return by_player_name

