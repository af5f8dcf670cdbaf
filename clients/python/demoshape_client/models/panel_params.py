from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="PanelParams")



@_attrs_define
class PanelParams:
    """ The URL parameter names that carry the panel's ids (defaults: Prolific's).

        Attributes:
            participant (str | Unset):  Default: 'PROLIFIC_PID'.
            study (str | Unset):  Default: 'STUDY_ID'.
            session (str | Unset):  Default: 'SESSION_ID'.
     """

    participant: str | Unset = 'PROLIFIC_PID'
    study: str | Unset = 'STUDY_ID'
    session: str | Unset = 'SESSION_ID'





    def to_dict(self) -> dict[str, Any]:
        participant = self.participant

        study = self.study

        session = self.session


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if participant is not UNSET:
            field_dict["participant"] = participant
        if study is not UNSET:
            field_dict["study"] = study
        if session is not UNSET:
            field_dict["session"] = session

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        participant = d.pop("participant", UNSET)

        study = d.pop("study", UNSET)

        session = d.pop("session", UNSET)

        panel_params = cls(
            participant=participant,
            study=study,
            session=session,
        )

        return panel_params

