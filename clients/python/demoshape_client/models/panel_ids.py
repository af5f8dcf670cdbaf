from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PanelIds")



@_attrs_define
class PanelIds:
    """ 
        Attributes:
            participant (None | str | Unset):
            study (None | str | Unset):
            session (None | str | Unset):
     """

    participant: None | str | Unset = UNSET
    study: None | str | Unset = UNSET
    session: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        participant: None | str | Unset
        if isinstance(self.participant, Unset):
            participant = UNSET
        else:
            participant = self.participant

        study: None | str | Unset
        if isinstance(self.study, Unset):
            study = UNSET
        else:
            study = self.study

        session: None | str | Unset
        if isinstance(self.session, Unset):
            session = UNSET
        else:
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
        def _parse_participant(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        participant = _parse_participant(d.pop("participant", UNSET))


        def _parse_study(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        study = _parse_study(d.pop("study", UNSET))


        def _parse_session(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        session = _parse_session(d.pop("session", UNSET))


        panel_ids = cls(
            participant=participant,
            study=study,
            session=session,
        )

        return panel_ids

