from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.game_out_source import GameOutSource
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.game_out_meta_type_0 import GameOutMetaType0
  from ..models.game_out_physics import GameOutPhysics





T = TypeVar("T", bound="GameOut")



@_attrs_define
class GameOut:
    """ A game's seed, physics, input log and how it ended.

        Attributes:
            game_id (str):
            session_id (None | str):
            source (GameOutSource):
            seed (int):
            physics (GameOutPhysics):
            flap_ticks (list[int]):
            n_ticks (int):
            status (str):
            end_reason (None | str):
            episodes (int):
            started_at (None | str): ISO 8601
            ended_at (None | str): ISO 8601
            meta (GameOutMetaType0 | None | Unset): How it was played (protocol v2: window, late flaps, rewinds, the
                client's counts)
     """

    game_id: str
    session_id: None | str
    source: GameOutSource
    seed: int
    physics: GameOutPhysics
    flap_ticks: list[int]
    n_ticks: int
    status: str
    end_reason: None | str
    episodes: int
    started_at: None | str
    ended_at: None | str
    meta: GameOutMetaType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.game_out_meta_type_0 import GameOutMetaType0 # noqa: PLC0415
        from ..models.game_out_physics import GameOutPhysics # noqa: PLC0415
        game_id = self.game_id

        session_id: None | str
        session_id = self.session_id

        source = self.source.value

        seed = self.seed

        physics = self.physics.to_dict()

        flap_ticks = self.flap_ticks



        n_ticks = self.n_ticks

        status = self.status

        end_reason: None | str
        end_reason = self.end_reason

        episodes = self.episodes

        started_at: None | str
        started_at = self.started_at

        ended_at: None | str
        ended_at = self.ended_at

        meta: dict[str, Any] | None | Unset
        if isinstance(self.meta, Unset):
            meta = UNSET
        elif isinstance(self.meta, GameOutMetaType0):
            meta = self.meta.to_dict()
        else:
            meta = self.meta


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "game_id": game_id,
            "session_id": session_id,
            "source": source,
            "seed": seed,
            "physics": physics,
            "flap_ticks": flap_ticks,
            "n_ticks": n_ticks,
            "status": status,
            "end_reason": end_reason,
            "episodes": episodes,
            "started_at": started_at,
            "ended_at": ended_at,
        })
        if meta is not UNSET:
            field_dict["meta"] = meta

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.game_out_meta_type_0 import GameOutMetaType0 # noqa: PLC0415
        from ..models.game_out_physics import GameOutPhysics # noqa: PLC0415
        d = dict(src_dict)
        game_id = d.pop("game_id")

        def _parse_session_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        session_id = _parse_session_id(d.pop("session_id"))


        source = GameOutSource(d.pop("source"))




        seed = d.pop("seed")

        physics = GameOutPhysics.from_dict(d.pop("physics"))




        flap_ticks = cast(list[int], d.pop("flap_ticks"))


        n_ticks = d.pop("n_ticks")

        status = d.pop("status")

        def _parse_end_reason(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        end_reason = _parse_end_reason(d.pop("end_reason"))


        episodes = d.pop("episodes")

        def _parse_started_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        started_at = _parse_started_at(d.pop("started_at"))


        def _parse_ended_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        ended_at = _parse_ended_at(d.pop("ended_at"))


        def _parse_meta(data: object) -> GameOutMetaType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                meta_type_0 = GameOutMetaType0.from_dict(data)



                return meta_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GameOutMetaType0 | None | Unset, data)

        meta = _parse_meta(d.pop("meta", UNSET))


        game_out = cls(
            game_id=game_id,
            session_id=session_id,
            source=source,
            seed=seed,
            physics=physics,
            flap_ticks=flap_ticks,
            n_ticks=n_ticks,
            status=status,
            end_reason=end_reason,
            episodes=episodes,
            started_at=started_at,
            ended_at=ended_at,
            meta=meta,
        )


        game_out.additional_properties = d
        return game_out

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
