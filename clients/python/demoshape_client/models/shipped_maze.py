from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ShippedMaze")



@_attrs_define
class ShippedMaze:
    """ 
        Attributes:
            name (str):
            rows (int):
            cols (int):
            optimal_return (float):
            layout (str):
     """

    name: str
    rows: int
    cols: int
    optimal_return: float
    layout: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        rows = self.rows

        cols = self.cols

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

        optimal_return = d.pop("optimal_return")

        layout = d.pop("layout")

        shipped_maze = cls(
            name=name,
            rows=rows,
            cols=cols,
            optimal_return=optimal_return,
            layout=layout,
        )


        shipped_maze.additional_properties = d
        return shipped_maze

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
