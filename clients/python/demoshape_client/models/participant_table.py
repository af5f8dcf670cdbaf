from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.participant_row import ParticipantRow
  from ..models.participant_table_counts import ParticipantTableCounts





T = TypeVar("T", bound="ParticipantTable")



@_attrs_define
class ParticipantTable:
    """ 
        Attributes:
            study (str):
            counts (ParticipantTableCounts):
            hashed (bool):
            items (list[ParticipantRow]):
     """

    study: str
    counts: ParticipantTableCounts
    hashed: bool
    items: list[ParticipantRow]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.participant_row import ParticipantRow # noqa: PLC0415
        from ..models.participant_table_counts import ParticipantTableCounts # noqa: PLC0415
        study = self.study

        counts = self.counts.to_dict()

        hashed = self.hashed

        items = []
        for items_item_data in self.items:
            items_item = items_item_data.to_dict()
            items.append(items_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "study": study,
            "counts": counts,
            "hashed": hashed,
            "items": items,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.participant_row import ParticipantRow # noqa: PLC0415
        from ..models.participant_table_counts import ParticipantTableCounts # noqa: PLC0415
        d = dict(src_dict)
        study = d.pop("study")

        counts = ParticipantTableCounts.from_dict(d.pop("counts"))




        hashed = d.pop("hashed")

        items = []
        _items = d.pop("items")
        for items_item_data in (_items):
            items_item = ParticipantRow.from_dict(items_item_data)



            items.append(items_item)


        participant_table = cls(
            study=study,
            counts=counts,
            hashed=hashed,
            items=items,
        )


        participant_table.additional_properties = d
        return participant_table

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
