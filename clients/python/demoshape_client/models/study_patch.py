from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="StudyPatch")



@_attrs_define
class StudyPatch:
    """ 
        Attributes:
            open_ (bool | None | Unset):
            participant_cap (int | None | Unset):
            clear_cap (bool | Unset): true: no cap any more Default: False.
     """

    open_: bool | None | Unset = UNSET
    participant_cap: int | None | Unset = UNSET
    clear_cap: bool | Unset = False





    def to_dict(self) -> dict[str, Any]:
        open_: bool | None | Unset
        if isinstance(self.open_, Unset):
            open_ = UNSET
        else:
            open_ = self.open_

        participant_cap: int | None | Unset
        if isinstance(self.participant_cap, Unset):
            participant_cap = UNSET
        else:
            participant_cap = self.participant_cap

        clear_cap = self.clear_cap


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if open_ is not UNSET:
            field_dict["open"] = open_
        if participant_cap is not UNSET:
            field_dict["participant_cap"] = participant_cap
        if clear_cap is not UNSET:
            field_dict["clear_cap"] = clear_cap

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_open_(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        open_ = _parse_open_(d.pop("open", UNSET))


        def _parse_participant_cap(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        participant_cap = _parse_participant_cap(d.pop("participant_cap", UNSET))


        clear_cap = d.pop("clear_cap", UNSET)

        study_patch = cls(
            open_=open_,
            participant_cap=participant_cap,
            clear_cap=clear_cap,
        )

        return study_patch

