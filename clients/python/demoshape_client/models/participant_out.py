from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.outcome_out import OutcomeOut
  from ..models.progress_out import ProgressOut
  from ..models.rule_out import RuleOut





T = TypeVar("T", bound="ParticipantOut")



@_attrs_define
class ParticipantOut:
    """ A participant's own view: their status, the server's count, and their code once they have one.

        Attributes:
            participant_id (str):
            study (str):
            status (str):
            panel_id (str):
            consent_version (int):
            consented_at (None | str):
            progress (ProgressOut):
            rule (RuleOut):
            rule_met (bool):
            idle_strikes (int):
            seconds_left (float | None): before the time limit screens out (null: no limit)
            completion (None | OutcomeOut): once completed
            screen_out (None | OutcomeOut): once screened out
            screen_out_reason (None | str):
     """

    participant_id: str
    study: str
    status: str
    panel_id: str
    consent_version: int
    consented_at: None | str
    progress: ProgressOut
    rule: RuleOut
    rule_met: bool
    idle_strikes: int
    seconds_left: float | None
    completion: None | OutcomeOut
    screen_out: None | OutcomeOut
    screen_out_reason: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.outcome_out import OutcomeOut # noqa: PLC0415
        from ..models.progress_out import ProgressOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        participant_id = self.participant_id

        study = self.study

        status = self.status

        panel_id = self.panel_id

        consent_version = self.consent_version

        consented_at: None | str
        consented_at = self.consented_at

        progress = self.progress.to_dict()

        rule = self.rule.to_dict()

        rule_met = self.rule_met

        idle_strikes = self.idle_strikes

        seconds_left: float | None
        seconds_left = self.seconds_left

        completion: dict[str, Any] | None
        if isinstance(self.completion, OutcomeOut):
            completion = self.completion.to_dict()
        else:
            completion = self.completion

        screen_out: dict[str, Any] | None
        if isinstance(self.screen_out, OutcomeOut):
            screen_out = self.screen_out.to_dict()
        else:
            screen_out = self.screen_out

        screen_out_reason: None | str
        screen_out_reason = self.screen_out_reason


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "participant_id": participant_id,
            "study": study,
            "status": status,
            "panel_id": panel_id,
            "consent_version": consent_version,
            "consented_at": consented_at,
            "progress": progress,
            "rule": rule,
            "rule_met": rule_met,
            "idle_strikes": idle_strikes,
            "seconds_left": seconds_left,
            "completion": completion,
            "screen_out": screen_out,
            "screen_out_reason": screen_out_reason,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.outcome_out import OutcomeOut # noqa: PLC0415
        from ..models.progress_out import ProgressOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        d = dict(src_dict)
        participant_id = d.pop("participant_id")

        study = d.pop("study")

        status = d.pop("status")

        panel_id = d.pop("panel_id")

        consent_version = d.pop("consent_version")

        def _parse_consented_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        consented_at = _parse_consented_at(d.pop("consented_at"))


        progress = ProgressOut.from_dict(d.pop("progress"))




        rule = RuleOut.from_dict(d.pop("rule"))




        rule_met = d.pop("rule_met")

        idle_strikes = d.pop("idle_strikes")

        def _parse_seconds_left(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        seconds_left = _parse_seconds_left(d.pop("seconds_left"))


        def _parse_completion(data: object) -> None | OutcomeOut:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                completion_type_0 = OutcomeOut.from_dict(data)



                return completion_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutcomeOut, data)

        completion = _parse_completion(d.pop("completion"))


        def _parse_screen_out(data: object) -> None | OutcomeOut:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                screen_out_type_0 = OutcomeOut.from_dict(data)



                return screen_out_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutcomeOut, data)

        screen_out = _parse_screen_out(d.pop("screen_out"))


        def _parse_screen_out_reason(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        screen_out_reason = _parse_screen_out_reason(d.pop("screen_out_reason"))


        participant_out = cls(
            participant_id=participant_id,
            study=study,
            status=status,
            panel_id=panel_id,
            consent_version=consent_version,
            consented_at=consented_at,
            progress=progress,
            rule=rule,
            rule_met=rule_met,
            idle_strikes=idle_strikes,
            seconds_left=seconds_left,
            completion=completion,
            screen_out=screen_out,
            screen_out_reason=screen_out_reason,
        )


        participant_out.additional_properties = d
        return participant_out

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
