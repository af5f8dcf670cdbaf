from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.analysis_list_item_params import AnalysisListItemParams
  from ..models.analysis_list_item_summary_type_0 import AnalysisListItemSummaryType0
  from ..models.analysis_list_item_withdrawn_type_0 import AnalysisListItemWithdrawnType0
  from ..models.job_out import JobOut





T = TypeVar("T", bound="AnalysisListItem")



@_attrs_define
class AnalysisListItem:
    """ An analysis in a list: the number of its demonstrations instead of their ids, a summary per radius.

        Attributes:
            id (str):
            name (str):
            params (AnalysisListItemParams):
            job (JobOut | None):
            created_at (None | str):
            demonstrations (int):
            summary (AnalysisListItemSummaryType0 | None):
            withdrawn (AnalysisListItemWithdrawnType0 | None | Unset): set when built on withdrawn data (docs/curation.md):
                episodes, withdrawals
     """

    id: str
    name: str
    params: AnalysisListItemParams
    job: JobOut | None
    created_at: None | str
    demonstrations: int
    summary: AnalysisListItemSummaryType0 | None
    withdrawn: AnalysisListItemWithdrawnType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.analysis_list_item_params import AnalysisListItemParams # noqa: PLC0415
        from ..models.analysis_list_item_summary_type_0 import AnalysisListItemSummaryType0 # noqa: PLC0415
        from ..models.analysis_list_item_withdrawn_type_0 import AnalysisListItemWithdrawnType0 # noqa: PLC0415
        from ..models.job_out import JobOut # noqa: PLC0415
        id = self.id

        name = self.name

        params = self.params.to_dict()

        job: dict[str, Any] | None
        if isinstance(self.job, JobOut):
            job = self.job.to_dict()
        else:
            job = self.job

        created_at: None | str
        created_at = self.created_at

        demonstrations = self.demonstrations

        summary: dict[str, Any] | None
        if isinstance(self.summary, AnalysisListItemSummaryType0):
            summary = self.summary.to_dict()
        else:
            summary = self.summary

        withdrawn: dict[str, Any] | None | Unset
        if isinstance(self.withdrawn, Unset):
            withdrawn = UNSET
        elif isinstance(self.withdrawn, AnalysisListItemWithdrawnType0):
            withdrawn = self.withdrawn.to_dict()
        else:
            withdrawn = self.withdrawn


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "name": name,
            "params": params,
            "job": job,
            "created_at": created_at,
            "demonstrations": demonstrations,
            "summary": summary,
        })
        if withdrawn is not UNSET:
            field_dict["withdrawn"] = withdrawn

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_list_item_params import AnalysisListItemParams # noqa: PLC0415
        from ..models.analysis_list_item_summary_type_0 import AnalysisListItemSummaryType0 # noqa: PLC0415
        from ..models.analysis_list_item_withdrawn_type_0 import AnalysisListItemWithdrawnType0 # noqa: PLC0415
        from ..models.job_out import JobOut # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        name = d.pop("name")

        params = AnalysisListItemParams.from_dict(d.pop("params"))




        def _parse_job(data: object) -> JobOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                job_type_0 = JobOut.from_dict(data)



                return job_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobOut | None, data)

        job = _parse_job(d.pop("job"))


        def _parse_created_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        created_at = _parse_created_at(d.pop("created_at"))


        demonstrations = d.pop("demonstrations")

        def _parse_summary(data: object) -> AnalysisListItemSummaryType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                summary_type_0 = AnalysisListItemSummaryType0.from_dict(data)



                return summary_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisListItemSummaryType0 | None, data)

        summary = _parse_summary(d.pop("summary"))


        def _parse_withdrawn(data: object) -> AnalysisListItemWithdrawnType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                withdrawn_type_0 = AnalysisListItemWithdrawnType0.from_dict(data)



                return withdrawn_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisListItemWithdrawnType0 | None | Unset, data)

        withdrawn = _parse_withdrawn(d.pop("withdrawn", UNSET))


        analysis_list_item = cls(
            id=id,
            name=name,
            params=params,
            job=job,
            created_at=created_at,
            demonstrations=demonstrations,
            summary=summary,
            withdrawn=withdrawn,
        )


        analysis_list_item.additional_properties = d
        return analysis_list_item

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
