from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.health_out_frames_via import HealthOutFramesVia
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.tick_ms import TickMs





T = TypeVar("T", bound="HealthOut")



@_attrs_define
class HealthOut:
    """ 
        Attributes:
            status (Literal['ok']):
            database (str): sqlite or postgresql
            tick_rate (float):
            live_games (int):
            sockets (int):
            ticks (int):
            episodes_finished (int):
            episodes_stored (int):
            writes_pending (int):
            writes_failed (int):
            tick_ms (TickMs): The ticker's own work per tick (ms) over the last 10,000 ticks; null before the first tick.
            tick_late_ms (TickMs): The ticker's own work per tick (ms) over the last 10,000 ticks; null before the first
                tick.
            frames_via (HealthOutFramesVia): how the last play socket's frames are written (server/play/ws_protocol.py);
                none: no socket yet
            slow_sockets_dropped (int): play sockets dropped because their client stopped reading
            instance (str): which process answered: DEMOSHAPE_INSTANCE / serve --instance
            pid (int): that process's id
            host (str): the machine (or container) it runs on
     """

    status: Literal['ok']
    database: str
    tick_rate: float
    live_games: int
    sockets: int
    ticks: int
    episodes_finished: int
    episodes_stored: int
    writes_pending: int
    writes_failed: int
    tick_ms: TickMs
    tick_late_ms: TickMs
    frames_via: HealthOutFramesVia
    slow_sockets_dropped: int
    instance: str
    pid: int
    host: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.tick_ms import TickMs # noqa: PLC0415
        status = self.status

        database = self.database

        tick_rate = self.tick_rate

        live_games = self.live_games

        sockets = self.sockets

        ticks = self.ticks

        episodes_finished = self.episodes_finished

        episodes_stored = self.episodes_stored

        writes_pending = self.writes_pending

        writes_failed = self.writes_failed

        tick_ms = self.tick_ms.to_dict()

        tick_late_ms = self.tick_late_ms.to_dict()

        frames_via = self.frames_via.value

        slow_sockets_dropped = self.slow_sockets_dropped

        instance = self.instance

        pid = self.pid

        host = self.host


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "status": status,
            "database": database,
            "tick_rate": tick_rate,
            "live_games": live_games,
            "sockets": sockets,
            "ticks": ticks,
            "episodes_finished": episodes_finished,
            "episodes_stored": episodes_stored,
            "writes_pending": writes_pending,
            "writes_failed": writes_failed,
            "tick_ms": tick_ms,
            "tick_late_ms": tick_late_ms,
            "frames_via": frames_via,
            "slow_sockets_dropped": slow_sockets_dropped,
            "instance": instance,
            "pid": pid,
            "host": host,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tick_ms import TickMs # noqa: PLC0415
        d = dict(src_dict)
        status = cast(Literal['ok'] , d.pop("status"))
        if status != 'ok':
            raise ValueError(f"status must match const 'ok', got '{status}'")

        database = d.pop("database")

        tick_rate = d.pop("tick_rate")

        live_games = d.pop("live_games")

        sockets = d.pop("sockets")

        ticks = d.pop("ticks")

        episodes_finished = d.pop("episodes_finished")

        episodes_stored = d.pop("episodes_stored")

        writes_pending = d.pop("writes_pending")

        writes_failed = d.pop("writes_failed")

        tick_ms = TickMs.from_dict(d.pop("tick_ms"))




        tick_late_ms = TickMs.from_dict(d.pop("tick_late_ms"))




        frames_via = HealthOutFramesVia(d.pop("frames_via"))




        slow_sockets_dropped = d.pop("slow_sockets_dropped")

        instance = d.pop("instance")

        pid = d.pop("pid")

        host = d.pop("host")

        health_out = cls(
            status=status,
            database=database,
            tick_rate=tick_rate,
            live_games=live_games,
            sockets=sockets,
            ticks=ticks,
            episodes_finished=episodes_finished,
            episodes_stored=episodes_stored,
            writes_pending=writes_pending,
            writes_failed=writes_failed,
            tick_ms=tick_ms,
            tick_late_ms=tick_late_ms,
            frames_via=frames_via,
            slow_sockets_dropped=slow_sockets_dropped,
            instance=instance,
            pid=pid,
            host=host,
        )


        health_out.additional_properties = d
        return health_out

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
