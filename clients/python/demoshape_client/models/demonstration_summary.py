from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.demonstration_summary_source import DemonstrationSummarySource
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.label_state import LabelState





T = TypeVar("T", bound="DemonstrationSummary")



@_attrs_define
class DemonstrationSummary:
    """ A stored episode without its trajectory.

        Attributes:
            episode_id (str): <game_id>:<index>
            game_id (str):
            episode_index (int):
            player (str):
            source (DemonstrationSummarySource):
            success (bool):
            complete (bool):
            length (int):
            start_tick (int):
            window_middle (float):
            created_at (None | str): ISO 8601
            label (LabelState | None | Unset): researchers only; null for a session token
     """

    episode_id: str
    game_id: str
    episode_index: int
    player: str
    source: DemonstrationSummarySource
    success: bool
    complete: bool
    length: int
    start_tick: int
    window_middle: float
    created_at: None | str
    label: LabelState | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.label_state import LabelState # noqa: PLC0415
        episode_id = self.episode_id

        game_id = self.game_id

        episode_index = self.episode_index

        player = self.player

        source = self.source.value

        success = self.success

        complete = self.complete

        length = self.length

        start_tick = self.start_tick

        window_middle = self.window_middle

        created_at: None | str
        created_at = self.created_at

        label: dict[str, Any] | None | Unset
        if isinstance(self.label, Unset):
            label = UNSET
        elif isinstance(self.label, LabelState):
            label = self.label.to_dict()
        else:
            label = self.label


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "episode_id": episode_id,
            "game_id": game_id,
            "episode_index": episode_index,
            "player": player,
            "source": source,
            "success": success,
            "complete": complete,
            "length": length,
            "start_tick": start_tick,
            "window_middle": window_middle,
            "created_at": created_at,
        })
        if label is not UNSET:
            field_dict["label"] = label

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.label_state import LabelState # noqa: PLC0415
        d = dict(src_dict)
        episode_id = d.pop("episode_id")

        game_id = d.pop("game_id")

        episode_index = d.pop("episode_index")

        player = d.pop("player")

        source = DemonstrationSummarySource(d.pop("source"))




        success = d.pop("success")

        complete = d.pop("complete")

        length = d.pop("length")

        start_tick = d.pop("start_tick")

        window_middle = d.pop("window_middle")

        def _parse_created_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        created_at = _parse_created_at(d.pop("created_at"))


        def _parse_label(data: object) -> LabelState | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                label_type_0 = LabelState.from_dict(data)



                return label_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LabelState | None | Unset, data)

        label = _parse_label(d.pop("label", UNSET))


        demonstration_summary = cls(
            episode_id=episode_id,
            game_id=game_id,
            episode_index=episode_index,
            player=player,
            source=source,
            success=success,
            complete=complete,
            length=length,
            start_tick=start_tick,
            window_middle=window_middle,
            created_at=created_at,
            label=label,
        )


        demonstration_summary.additional_properties = d
        return demonstration_summary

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
