from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.audit_out_after_type_0 import AuditOutAfterType0
  from ..models.audit_out_before_type_0 import AuditOutBeforeType0





T = TypeVar("T", bound="AuditOut")



@_attrs_define
class AuditOut:
    """ 
        Attributes:
            id (int):
            at (None | str):
            actor (str):
            action (str):
            target (str):
            before (AuditOutBeforeType0 | None):
            after (AuditOutAfterType0 | None):
     """

    id: int
    at: None | str
    actor: str
    action: str
    target: str
    before: AuditOutBeforeType0 | None
    after: AuditOutAfterType0 | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.audit_out_after_type_0 import AuditOutAfterType0 # noqa: PLC0415
        from ..models.audit_out_before_type_0 import AuditOutBeforeType0 # noqa: PLC0415
        id = self.id

        at: None | str
        at = self.at

        actor = self.actor

        action = self.action

        target = self.target

        before: dict[str, Any] | None
        if isinstance(self.before, AuditOutBeforeType0):
            before = self.before.to_dict()
        else:
            before = self.before

        after: dict[str, Any] | None
        if isinstance(self.after, AuditOutAfterType0):
            after = self.after.to_dict()
        else:
            after = self.after


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "at": at,
            "actor": actor,
            "action": action,
            "target": target,
            "before": before,
            "after": after,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.audit_out_after_type_0 import AuditOutAfterType0 # noqa: PLC0415
        from ..models.audit_out_before_type_0 import AuditOutBeforeType0 # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        def _parse_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        at = _parse_at(d.pop("at"))


        actor = d.pop("actor")

        action = d.pop("action")

        target = d.pop("target")

        def _parse_before(data: object) -> AuditOutBeforeType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                before_type_0 = AuditOutBeforeType0.from_dict(data)



                return before_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AuditOutBeforeType0 | None, data)

        before = _parse_before(d.pop("before"))


        def _parse_after(data: object) -> AuditOutAfterType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                after_type_0 = AuditOutAfterType0.from_dict(data)



                return after_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AuditOutAfterType0 | None, data)

        after = _parse_after(d.pop("after"))


        audit_out = cls(
            id=id,
            at=at,
            actor=actor,
            action=action,
            target=target,
            before=before,
            after=after,
        )


        audit_out.additional_properties = d
        return audit_out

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
