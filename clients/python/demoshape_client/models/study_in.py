from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.completion_rule import CompletionRule
  from ..models.inactivity import Inactivity
  from ..models.outcome import Outcome
  from ..models.panel_params import PanelParams





T = TypeVar("T", bound="StudyIn")



@_attrs_define
class StudyIn:
    """ 
        Attributes:
            slug (str): the study link's part: /study/<slug> (a-z, 0-9, -)
            name (str):
            consent_text (str): version 1 of the consent text
            rule (CompletionRule): What completes a participant, counted by the server from their stored episodes and games.
            completion (Outcome): A code the participant is shown (and pastes into the panel) and/or a URL they are sent on
                to.
            screen_out (Outcome | Unset): A code the participant is shown (and pastes into the panel) and/or a URL they are
                sent on to.
            participant_cap (int | None | Unset):
            panel_required (bool | Unset):  Default: True.
            panel_params (PanelParams | Unset): The URL parameter names that carry the panel's ids (defaults: Prolific's).
            inactivity (Inactivity | Unset): When a participant counts as idle, and when that (or time) screens them out.
            open_ (bool | Unset):  Default: True.
     """

    slug: str
    name: str
    consent_text: str
    rule: CompletionRule
    completion: Outcome
    screen_out: Outcome | Unset = UNSET
    participant_cap: int | None | Unset = UNSET
    panel_required: bool | Unset = True
    panel_params: PanelParams | Unset = UNSET
    inactivity: Inactivity | Unset = UNSET
    open_: bool | Unset = True





    def to_dict(self) -> dict[str, Any]:
        from ..models.completion_rule import CompletionRule # noqa: PLC0415
        from ..models.inactivity import Inactivity # noqa: PLC0415
        from ..models.outcome import Outcome # noqa: PLC0415
        from ..models.panel_params import PanelParams # noqa: PLC0415
        slug = self.slug

        name = self.name

        consent_text = self.consent_text

        rule = self.rule.to_dict()

        completion = self.completion.to_dict()

        screen_out: dict[str, Any] | Unset = UNSET
        if not isinstance(self.screen_out, Unset):
            screen_out = self.screen_out.to_dict()

        participant_cap: int | None | Unset
        if isinstance(self.participant_cap, Unset):
            participant_cap = UNSET
        else:
            participant_cap = self.participant_cap

        panel_required = self.panel_required

        panel_params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.panel_params, Unset):
            panel_params = self.panel_params.to_dict()

        inactivity: dict[str, Any] | Unset = UNSET
        if not isinstance(self.inactivity, Unset):
            inactivity = self.inactivity.to_dict()

        open_ = self.open_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "slug": slug,
            "name": name,
            "consent_text": consent_text,
            "rule": rule,
            "completion": completion,
        })
        if screen_out is not UNSET:
            field_dict["screen_out"] = screen_out
        if participant_cap is not UNSET:
            field_dict["participant_cap"] = participant_cap
        if panel_required is not UNSET:
            field_dict["panel_required"] = panel_required
        if panel_params is not UNSET:
            field_dict["panel_params"] = panel_params
        if inactivity is not UNSET:
            field_dict["inactivity"] = inactivity
        if open_ is not UNSET:
            field_dict["open"] = open_

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.completion_rule import CompletionRule # noqa: PLC0415
        from ..models.inactivity import Inactivity # noqa: PLC0415
        from ..models.outcome import Outcome # noqa: PLC0415
        from ..models.panel_params import PanelParams # noqa: PLC0415
        d = dict(src_dict)
        slug = d.pop("slug")

        name = d.pop("name")

        consent_text = d.pop("consent_text")

        rule = CompletionRule.from_dict(d.pop("rule"))




        completion = Outcome.from_dict(d.pop("completion"))




        _screen_out = d.pop("screen_out", UNSET)
        screen_out: Outcome | Unset
        if isinstance(_screen_out,  Unset):
            screen_out = UNSET
        else:
            screen_out = Outcome.from_dict(_screen_out)




        def _parse_participant_cap(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        participant_cap = _parse_participant_cap(d.pop("participant_cap", UNSET))


        panel_required = d.pop("panel_required", UNSET)

        _panel_params = d.pop("panel_params", UNSET)
        panel_params: PanelParams | Unset
        if isinstance(_panel_params,  Unset):
            panel_params = UNSET
        else:
            panel_params = PanelParams.from_dict(_panel_params)




        _inactivity = d.pop("inactivity", UNSET)
        inactivity: Inactivity | Unset
        if isinstance(_inactivity,  Unset):
            inactivity = UNSET
        else:
            inactivity = Inactivity.from_dict(_inactivity)




        open_ = d.pop("open", UNSET)

        study_in = cls(
            slug=slug,
            name=name,
            consent_text=consent_text,
            rule=rule,
            completion=completion,
            screen_out=screen_out,
            participant_cap=participant_cap,
            panel_required=panel_required,
            panel_params=panel_params,
            inactivity=inactivity,
            open_=open_,
        )

        return study_in

