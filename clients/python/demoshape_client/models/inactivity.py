from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Inactivity")



@_attrs_define
class Inactivity:
    """ When a participant counts as idle, and when that (or time) screens them out.

        Attributes:
            idle_seconds (int | Unset): no game running and no episode stored this long Default: 60.
            max_idle_strikes (int | None | Unset): idle stretches that screen out
            max_minutes (float | None | Unset): minutes after consent to meet the rule
     """

    idle_seconds: int | Unset = 60
    max_idle_strikes: int | None | Unset = UNSET
    max_minutes: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        idle_seconds = self.idle_seconds

        max_idle_strikes: int | None | Unset
        if isinstance(self.max_idle_strikes, Unset):
            max_idle_strikes = UNSET
        else:
            max_idle_strikes = self.max_idle_strikes

        max_minutes: float | None | Unset
        if isinstance(self.max_minutes, Unset):
            max_minutes = UNSET
        else:
            max_minutes = self.max_minutes


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if idle_seconds is not UNSET:
            field_dict["idle_seconds"] = idle_seconds
        if max_idle_strikes is not UNSET:
            field_dict["max_idle_strikes"] = max_idle_strikes
        if max_minutes is not UNSET:
            field_dict["max_minutes"] = max_minutes

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        idle_seconds = d.pop("idle_seconds", UNSET)

        def _parse_max_idle_strikes(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_idle_strikes = _parse_max_idle_strikes(d.pop("max_idle_strikes", UNSET))


        def _parse_max_minutes(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_minutes = _parse_max_minutes(d.pop("max_minutes", UNSET))


        inactivity = cls(
            idle_seconds=idle_seconds,
            max_idle_strikes=max_idle_strikes,
            max_minutes=max_minutes,
        )

        return inactivity

