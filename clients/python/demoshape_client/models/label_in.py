from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.label_in_quality_type_0 import LabelInQualityType0
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="LabelIn")



@_attrs_define
class LabelIn:
    """ 
        Attributes:
            excluded (bool | None | Unset): true: exclude from new analyses; false: include; null: unset
            quality (LabelInQualityType0 | None | Unset): good, ok or poor; null: unset
            reason (str | Unset): free text, shown in the audit log Default: ''.
     """

    excluded: bool | None | Unset = UNSET
    quality: LabelInQualityType0 | None | Unset = UNSET
    reason: str | Unset = ''





    def to_dict(self) -> dict[str, Any]:
        excluded: bool | None | Unset
        if isinstance(self.excluded, Unset):
            excluded = UNSET
        else:
            excluded = self.excluded

        quality: None | str | Unset
        if isinstance(self.quality, Unset):
            quality = UNSET
        elif isinstance(self.quality, LabelInQualityType0):
            quality = self.quality.value
        else:
            quality = self.quality

        reason = self.reason


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if excluded is not UNSET:
            field_dict["excluded"] = excluded
        if quality is not UNSET:
            field_dict["quality"] = quality
        if reason is not UNSET:
            field_dict["reason"] = reason

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_excluded(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        excluded = _parse_excluded(d.pop("excluded", UNSET))


        def _parse_quality(data: object) -> LabelInQualityType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                quality_type_0 = LabelInQualityType0(data)



                return quality_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LabelInQualityType0 | None | Unset, data)

        quality = _parse_quality(d.pop("quality", UNSET))


        reason = d.pop("reason", UNSET)

        label_in = cls(
            excluded=excluded,
            quality=quality,
            reason=reason,
        )

        return label_in

