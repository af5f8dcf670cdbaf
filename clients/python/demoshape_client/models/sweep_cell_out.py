from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.sweep_cell_out_status import SweepCellOutStatus
from typing import cast

if TYPE_CHECKING:
  from ..models.sweep_cell_out_links import SweepCellOutLinks
  from ..models.sweep_cell_out_settings import SweepCellOutSettings
  from ..models.sweep_cell_out_summary_type_0 import SweepCellOutSummaryType0





T = TypeVar("T", bound="SweepCellOut")



@_attrs_define
class SweepCellOut:
    """ One cell: its settings, ``status`` (pending, running, done), its scorecard summary and run once done.

        Attributes:
            key (str):
            settings (SweepCellOutSettings):
            status (SweepCellOutStatus):
            summary (None | SweepCellOutSummaryType0):
            run_id (None | str):
            finished_at (None | str):
            links (SweepCellOutLinks):
     """

    key: str
    settings: SweepCellOutSettings
    status: SweepCellOutStatus
    summary: None | SweepCellOutSummaryType0
    run_id: None | str
    finished_at: None | str
    links: SweepCellOutLinks
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.sweep_cell_out_links import SweepCellOutLinks # noqa: PLC0415
        from ..models.sweep_cell_out_settings import SweepCellOutSettings # noqa: PLC0415
        from ..models.sweep_cell_out_summary_type_0 import SweepCellOutSummaryType0 # noqa: PLC0415
        key = self.key

        settings = self.settings.to_dict()

        status = self.status.value

        summary: dict[str, Any] | None
        if isinstance(self.summary, SweepCellOutSummaryType0):
            summary = self.summary.to_dict()
        else:
            summary = self.summary

        run_id: None | str
        run_id = self.run_id

        finished_at: None | str
        finished_at = self.finished_at

        links = self.links.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "key": key,
            "settings": settings,
            "status": status,
            "summary": summary,
            "run_id": run_id,
            "finished_at": finished_at,
            "links": links,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sweep_cell_out_links import SweepCellOutLinks # noqa: PLC0415
        from ..models.sweep_cell_out_settings import SweepCellOutSettings # noqa: PLC0415
        from ..models.sweep_cell_out_summary_type_0 import SweepCellOutSummaryType0 # noqa: PLC0415
        d = dict(src_dict)
        key = d.pop("key")

        settings = SweepCellOutSettings.from_dict(d.pop("settings"))




        status = SweepCellOutStatus(d.pop("status"))




        def _parse_summary(data: object) -> None | SweepCellOutSummaryType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                summary_type_0 = SweepCellOutSummaryType0.from_dict(data)



                return summary_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SweepCellOutSummaryType0, data)

        summary = _parse_summary(d.pop("summary"))


        def _parse_run_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        run_id = _parse_run_id(d.pop("run_id"))


        def _parse_finished_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        links = SweepCellOutLinks.from_dict(d.pop("links"))




        sweep_cell_out = cls(
            key=key,
            settings=settings,
            status=status,
            summary=summary,
            run_id=run_id,
            finished_at=finished_at,
            links=links,
        )


        sweep_cell_out.additional_properties = d
        return sweep_cell_out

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
