from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.label_out_target import LabelOutTarget
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="LabelOut")



@_attrs_define
class LabelOut:
    """ 
        Attributes:
            target (LabelOutTarget):
            game_id (str):
            episode_id (None | str): <game_id>:<index>; null for a game's label
            excluded (bool | None):
            quality (None | str):
            reason (str):
            updated_at (None | str):
            audit_id (int | None | Unset): the audit entry this change wrote (PUT only)
     """

    target: LabelOutTarget
    game_id: str
    episode_id: None | str
    excluded: bool | None
    quality: None | str
    reason: str
    updated_at: None | str
    audit_id: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        target = self.target.value

        game_id = self.game_id

        episode_id: None | str
        episode_id = self.episode_id

        excluded: bool | None
        excluded = self.excluded

        quality: None | str
        quality = self.quality

        reason = self.reason

        updated_at: None | str
        updated_at = self.updated_at

        audit_id: int | None | Unset
        if isinstance(self.audit_id, Unset):
            audit_id = UNSET
        else:
            audit_id = self.audit_id


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "target": target,
            "game_id": game_id,
            "episode_id": episode_id,
            "excluded": excluded,
            "quality": quality,
            "reason": reason,
            "updated_at": updated_at,
        })
        if audit_id is not UNSET:
            field_dict["audit_id"] = audit_id

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        target = LabelOutTarget(d.pop("target"))




        game_id = d.pop("game_id")

        def _parse_episode_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        episode_id = _parse_episode_id(d.pop("episode_id"))


        def _parse_excluded(data: object) -> bool | None:
            if data is None:
                return data
            return cast(bool | None, data)

        excluded = _parse_excluded(d.pop("excluded"))


        def _parse_quality(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        quality = _parse_quality(d.pop("quality"))


        reason = d.pop("reason")

        def _parse_updated_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        updated_at = _parse_updated_at(d.pop("updated_at"))


        def _parse_audit_id(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        audit_id = _parse_audit_id(d.pop("audit_id", UNSET))


        label_out = cls(
            target=target,
            game_id=game_id,
            episode_id=episode_id,
            excluded=excluded,
            quality=quality,
            reason=reason,
            updated_at=updated_at,
            audit_id=audit_id,
        )


        label_out.additional_properties = d
        return label_out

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
