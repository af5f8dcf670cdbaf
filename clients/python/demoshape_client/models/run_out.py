from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.job_out import JobOut
  from ..models.run_out_params import RunOutParams
  from ..models.run_out_withdrawn_type_0 import RunOutWithdrawnType0





T = TypeVar("T", bound="RunOut")



@_attrs_define
class RunOut:
    """ 
        Attributes:
            id (str):
            name (str):
            analysis_id (None | str):
            params (RunOutParams):
            job (JobOut | None):
            created_at (None | str):
            has_results (bool):
            partial (bool):
            withdrawn (None | RunOutWithdrawnType0 | Unset): set when built on withdrawn data (docs/curation.md): episodes,
                withdrawals
     """

    id: str
    name: str
    analysis_id: None | str
    params: RunOutParams
    job: JobOut | None
    created_at: None | str
    has_results: bool
    partial: bool
    withdrawn: None | RunOutWithdrawnType0 | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_out import JobOut # noqa: PLC0415
        from ..models.run_out_params import RunOutParams # noqa: PLC0415
        from ..models.run_out_withdrawn_type_0 import RunOutWithdrawnType0 # noqa: PLC0415
        id = self.id

        name = self.name

        analysis_id: None | str
        analysis_id = self.analysis_id

        params = self.params.to_dict()

        job: dict[str, Any] | None
        if isinstance(self.job, JobOut):
            job = self.job.to_dict()
        else:
            job = self.job

        created_at: None | str
        created_at = self.created_at

        has_results = self.has_results

        partial = self.partial

        withdrawn: dict[str, Any] | None | Unset
        if isinstance(self.withdrawn, Unset):
            withdrawn = UNSET
        elif isinstance(self.withdrawn, RunOutWithdrawnType0):
            withdrawn = self.withdrawn.to_dict()
        else:
            withdrawn = self.withdrawn


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "name": name,
            "analysis_id": analysis_id,
            "params": params,
            "job": job,
            "created_at": created_at,
            "has_results": has_results,
            "partial": partial,
        })
        if withdrawn is not UNSET:
            field_dict["withdrawn"] = withdrawn

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_out import JobOut # noqa: PLC0415
        from ..models.run_out_params import RunOutParams # noqa: PLC0415
        from ..models.run_out_withdrawn_type_0 import RunOutWithdrawnType0 # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        name = d.pop("name")

        def _parse_analysis_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        analysis_id = _parse_analysis_id(d.pop("analysis_id"))


        params = RunOutParams.from_dict(d.pop("params"))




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


        has_results = d.pop("has_results")

        partial = d.pop("partial")

        def _parse_withdrawn(data: object) -> None | RunOutWithdrawnType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                withdrawn_type_0 = RunOutWithdrawnType0.from_dict(data)



                return withdrawn_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RunOutWithdrawnType0 | Unset, data)

        withdrawn = _parse_withdrawn(d.pop("withdrawn", UNSET))


        run_out = cls(
            id=id,
            name=name,
            analysis_id=analysis_id,
            params=params,
            job=job,
            created_at=created_at,
            has_results=has_results,
            partial=partial,
            withdrawn=withdrawn,
        )


        run_out.additional_properties = d
        return run_out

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
