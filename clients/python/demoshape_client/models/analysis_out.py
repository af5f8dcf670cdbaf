from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.analysis_out_params import AnalysisOutParams
  from ..models.analysis_out_result_type_0 import AnalysisOutResultType0
  from ..models.analysis_out_withdrawn_type_0 import AnalysisOutWithdrawnType0
  from ..models.job_out import JobOut





T = TypeVar("T", bound="AnalysisOut")



@_attrs_define
class AnalysisOut:
    """ An analysis with its result: per radius (``"2"``) the counts, beacons, coefficients and R^2.

        Attributes:
            id (str):
            name (str):
            params (AnalysisOutParams):
            job (JobOut | None):
            created_at (None | str):
            result (AnalysisOutResultType0 | None):
            withdrawn (AnalysisOutWithdrawnType0 | None | Unset): set when built on withdrawn data (docs/curation.md):
                episodes, withdrawals
     """

    id: str
    name: str
    params: AnalysisOutParams
    job: JobOut | None
    created_at: None | str
    result: AnalysisOutResultType0 | None
    withdrawn: AnalysisOutWithdrawnType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.analysis_out_params import AnalysisOutParams # noqa: PLC0415
        from ..models.analysis_out_result_type_0 import AnalysisOutResultType0 # noqa: PLC0415
        from ..models.analysis_out_withdrawn_type_0 import AnalysisOutWithdrawnType0 # noqa: PLC0415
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

        result: dict[str, Any] | None
        if isinstance(self.result, AnalysisOutResultType0):
            result = self.result.to_dict()
        else:
            result = self.result

        withdrawn: dict[str, Any] | None | Unset
        if isinstance(self.withdrawn, Unset):
            withdrawn = UNSET
        elif isinstance(self.withdrawn, AnalysisOutWithdrawnType0):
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
            "result": result,
        })
        if withdrawn is not UNSET:
            field_dict["withdrawn"] = withdrawn

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_out_params import AnalysisOutParams # noqa: PLC0415
        from ..models.analysis_out_result_type_0 import AnalysisOutResultType0 # noqa: PLC0415
        from ..models.analysis_out_withdrawn_type_0 import AnalysisOutWithdrawnType0 # noqa: PLC0415
        from ..models.job_out import JobOut # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        name = d.pop("name")

        params = AnalysisOutParams.from_dict(d.pop("params"))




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


        def _parse_result(data: object) -> AnalysisOutResultType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_type_0 = AnalysisOutResultType0.from_dict(data)



                return result_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisOutResultType0 | None, data)

        result = _parse_result(d.pop("result"))


        def _parse_withdrawn(data: object) -> AnalysisOutWithdrawnType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                withdrawn_type_0 = AnalysisOutWithdrawnType0.from_dict(data)



                return withdrawn_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisOutWithdrawnType0 | None | Unset, data)

        withdrawn = _parse_withdrawn(d.pop("withdrawn", UNSET))


        analysis_out = cls(
            id=id,
            name=name,
            params=params,
            job=job,
            created_at=created_at,
            result=result,
            withdrawn=withdrawn,
        )


        analysis_out.additional_properties = d
        return analysis_out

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
