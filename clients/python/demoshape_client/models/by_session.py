from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="BySession")



@_attrs_define
class BySession:
    """ 
        Attributes:
            session_id (str):
     """

    session_id: str





    def to_dict(self) -> dict[str, Any]:
        session_id = self.session_id


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "session_id": session_id,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        session_id = d.pop("session_id")

        by_session = cls(
            session_id=session_id,
        )

        return by_session

