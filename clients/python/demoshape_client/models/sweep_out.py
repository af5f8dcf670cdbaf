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
  from ..models.sweep_cell_out import SweepCellOut
  from ..models.sweep_out_params import SweepOutParams
  from ..models.sweep_out_withdrawn_type_0 import SweepOutWithdrawnType0





T = TypeVar("T", bound="SweepOut")



@_attrs_define
class SweepOut:
    """ A sweep: its settings (``base`` config, ``grid`` or ``cells``), its job and its cells.

        Attributes:
            id (str):
            name (str):
            params (SweepOutParams):
            job (JobOut | None):
            created_at (None | str):
            cells_done (int):
            cells_total (int):
            cells (list[SweepCellOut] | None | Unset):
            withdrawn (None | SweepOutWithdrawnType0 | Unset): set when built on withdrawn data (docs/curation.md):
                episodes, withdrawals
     """

    id: str
    name: str
    params: SweepOutParams
    job: JobOut | None
    created_at: None | str
    cells_done: int
    cells_total: int
    cells: list[SweepCellOut] | None | Unset = UNSET
    withdrawn: None | SweepOutWithdrawnType0 | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_out import JobOut # noqa: PLC0415
        from ..models.sweep_cell_out import SweepCellOut # noqa: PLC0415
        from ..models.sweep_out_params import SweepOutParams # noqa: PLC0415
        from ..models.sweep_out_withdrawn_type_0 import SweepOutWithdrawnType0 # noqa: PLC0415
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

        cells_done = self.cells_done

        cells_total = self.cells_total

        cells: list[dict[str, Any]] | None | Unset
        if isinstance(self.cells, Unset):
            cells = UNSET
        elif isinstance(self.cells, list):
            cells = []
            for cells_type_0_item_data in self.cells:
                cells_type_0_item = cells_type_0_item_data.to_dict()
                cells.append(cells_type_0_item)


        else:
            cells = self.cells

        withdrawn: dict[str, Any] | None | Unset
        if isinstance(self.withdrawn, Unset):
            withdrawn = UNSET
        elif isinstance(self.withdrawn, SweepOutWithdrawnType0):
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
            "cells_done": cells_done,
            "cells_total": cells_total,
        })
        if cells is not UNSET:
            field_dict["cells"] = cells
        if withdrawn is not UNSET:
            field_dict["withdrawn"] = withdrawn

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_out import JobOut # noqa: PLC0415
        from ..models.sweep_cell_out import SweepCellOut # noqa: PLC0415
        from ..models.sweep_out_params import SweepOutParams # noqa: PLC0415
        from ..models.sweep_out_withdrawn_type_0 import SweepOutWithdrawnType0 # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        name = d.pop("name")

        params = SweepOutParams.from_dict(d.pop("params"))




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


        cells_done = d.pop("cells_done")

        cells_total = d.pop("cells_total")

        def _parse_cells(data: object) -> list[SweepCellOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                cells_type_0 = []
                _cells_type_0 = data
                for cells_type_0_item_data in (_cells_type_0):
                    cells_type_0_item = SweepCellOut.from_dict(cells_type_0_item_data)



                    cells_type_0.append(cells_type_0_item)

                return cells_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[SweepCellOut] | None | Unset, data)

        cells = _parse_cells(d.pop("cells", UNSET))


        def _parse_withdrawn(data: object) -> None | SweepOutWithdrawnType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                withdrawn_type_0 = SweepOutWithdrawnType0.from_dict(data)



                return withdrawn_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SweepOutWithdrawnType0 | Unset, data)

        withdrawn = _parse_withdrawn(d.pop("withdrawn", UNSET))


        sweep_out = cls(
            id=id,
            name=name,
            params=params,
            job=job,
            created_at=created_at,
            cells_done=cells_done,
            cells_total=cells_total,
            cells=cells,
            withdrawn=withdrawn,
        )


        sweep_out.additional_properties = d
        return sweep_out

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
