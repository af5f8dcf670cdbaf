from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.panel_ids import PanelIds





T = TypeVar("T", bound="JoinIn")



@_attrs_define
class JoinIn:
    """ 
        Attributes:
            consent_version (int): the version the participant accepted
            panel (PanelIds | Unset):
     """

    consent_version: int
    panel: PanelIds | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.panel_ids import PanelIds # noqa: PLC0415
        consent_version = self.consent_version

        panel: dict[str, Any] | Unset = UNSET
        if not isinstance(self.panel, Unset):
            panel = self.panel.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "consent_version": consent_version,
        })
        if panel is not UNSET:
            field_dict["panel"] = panel

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.panel_ids import PanelIds # noqa: PLC0415
        d = dict(src_dict)
        consent_version = d.pop("consent_version")

        _panel = d.pop("panel", UNSET)
        panel: PanelIds | Unset
        if isinstance(_panel,  Unset):
            panel = UNSET
        else:
            panel = PanelIds.from_dict(_panel)




        join_in = cls(
            consent_version=consent_version,
            panel=panel,
        )

        return join_in

