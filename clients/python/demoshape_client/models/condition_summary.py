from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ConditionSummary")



@_attrs_define
class ConditionSummary:
    """ 
        Attributes:
            name (str):
            kind (str):
            demos (int | None):
            radius (float | int | None):
            runs (int):
            episodes (int):
            first (float | int | None):
            last (float | int | None):
            total_return (float | int | None):
            settle_episode (int | None):
            greedy_optimal (int):
            better (int):
            worse (int):
            has_initial_value (bool):
     """

    name: str
    kind: str
    demos: int | None
    radius: float | int | None
    runs: int
    episodes: int
    first: float | int | None
    last: float | int | None
    total_return: float | int | None
    settle_episode: int | None
    greedy_optimal: int
    better: int
    worse: int
    has_initial_value: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        kind = self.kind

        demos: int | None
        demos = self.demos

        radius: float | int | None
        radius = self.radius

        runs = self.runs

        episodes = self.episodes

        first: float | int | None
        first = self.first

        last: float | int | None
        last = self.last

        total_return: float | int | None
        total_return = self.total_return

        settle_episode: int | None
        settle_episode = self.settle_episode

        greedy_optimal = self.greedy_optimal

        better = self.better

        worse = self.worse

        has_initial_value = self.has_initial_value


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "name": name,
            "kind": kind,
            "demos": demos,
            "radius": radius,
            "runs": runs,
            "episodes": episodes,
            "first": first,
            "last": last,
            "total_return": total_return,
            "settle_episode": settle_episode,
            "greedy_optimal": greedy_optimal,
            "better": better,
            "worse": worse,
            "has_initial_value": has_initial_value,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        kind = d.pop("kind")

        def _parse_demos(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        demos = _parse_demos(d.pop("demos"))


        def _parse_radius(data: object) -> float | int | None:
            if data is None:
                return data
            return cast(float | int | None, data)

        radius = _parse_radius(d.pop("radius"))


        runs = d.pop("runs")

        episodes = d.pop("episodes")

        def _parse_first(data: object) -> float | int | None:
            if data is None:
                return data
            return cast(float | int | None, data)

        first = _parse_first(d.pop("first"))


        def _parse_last(data: object) -> float | int | None:
            if data is None:
                return data
            return cast(float | int | None, data)

        last = _parse_last(d.pop("last"))


        def _parse_total_return(data: object) -> float | int | None:
            if data is None:
                return data
            return cast(float | int | None, data)

        total_return = _parse_total_return(d.pop("total_return"))


        def _parse_settle_episode(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        settle_episode = _parse_settle_episode(d.pop("settle_episode"))


        greedy_optimal = d.pop("greedy_optimal")

        better = d.pop("better")

        worse = d.pop("worse")

        has_initial_value = d.pop("has_initial_value")

        condition_summary = cls(
            name=name,
            kind=kind,
            demos=demos,
            radius=radius,
            runs=runs,
            episodes=episodes,
            first=first,
            last=last,
            total_return=total_return,
            settle_episode=settle_episode,
            greedy_optimal=greedy_optimal,
            better=better,
            worse=worse,
            has_initial_value=has_initial_value,
        )


        condition_summary.additional_properties = d
        return condition_summary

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
