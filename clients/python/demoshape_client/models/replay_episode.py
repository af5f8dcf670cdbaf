from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.replay_episode_trajectory import ReplayEpisodeTrajectory





T = TypeVar("T", bound="ReplayEpisode")



@_attrs_define
class ReplayEpisode:
    """ 
        Attributes:
            episode_id (str):
            index (int):
            success (bool):
            complete (bool):
            window_middle (float | int):
            start_tick (int):
            length (int):
            trajectory (ReplayEpisodeTrajectory):
     """

    episode_id: str
    index: int
    success: bool
    complete: bool
    window_middle: float | int
    start_tick: int
    length: int
    trajectory: ReplayEpisodeTrajectory
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.replay_episode_trajectory import ReplayEpisodeTrajectory # noqa: PLC0415
        episode_id = self.episode_id

        index = self.index

        success = self.success

        complete = self.complete

        window_middle: float | int
        window_middle = self.window_middle

        start_tick = self.start_tick

        length = self.length

        trajectory = self.trajectory.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "episode_id": episode_id,
            "index": index,
            "success": success,
            "complete": complete,
            "window_middle": window_middle,
            "start_tick": start_tick,
            "length": length,
            "trajectory": trajectory,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.replay_episode_trajectory import ReplayEpisodeTrajectory # noqa: PLC0415
        d = dict(src_dict)
        episode_id = d.pop("episode_id")

        index = d.pop("index")

        success = d.pop("success")

        complete = d.pop("complete")

        def _parse_window_middle(data: object) -> float | int:
            return cast(float | int, data)

        window_middle = _parse_window_middle(d.pop("window_middle"))


        start_tick = d.pop("start_tick")

        length = d.pop("length")

        trajectory = ReplayEpisodeTrajectory.from_dict(d.pop("trajectory"))




        replay_episode = cls(
            episode_id=episode_id,
            index=index,
            success=success,
            complete=complete,
            window_middle=window_middle,
            start_tick=start_tick,
            length=length,
            trajectory=trajectory,
        )


        replay_episode.additional_properties = d
        return replay_episode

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
