from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="RuleOut")



@_attrs_define
class RuleOut:
    """ 
        Attributes:
            min_successes (int | None):
            min_play_minutes (float | None):
            combine (str):
     """

    min_successes: int | None
    min_play_minutes: float | None
    combine: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        min_successes: int | None
        min_successes = self.min_successes

        min_play_minutes: float | None
        min_play_minutes = self.min_play_minutes

        combine = self.combine


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "min_successes": min_successes,
            "min_play_minutes": min_play_minutes,
            "combine": combine,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_min_successes(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        min_successes = _parse_min_successes(d.pop("min_successes"))


        def _parse_min_play_minutes(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        min_play_minutes = _parse_min_play_minutes(d.pop("min_play_minutes"))


        combine = d.pop("combine")

        rule_out = cls(
            min_successes=min_successes,
            min_play_minutes=min_play_minutes,
            combine=combine,
        )


        rule_out.additional_properties = d
        return rule_out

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
