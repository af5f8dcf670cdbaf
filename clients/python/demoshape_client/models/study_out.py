from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.consent_out import ConsentOut
  from ..models.outcome_out import OutcomeOut
  from ..models.rule_out import RuleOut
  from ..models.study_out_inactivity import StudyOutInactivity
  from ..models.study_out_panel_params import StudyOutPanelParams
  from ..models.study_out_participants import StudyOutParticipants





T = TypeVar("T", bound="StudyOut")



@_attrs_define
class StudyOut:
    """ 
        Attributes:
            slug (str):
            name (str):
            open_ (bool):
            link (str): the study link with Prolific-style placeholders for the panel ids
            consent (ConsentOut):
            rule (RuleOut):
            completion (OutcomeOut):
            screen_out (OutcomeOut):
            participant_cap (int | None):
            panel_required (bool):
            panel_params (StudyOutPanelParams):
            inactivity (StudyOutInactivity):
            participants (StudyOutParticipants): participants by status
            created_at (None | str):
     """

    slug: str
    name: str
    open_: bool
    link: str
    consent: ConsentOut
    rule: RuleOut
    completion: OutcomeOut
    screen_out: OutcomeOut
    participant_cap: int | None
    panel_required: bool
    panel_params: StudyOutPanelParams
    inactivity: StudyOutInactivity
    participants: StudyOutParticipants
    created_at: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        from ..models.outcome_out import OutcomeOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        from ..models.study_out_inactivity import StudyOutInactivity # noqa: PLC0415
        from ..models.study_out_panel_params import StudyOutPanelParams # noqa: PLC0415
        from ..models.study_out_participants import StudyOutParticipants # noqa: PLC0415
        slug = self.slug

        name = self.name

        open_ = self.open_

        link = self.link

        consent = self.consent.to_dict()

        rule = self.rule.to_dict()

        completion = self.completion.to_dict()

        screen_out = self.screen_out.to_dict()

        participant_cap: int | None
        participant_cap = self.participant_cap

        panel_required = self.panel_required

        panel_params = self.panel_params.to_dict()

        inactivity = self.inactivity.to_dict()

        participants = self.participants.to_dict()

        created_at: None | str
        created_at = self.created_at


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "slug": slug,
            "name": name,
            "open": open_,
            "link": link,
            "consent": consent,
            "rule": rule,
            "completion": completion,
            "screen_out": screen_out,
            "participant_cap": participant_cap,
            "panel_required": panel_required,
            "panel_params": panel_params,
            "inactivity": inactivity,
            "participants": participants,
            "created_at": created_at,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        from ..models.outcome_out import OutcomeOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        from ..models.study_out_inactivity import StudyOutInactivity # noqa: PLC0415
        from ..models.study_out_panel_params import StudyOutPanelParams # noqa: PLC0415
        from ..models.study_out_participants import StudyOutParticipants # noqa: PLC0415
        d = dict(src_dict)
        slug = d.pop("slug")

        name = d.pop("name")

        open_ = d.pop("open")

        link = d.pop("link")

        consent = ConsentOut.from_dict(d.pop("consent"))




        rule = RuleOut.from_dict(d.pop("rule"))




        completion = OutcomeOut.from_dict(d.pop("completion"))




        screen_out = OutcomeOut.from_dict(d.pop("screen_out"))




        def _parse_participant_cap(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        participant_cap = _parse_participant_cap(d.pop("participant_cap"))


        panel_required = d.pop("panel_required")

        panel_params = StudyOutPanelParams.from_dict(d.pop("panel_params"))




        inactivity = StudyOutInactivity.from_dict(d.pop("inactivity"))




        participants = StudyOutParticipants.from_dict(d.pop("participants"))




        def _parse_created_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        created_at = _parse_created_at(d.pop("created_at"))


        study_out = cls(
            slug=slug,
            name=name,
            open_=open_,
            link=link,
            consent=consent,
            rule=rule,
            completion=completion,
            screen_out=screen_out,
            participant_cap=participant_cap,
            panel_required=panel_required,
            panel_params=panel_params,
            inactivity=inactivity,
            participants=participants,
            created_at=created_at,
        )


        study_out.additional_properties = d
        return study_out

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
