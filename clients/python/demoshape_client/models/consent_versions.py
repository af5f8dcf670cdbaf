from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.consent_out import ConsentOut





T = TypeVar("T", bound="ConsentVersions")



@_attrs_define
class ConsentVersions:
    """ 
        Attributes:
            current (int):
            versions (list[ConsentOut]):
     """

    current: int
    versions: list[ConsentOut]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        current = self.current

        versions = []
        for versions_item_data in self.versions:
            versions_item = versions_item_data.to_dict()
            versions.append(versions_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "current": current,
            "versions": versions,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        d = dict(src_dict)
        current = d.pop("current")

        versions = []
        _versions = d.pop("versions")
        for versions_item_data in (_versions):
            versions_item = ConsentOut.from_dict(versions_item_data)



            versions.append(versions_item)


        consent_versions = cls(
            current=current,
            versions=versions,
        )


        consent_versions.additional_properties = d
        return consent_versions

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
