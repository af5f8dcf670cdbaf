from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.replay_out_source import ReplayOutSource
from typing import cast

if TYPE_CHECKING:
  from ..models.replay_episode import ReplayEpisode
  from ..models.replay_out_physics import ReplayOutPhysics





T = TypeVar("T", bound="ReplayOut")



@_attrs_define
class ReplayOut:
    """ 
        Attributes:
            game_id (str):
            player (str):
            source (ReplayOutSource):
            seed (int):
            physics (ReplayOutPhysics):
            flap_ticks (list[int]):
            n_ticks (int):
            status (str):
            end_reason (None | str):
            beacons (list[list[float | int]]):
            distance_unit (float | int):
            episodes (list[ReplayEpisode]):
     """

    game_id: str
    player: str
    source: ReplayOutSource
    seed: int
    physics: ReplayOutPhysics
    flap_ticks: list[int]
    n_ticks: int
    status: str
    end_reason: None | str
    beacons: list[list[float | int]]
    distance_unit: float | int
    episodes: list[ReplayEpisode]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.replay_episode import ReplayEpisode # noqa: PLC0415
        from ..models.replay_out_physics import ReplayOutPhysics # noqa: PLC0415
        game_id = self.game_id

        player = self.player

        source = self.source.value

        seed = self.seed

        physics = self.physics.to_dict()

        flap_ticks = self.flap_ticks



        n_ticks = self.n_ticks

        status = self.status

        end_reason: None | str
        end_reason = self.end_reason

        beacons = []
        for beacons_item_data in self.beacons:
            beacons_item = []
            for beacons_item_item_data in beacons_item_data:
                beacons_item_item: float | int
                beacons_item_item = beacons_item_item_data
                beacons_item.append(beacons_item_item)


            beacons.append(beacons_item)



        distance_unit: float | int
        distance_unit = self.distance_unit

        episodes = []
        for episodes_item_data in self.episodes:
            episodes_item = episodes_item_data.to_dict()
            episodes.append(episodes_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "game_id": game_id,
            "player": player,
            "source": source,
            "seed": seed,
            "physics": physics,
            "flap_ticks": flap_ticks,
            "n_ticks": n_ticks,
            "status": status,
            "end_reason": end_reason,
            "beacons": beacons,
            "distance_unit": distance_unit,
            "episodes": episodes,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.replay_episode import ReplayEpisode # noqa: PLC0415
        from ..models.replay_out_physics import ReplayOutPhysics # noqa: PLC0415
        d = dict(src_dict)
        game_id = d.pop("game_id")

        player = d.pop("player")

        source = ReplayOutSource(d.pop("source"))




        seed = d.pop("seed")

        physics = ReplayOutPhysics.from_dict(d.pop("physics"))




        flap_ticks = cast(list[int], d.pop("flap_ticks"))


        n_ticks = d.pop("n_ticks")

        status = d.pop("status")

        def _parse_end_reason(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        end_reason = _parse_end_reason(d.pop("end_reason"))


        beacons = []
        _beacons = d.pop("beacons")
        for beacons_item_data in (_beacons):
            beacons_item = []
            _beacons_item = beacons_item_data
            for beacons_item_item_data in (_beacons_item):
                def _parse_beacons_item_item(data: object) -> float | int:
                    return cast(float | int, data)

                beacons_item_item = _parse_beacons_item_item(beacons_item_item_data)

                beacons_item.append(beacons_item_item)

            beacons.append(beacons_item)


        def _parse_distance_unit(data: object) -> float | int:
            return cast(float | int, data)

        distance_unit = _parse_distance_unit(d.pop("distance_unit"))


        episodes = []
        _episodes = d.pop("episodes")
        for episodes_item_data in (_episodes):
            episodes_item = ReplayEpisode.from_dict(episodes_item_data)



            episodes.append(episodes_item)


        replay_out = cls(
            game_id=game_id,
            player=player,
            source=source,
            seed=seed,
            physics=physics,
            flap_ticks=flap_ticks,
            n_ticks=n_ticks,
            status=status,
            end_reason=end_reason,
            beacons=beacons,
            distance_unit=distance_unit,
            episodes=episodes,
        )


        replay_out.additional_properties = d
        return replay_out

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
