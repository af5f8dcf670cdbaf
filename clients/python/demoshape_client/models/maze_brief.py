from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="MazeBrief")



@_attrs_define
class MazeBrief:
    """ 
        Attributes:
            name (str):
            rows (int):
            cols (int):
            optimal_return (float | int):
            layout (list[str]):
     """

    name: str
    rows: int
    cols: int
    optimal_return: float | int
    layout: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        rows = self.rows

        cols = self.cols

        optimal_return: float | int
        optimal_return = self.optimal_return

        layout = self.layout




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "name": name,
            "rows": rows,
            "cols": cols,
            "optimal_return": optimal_return,
            "layout": layout,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        rows = d.pop("rows")

        cols = d.pop("cols")

        def _parse_optimal_return(data: object) -> float | int:
            return cast(float | int, data)

        optimal_return = _parse_optimal_return(d.pop("optimal_return"))


        layout = cast(list[str], d.pop("layout"))


        maze_brief = cls(
            name=name,
            rows=rows,
            cols=cols,
            optimal_return=optimal_return,
            layout=layout,
        )


        maze_brief.additional_properties = d
        return maze_brief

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
