from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.completion_rule_combine import CompletionRuleCombine
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CompletionRule")



@_attrs_define
class CompletionRule:
    """ What completes a participant, counted by the server from their stored episodes and games.

        Attributes:
            min_successes (int | None | Unset): successful episodes (tubes passed)
            min_play_minutes (float | None | Unset): minutes of stored play
            combine (CompletionRuleCombine | Unset): all: every part must hold; any: one is enough Default:
                CompletionRuleCombine.ALL.
     """

    min_successes: int | None | Unset = UNSET
    min_play_minutes: float | None | Unset = UNSET
    combine: CompletionRuleCombine | Unset = CompletionRuleCombine.ALL





    def to_dict(self) -> dict[str, Any]:
        min_successes: int | None | Unset
        if isinstance(self.min_successes, Unset):
            min_successes = UNSET
        else:
            min_successes = self.min_successes

        min_play_minutes: float | None | Unset
        if isinstance(self.min_play_minutes, Unset):
            min_play_minutes = UNSET
        else:
            min_play_minutes = self.min_play_minutes

        combine: str | Unset = UNSET
        if not isinstance(self.combine, Unset):
            combine = self.combine.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if min_successes is not UNSET:
            field_dict["min_successes"] = min_successes
        if min_play_minutes is not UNSET:
            field_dict["min_play_minutes"] = min_play_minutes
        if combine is not UNSET:
            field_dict["combine"] = combine

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_min_successes(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        min_successes = _parse_min_successes(d.pop("min_successes", UNSET))


        def _parse_min_play_minutes(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_play_minutes = _parse_min_play_minutes(d.pop("min_play_minutes", UNSET))


        _combine = d.pop("combine", UNSET)
        combine: CompletionRuleCombine | Unset
        if isinstance(_combine,  Unset):
            combine = UNSET
        else:
            combine = CompletionRuleCombine(_combine)




        completion_rule = cls(
            min_successes=min_successes,
            min_play_minutes=min_play_minutes,
            combine=combine,
        )

        return completion_rule

