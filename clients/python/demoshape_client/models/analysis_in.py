from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.analysis_in_count_target import AnalysisInCountTarget
from ..models.analysis_in_l_model import AnalysisInLModel
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.demo_filter_in import DemoFilterIn





T = TypeVar("T", bound="AnalysisIn")



@_attrs_define
class AnalysisIn:
    """ An analysis: which demonstrations (a filter), the counting radii, the beacon seed and the agent space and
    L choices.

        Attributes:
            name (str | Unset):  Default: ''.
            filter_ (DemoFilterIn | Unset):
            radii (list[float] | Unset): Counting radii: visits within this distance of a state count for it; L is fitted
                once per radius.
            beacon_seed (int | Unset): Places the source task's four random beacons. Default: 0.
            distance_unit (float | Unset): Length that counts as 1 in eq. 10 in both tasks: a reading is `1 / ((dist /
                unit)^2 + 0.1)`. A larger unit spreads each beacon's signal over more states (1: the paper's spike). Default:
                1.0.
            source_beacons (list[float] | Unset): The source task's four random beacons given as x1, y1, ..., x4, y4 in
                counting coordinates (dx, dy); empty: placed by `beacon_seed`. Beacon 5 stays next to the goal.
            count_target (AnalysisInCountTarget | Unset): What L is fitted to in a counting analysis: the visit counts `n`,
                or `log1p` = log(1 + n), which tames the peaks (an `rl-value` analysis always fits the state values). Default:
                AnalysisInCountTarget.N.
            l_model (AnalysisInLModel | Unset): How L is fitted: `lstsq` (the paper's least squares), `ridge` (penalty
                `ridge_penalty` on the beacon weights) or `nnls` (least squares with every beacon weight >= 0; the constant is
                free). Default: AnalysisInLModel.LSTSQ.
            ridge_penalty (float | Unset): Ridge's penalty on the squared beacon weights (the constant is not penalised); 0
                is least squares. Default: 1.0.
            cv_folds (int | Unset): Folds of the cross-validated R^2 reported beside the in-sample one (states split at
                random). Default: 5.
            cv_seed (int | Unset): Seeds the split of the states into the cross-validation folds. Default: 0.
     """

    name: str | Unset = ''
    filter_: DemoFilterIn | Unset = UNSET
    radii: list[float] | Unset = UNSET
    beacon_seed: int | Unset = 0
    distance_unit: float | Unset = 1.0
    source_beacons: list[float] | Unset = UNSET
    count_target: AnalysisInCountTarget | Unset = AnalysisInCountTarget.N
    l_model: AnalysisInLModel | Unset = AnalysisInLModel.LSTSQ
    ridge_penalty: float | Unset = 1.0
    cv_folds: int | Unset = 5
    cv_seed: int | Unset = 0
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.demo_filter_in import DemoFilterIn # noqa: PLC0415
        name = self.name

        filter_: dict[str, Any] | Unset = UNSET
        if not isinstance(self.filter_, Unset):
            filter_ = self.filter_.to_dict()

        radii: list[float] | Unset = UNSET
        if not isinstance(self.radii, Unset):
            radii = self.radii



        beacon_seed = self.beacon_seed

        distance_unit = self.distance_unit

        source_beacons: list[float] | Unset = UNSET
        if not isinstance(self.source_beacons, Unset):
            source_beacons = self.source_beacons



        count_target: str | Unset = UNSET
        if not isinstance(self.count_target, Unset):
            count_target = self.count_target.value


        l_model: str | Unset = UNSET
        if not isinstance(self.l_model, Unset):
            l_model = self.l_model.value


        ridge_penalty = self.ridge_penalty

        cv_folds = self.cv_folds

        cv_seed = self.cv_seed


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if name is not UNSET:
            field_dict["name"] = name
        if filter_ is not UNSET:
            field_dict["filter"] = filter_
        if radii is not UNSET:
            field_dict["radii"] = radii
        if beacon_seed is not UNSET:
            field_dict["beacon_seed"] = beacon_seed
        if distance_unit is not UNSET:
            field_dict["distance_unit"] = distance_unit
        if source_beacons is not UNSET:
            field_dict["source_beacons"] = source_beacons
        if count_target is not UNSET:
            field_dict["count_target"] = count_target
        if l_model is not UNSET:
            field_dict["l_model"] = l_model
        if ridge_penalty is not UNSET:
            field_dict["ridge_penalty"] = ridge_penalty
        if cv_folds is not UNSET:
            field_dict["cv_folds"] = cv_folds
        if cv_seed is not UNSET:
            field_dict["cv_seed"] = cv_seed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.demo_filter_in import DemoFilterIn # noqa: PLC0415
        d = dict(src_dict)
        name = d.pop("name", UNSET)

        _filter_ = d.pop("filter", UNSET)
        filter_: DemoFilterIn | Unset
        if isinstance(_filter_,  Unset):
            filter_ = UNSET
        else:
            filter_ = DemoFilterIn.from_dict(_filter_)




        radii = cast(list[float], d.pop("radii", UNSET))


        beacon_seed = d.pop("beacon_seed", UNSET)

        distance_unit = d.pop("distance_unit", UNSET)

        source_beacons = cast(list[float], d.pop("source_beacons", UNSET))


        _count_target = d.pop("count_target", UNSET)
        count_target: AnalysisInCountTarget | Unset
        if isinstance(_count_target,  Unset):
            count_target = UNSET
        else:
            count_target = AnalysisInCountTarget(_count_target)




        _l_model = d.pop("l_model", UNSET)
        l_model: AnalysisInLModel | Unset
        if isinstance(_l_model,  Unset):
            l_model = UNSET
        else:
            l_model = AnalysisInLModel(_l_model)




        ridge_penalty = d.pop("ridge_penalty", UNSET)

        cv_folds = d.pop("cv_folds", UNSET)

        cv_seed = d.pop("cv_seed", UNSET)

        analysis_in = cls(
            name=name,
            filter_=filter_,
            radii=radii,
            beacon_seed=beacon_seed,
            distance_unit=distance_unit,
            source_beacons=source_beacons,
            count_target=count_target,
            l_model=l_model,
            ridge_penalty=ridge_penalty,
            cv_folds=cv_folds,
            cv_seed=cv_seed,
        )


        analysis_in.additional_properties = d
        return analysis_in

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
