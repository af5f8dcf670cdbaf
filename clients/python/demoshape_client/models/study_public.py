from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.consent_out import ConsentOut
  from ..models.rule_out import RuleOut
  from ..models.study_public_panel_params import StudyPublicPanelParams





T = TypeVar("T", bound="StudyPublic")



@_attrs_define
class StudyPublic:
    """ What the study page may know before consent: no codes, no participants.

        Attributes:
            slug (str):
            name (str):
            open_ (bool):
            full (bool):
            consent (ConsentOut):
            rule (RuleOut):
            panel_required (bool):
            panel_params (StudyPublicPanelParams):
            idle_seconds (int):
            max_minutes (float | None):
     """

    slug: str
    name: str
    open_: bool
    full: bool
    consent: ConsentOut
    rule: RuleOut
    panel_required: bool
    panel_params: StudyPublicPanelParams
    idle_seconds: int
    max_minutes: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        from ..models.study_public_panel_params import StudyPublicPanelParams # noqa: PLC0415
        slug = self.slug

        name = self.name

        open_ = self.open_

        full = self.full

        consent = self.consent.to_dict()

        rule = self.rule.to_dict()

        panel_required = self.panel_required

        panel_params = self.panel_params.to_dict()

        idle_seconds = self.idle_seconds

        max_minutes: float | None
        max_minutes = self.max_minutes


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "slug": slug,
            "name": name,
            "open": open_,
            "full": full,
            "consent": consent,
            "rule": rule,
            "panel_required": panel_required,
            "panel_params": panel_params,
            "idle_seconds": idle_seconds,
            "max_minutes": max_minutes,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.consent_out import ConsentOut # noqa: PLC0415
        from ..models.rule_out import RuleOut # noqa: PLC0415
        from ..models.study_public_panel_params import StudyPublicPanelParams # noqa: PLC0415
        d = dict(src_dict)
        slug = d.pop("slug")

        name = d.pop("name")

        open_ = d.pop("open")

        full = d.pop("full")

        consent = ConsentOut.from_dict(d.pop("consent"))




        rule = RuleOut.from_dict(d.pop("rule"))




        panel_required = d.pop("panel_required")

        panel_params = StudyPublicPanelParams.from_dict(d.pop("panel_params"))




        idle_seconds = d.pop("idle_seconds")

        def _parse_max_minutes(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_minutes = _parse_max_minutes(d.pop("max_minutes"))


        study_public = cls(
            slug=slug,
            name=name,
            open_=open_,
            full=full,
            consent=consent,
            rule=rule,
            panel_required=panel_required,
            panel_params=panel_params,
            idle_seconds=idle_seconds,
            max_minutes=max_minutes,
        )


        study_public.additional_properties = d
        return study_public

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
