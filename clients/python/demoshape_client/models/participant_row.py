from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="ParticipantRow")



@_attrs_define
class ParticipantRow:
    """ 
        Attributes:
            participant_id (str):
            panel (str): the panel id's SHA-256 prefix, or the id itself with reveal=true
            status (str):
            consent_version (int):
            consented_at (None | str):
            completed_at (None | str):
            seconds_to_complete (float | None):
            screen_out_reason (None | str):
            idle_strikes (int):
            games (int):
            episodes (int):
            successes (int):
            play_seconds (float):
            outcomes (list[int]): success (1/0) of each stored episode, oldest first
     """

    participant_id: str
    panel: str
    status: str
    consent_version: int
    consented_at: None | str
    completed_at: None | str
    seconds_to_complete: float | None
    screen_out_reason: None | str
    idle_strikes: int
    games: int
    episodes: int
    successes: int
    play_seconds: float
    outcomes: list[int]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        participant_id = self.participant_id

        panel = self.panel

        status = self.status

        consent_version = self.consent_version

        consented_at: None | str
        consented_at = self.consented_at

        completed_at: None | str
        completed_at = self.completed_at

        seconds_to_complete: float | None
        seconds_to_complete = self.seconds_to_complete

        screen_out_reason: None | str
        screen_out_reason = self.screen_out_reason

        idle_strikes = self.idle_strikes

        games = self.games

        episodes = self.episodes

        successes = self.successes

        play_seconds = self.play_seconds

        outcomes = self.outcomes




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "participant_id": participant_id,
            "panel": panel,
            "status": status,
            "consent_version": consent_version,
            "consented_at": consented_at,
            "completed_at": completed_at,
            "seconds_to_complete": seconds_to_complete,
            "screen_out_reason": screen_out_reason,
            "idle_strikes": idle_strikes,
            "games": games,
            "episodes": episodes,
            "successes": successes,
            "play_seconds": play_seconds,
            "outcomes": outcomes,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        participant_id = d.pop("participant_id")

        panel = d.pop("panel")

        status = d.pop("status")

        consent_version = d.pop("consent_version")

        def _parse_consented_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        consented_at = _parse_consented_at(d.pop("consented_at"))


        def _parse_completed_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        completed_at = _parse_completed_at(d.pop("completed_at"))


        def _parse_seconds_to_complete(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        seconds_to_complete = _parse_seconds_to_complete(d.pop("seconds_to_complete"))


        def _parse_screen_out_reason(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        screen_out_reason = _parse_screen_out_reason(d.pop("screen_out_reason"))


        idle_strikes = d.pop("idle_strikes")

        games = d.pop("games")

        episodes = d.pop("episodes")

        successes = d.pop("successes")

        play_seconds = d.pop("play_seconds")

        outcomes = cast(list[int], d.pop("outcomes"))


        participant_row = cls(
            participant_id=participant_id,
            panel=panel,
            status=status,
            consent_version=consent_version,
            consented_at=consented_at,
            completed_at=completed_at,
            seconds_to_complete=seconds_to_complete,
            screen_out_reason=screen_out_reason,
            idle_strikes=idle_strikes,
            games=games,
            episodes=episodes,
            successes=successes,
            play_seconds=play_seconds,
            outcomes=outcomes,
        )


        participant_row.additional_properties = d
        return participant_row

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
