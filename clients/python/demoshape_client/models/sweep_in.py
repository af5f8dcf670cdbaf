from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.run_in import RunIn
  from ..models.sweep_in_cells_type_0_item import SweepInCellsType0Item
  from ..models.sweep_in_grid_type_0 import SweepInGridType0





T = TypeVar("T", bound="SweepIn")



@_attrs_define
class SweepIn:
    """ A sweep: a base run (``POST /api/runs``'s body) and either a grid (setting -> values; every combination
    is a cell) or an explicit list of cells (setting -> value). Any run setting may vary by its field name
    (``scale``, ``alpha``, ``distance_unit``, ``maze``, ``radius`` = one counting radius ...); a list setting's
    value is a list.

        Attributes:
            name (str | Unset):  Default: ''.
            base (RunIn | Unset): A learning run: the maze, the demonstrations (an analysis or the scripted demonstrator),
                the conditions
                and the learning settings (the CLI's reproduce flags, with the server's limits on one request).
            grid (None | SweepInGridType0 | Unset): setting -> its values; every combination is a cell (at most 200)
            cells (list[SweepInCellsType0Item] | None | Unset): the cells, each setting -> value (instead of a grid)
     """

    name: str | Unset = ''
    base: RunIn | Unset = UNSET
    grid: None | SweepInGridType0 | Unset = UNSET
    cells: list[SweepInCellsType0Item] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.run_in import RunIn # noqa: PLC0415
        from ..models.sweep_in_cells_type_0_item import SweepInCellsType0Item # noqa: PLC0415
        from ..models.sweep_in_grid_type_0 import SweepInGridType0 # noqa: PLC0415
        name = self.name

        base: dict[str, Any] | Unset = UNSET
        if not isinstance(self.base, Unset):
            base = self.base.to_dict()

        grid: dict[str, Any] | None | Unset
        if isinstance(self.grid, Unset):
            grid = UNSET
        elif isinstance(self.grid, SweepInGridType0):
            grid = self.grid.to_dict()
        else:
            grid = self.grid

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


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if name is not UNSET:
            field_dict["name"] = name
        if base is not UNSET:
            field_dict["base"] = base
        if grid is not UNSET:
            field_dict["grid"] = grid
        if cells is not UNSET:
            field_dict["cells"] = cells

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.run_in import RunIn # noqa: PLC0415
        from ..models.sweep_in_cells_type_0_item import SweepInCellsType0Item # noqa: PLC0415
        from ..models.sweep_in_grid_type_0 import SweepInGridType0 # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name", UNSET)

        _base = d.pop("base", UNSET)
        base: RunIn | Unset
        if isinstance(_base,  Unset):
            base = UNSET
        else:
            base = RunIn.from_dict(_base)




        def _parse_grid(data: object) -> None | SweepInGridType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                grid_type_0 = SweepInGridType0.from_dict(data)



                return grid_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SweepInGridType0 | Unset, data)

        grid = _parse_grid(d.pop("grid", UNSET))


        def _parse_cells(data: object) -> list[SweepInCellsType0Item] | None | Unset:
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
                    cells_type_0_item = SweepInCellsType0Item.from_dict(cells_type_0_item_data)



                    cells_type_0.append(cells_type_0_item)

                return cells_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[SweepInCellsType0Item] | None | Unset, data)

        cells = _parse_cells(d.pop("cells", UNSET))


        sweep_in = cls(
            name=name,
            base=base,
            grid=grid,
            cells=cells,
        )


        sweep_in.additional_properties = d
        return sweep_in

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
