from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ByPlayerId")



@_attrs_define
class ByPlayerId:
    """ 
        Attributes:
            player_id (int):
     """

    player_id: int





    def to_dict(self) -> dict[str, Any]:
        player_id = self.player_id


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "player_id": player_id,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        player_id = d.pop("player_id")

        by_player_id = cls(
            player_id=player_id,
        )

        return by_player_id

