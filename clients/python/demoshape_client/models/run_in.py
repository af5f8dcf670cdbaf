from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.run_in_conditions_item import RunInConditionsItem
from ..models.run_in_count_target import RunInCountTarget
from ..models.run_in_l_model import RunInLModel
from ..models.run_in_maze import RunInMaze
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="RunIn")



@_attrs_define
class RunIn:
    """ A learning run: the maze, the demonstrations (an analysis or the scripted demonstrator), the conditions
    and the learning settings (the CLI's reproduce flags, with the server's limits on one request).

        Attributes:
            name (str | Unset):  Default: ''.
            maze (RunInMaze | Unset): a shipped layout (ignored with layout) Default: RunInMaze.FIG3.
            layout (None | str | Unset): an uploaded ASCII layout
            analysis_id (None | str | Unset): whose demonstrations to use; none: the scripted demonstrator
            conditions (list[RunInConditionsItem] | Unset): Condition kinds to run.
            demos (list[int] | None | Unset): Numbers of successful demonstrations compared in Fig. 6. Null: 5, 20, 100 with
                the scripted demonstrator, all the analysis' successful demonstrations with an analysis.
            radii (list[float] | None | Unset): Counting radii compared in Fig. 7. Null: the analysis' radii, or 0, 2, 5, 10
                without one.
            fig6_radius (float | None | Unset): Counting radius of the Fig. 6 sweep (and of shaping and flat). Null: 2 if it
                is one of the radii, else the first radius.
            fig7_demos (int | None | Unset): Demonstrations of the Fig. 7 sweep; 0 means the largest of `demos`.
            runs (int | Unset): Independent runs per condition. Default: 40.
            episodes (int | Unset): Episodes per run. Default: 100.
            alpha (float | Unset): Learning rate of eq. 1. Default: 0.1.
            gamma (float | Unset): Discount factor. Default: 0.99.
            epsilon (float | Unset): Probability of a random action. Default: 0.05.
            scale (float | Unset): Height of V's range over the open cells, in the maze's reward units. One step's reward is
                enough to order untried actions consistently; a range of 100 or more makes V optimistic and the summed return
                worse on every shipped layout (see the README's scale figures). Default: 1.0.
            offset (float | Unset): V's lowest value over the open cells. Default: 0.0.
            seed (int | Unset): Seed of the runs' generators. It also seeds the demonstrator. Default: 0.
            beacon_seed (int | Unset): Places the source task's four random beacons. Default: 0.
            beacon_draws (int | Unset): Independent placements of the four random beacons the study is run over, in both
                tasks (draw 0 is the study as configured; draw j >= 1 uses `beacon_seed + j` for the source task and the same
                seed for random open maze cells). K draws cost up to K studies; results.json's `draws` reports the spread across
                draws beside the spread across runs. Default: 1.
            max_steps (int | Unset): Agent steps after which an episode is cut (counted in `truncated`). Default: 5000000.
            baseline (str | Unset): The condition the transfer scorecard compares every condition with (`none` is shown
                too); empty: `reward-only` if the study runs it, else `none`, else its first condition. Default: ''.
            distance_unit (float | Unset): Length that counts as 1 in eq. 10 in both tasks: a reading is `1 / ((dist /
                unit)^2 + 0.1)`. A larger unit spreads each beacon's signal over more states (1: the paper's spike). Default:
                1.0.
            source_beacons (list[float] | Unset): The source task's four random beacons given as x1, y1, ..., x4, y4 in
                counting coordinates (dx, dy); empty: placed by `beacon_seed`. Beacon 5 stays next to the goal.
            count_target (RunInCountTarget | Unset): What L is fitted to in a counting analysis: the visit counts `n`, or
                `log1p` = log(1 + n), which tames the peaks (an `rl-value` analysis always fits the state values). Default:
                RunInCountTarget.N.
            l_model (RunInLModel | Unset): How L is fitted: `lstsq` (the paper's least squares), `ridge` (penalty
                `ridge_penalty` on the beacon weights) or `nnls` (least squares with every beacon weight >= 0; the constant is
                free). Default: RunInLModel.LSTSQ.
            ridge_penalty (float | Unset): Ridge's penalty on the squared beacon weights (the constant is not penalised); 0
                is least squares. Default: 1.0.
            cv_folds (int | Unset): Folds of the cross-validated R^2 reported beside the in-sample one (states split at
                random). Default: 5.
            cv_seed (int | Unset): Seeds the split of the states into the cross-validation folds. Default: 0.
     """

    name: str | Unset = ''
    maze: RunInMaze | Unset = RunInMaze.FIG3
    layout: None | str | Unset = UNSET
    analysis_id: None | str | Unset = UNSET
    conditions: list[RunInConditionsItem] | Unset = UNSET
    demos: list[int] | None | Unset = UNSET
    radii: list[float] | None | Unset = UNSET
    fig6_radius: float | None | Unset = UNSET
    fig7_demos: int | None | Unset = UNSET
    runs: int | Unset = 40
    episodes: int | Unset = 100
    alpha: float | Unset = 0.1
    gamma: float | Unset = 0.99
    epsilon: float | Unset = 0.05
    scale: float | Unset = 1.0
    offset: float | Unset = 0.0
    seed: int | Unset = 0
    beacon_seed: int | Unset = 0
    beacon_draws: int | Unset = 1
    max_steps: int | Unset = 5000000
    baseline: str | Unset = ''
    distance_unit: float | Unset = 1.0
    source_beacons: list[float] | Unset = UNSET
    count_target: RunInCountTarget | Unset = RunInCountTarget.N
    l_model: RunInLModel | Unset = RunInLModel.LSTSQ
    ridge_penalty: float | Unset = 1.0
    cv_folds: int | Unset = 5
    cv_seed: int | Unset = 0
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        maze: str | Unset = UNSET
        if not isinstance(self.maze, Unset):
            maze = self.maze.value


        layout: None | str | Unset
        if isinstance(self.layout, Unset):
            layout = UNSET
        else:
            layout = self.layout

        analysis_id: None | str | Unset
        if isinstance(self.analysis_id, Unset):
            analysis_id = UNSET
        else:
            analysis_id = self.analysis_id

        conditions: list[str] | Unset = UNSET
        if not isinstance(self.conditions, Unset):
            conditions = []
            for conditions_item_data in self.conditions:
                conditions_item = conditions_item_data.value
                conditions.append(conditions_item)



        demos: list[int] | None | Unset
        if isinstance(self.demos, Unset):
            demos = UNSET
        elif isinstance(self.demos, list):
            demos = self.demos


        else:
            demos = self.demos

        radii: list[float] | None | Unset
        if isinstance(self.radii, Unset):
            radii = UNSET
        elif isinstance(self.radii, list):
            radii = self.radii


        else:
            radii = self.radii

        fig6_radius: float | None | Unset
        if isinstance(self.fig6_radius, Unset):
            fig6_radius = UNSET
        else:
            fig6_radius = self.fig6_radius

        fig7_demos: int | None | Unset
        if isinstance(self.fig7_demos, Unset):
            fig7_demos = UNSET
        else:
            fig7_demos = self.fig7_demos

        runs = self.runs

        episodes = self.episodes

        alpha = self.alpha

        gamma = self.gamma

        epsilon = self.epsilon

        scale = self.scale

        offset = self.offset

        seed = self.seed

        beacon_seed = self.beacon_seed

        beacon_draws = self.beacon_draws

        max_steps = self.max_steps

        baseline = self.baseline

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
        if maze is not UNSET:
            field_dict["maze"] = maze
        if layout is not UNSET:
            field_dict["layout"] = layout
        if analysis_id is not UNSET:
            field_dict["analysis_id"] = analysis_id
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
        if demos is not UNSET:
            field_dict["demos"] = demos
        if radii is not UNSET:
            field_dict["radii"] = radii
        if fig6_radius is not UNSET:
            field_dict["fig6_radius"] = fig6_radius
        if fig7_demos is not UNSET:
            field_dict["fig7_demos"] = fig7_demos
        if runs is not UNSET:
            field_dict["runs"] = runs
        if episodes is not UNSET:
            field_dict["episodes"] = episodes
        if alpha is not UNSET:
            field_dict["alpha"] = alpha
        if gamma is not UNSET:
            field_dict["gamma"] = gamma
        if epsilon is not UNSET:
            field_dict["epsilon"] = epsilon
        if scale is not UNSET:
            field_dict["scale"] = scale
        if offset is not UNSET:
            field_dict["offset"] = offset
        if seed is not UNSET:
            field_dict["seed"] = seed
        if beacon_seed is not UNSET:
            field_dict["beacon_seed"] = beacon_seed
        if beacon_draws is not UNSET:
            field_dict["beacon_draws"] = beacon_draws
        if max_steps is not UNSET:
            field_dict["max_steps"] = max_steps
        if baseline is not UNSET:
            field_dict["baseline"] = baseline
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
        d = dict(src_dict)
        name = d.pop("name", UNSET)

        _maze = d.pop("maze", UNSET)
        maze: RunInMaze | Unset
        if isinstance(_maze,  Unset):
            maze = UNSET
        else:
            maze = RunInMaze(_maze)




        def _parse_layout(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        layout = _parse_layout(d.pop("layout", UNSET))


        def _parse_analysis_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        analysis_id = _parse_analysis_id(d.pop("analysis_id", UNSET))


        _conditions = d.pop("conditions", UNSET)
        conditions: list[RunInConditionsItem] | Unset = UNSET
        if _conditions is not UNSET:
            conditions = []
            for conditions_item_data in _conditions:
                conditions_item = RunInConditionsItem(conditions_item_data)



                conditions.append(conditions_item)


        def _parse_demos(data: object) -> list[int] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                demos_type_0 = cast(list[int], data)

                return demos_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[int] | None | Unset, data)

        demos = _parse_demos(d.pop("demos", UNSET))


        def _parse_radii(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                radii_type_0 = cast(list[float], data)

                return radii_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        radii = _parse_radii(d.pop("radii", UNSET))


        def _parse_fig6_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fig6_radius = _parse_fig6_radius(d.pop("fig6_radius", UNSET))


        def _parse_fig7_demos(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        fig7_demos = _parse_fig7_demos(d.pop("fig7_demos", UNSET))


        runs = d.pop("runs", UNSET)

        episodes = d.pop("episodes", UNSET)

        alpha = d.pop("alpha", UNSET)

        gamma = d.pop("gamma", UNSET)

        epsilon = d.pop("epsilon", UNSET)

        scale = d.pop("scale", UNSET)

        offset = d.pop("offset", UNSET)

        seed = d.pop("seed", UNSET)

        beacon_seed = d.pop("beacon_seed", UNSET)

        beacon_draws = d.pop("beacon_draws", UNSET)

        max_steps = d.pop("max_steps", UNSET)

        baseline = d.pop("baseline", UNSET)

        distance_unit = d.pop("distance_unit", UNSET)

        source_beacons = cast(list[float], d.pop("source_beacons", UNSET))


        _count_target = d.pop("count_target", UNSET)
        count_target: RunInCountTarget | Unset
        if isinstance(_count_target,  Unset):
            count_target = UNSET
        else:
            count_target = RunInCountTarget(_count_target)




        _l_model = d.pop("l_model", UNSET)
        l_model: RunInLModel | Unset
        if isinstance(_l_model,  Unset):
            l_model = UNSET
        else:
            l_model = RunInLModel(_l_model)




        ridge_penalty = d.pop("ridge_penalty", UNSET)

        cv_folds = d.pop("cv_folds", UNSET)

        cv_seed = d.pop("cv_seed", UNSET)

        run_in = cls(
            name=name,
            maze=maze,
            layout=layout,
            analysis_id=analysis_id,
            conditions=conditions,
            demos=demos,
            radii=radii,
            fig6_radius=fig6_radius,
            fig7_demos=fig7_demos,
            runs=runs,
            episodes=episodes,
            alpha=alpha,
            gamma=gamma,
            epsilon=epsilon,
            scale=scale,
            offset=offset,
            seed=seed,
            beacon_seed=beacon_seed,
            beacon_draws=beacon_draws,
            max_steps=max_steps,
            baseline=baseline,
            distance_unit=distance_unit,
            source_beacons=source_beacons,
            count_target=count_target,
            l_model=l_model,
            ridge_penalty=ridge_penalty,
            cv_folds=cv_folds,
            cv_seed=cv_seed,
        )


        run_in.additional_properties = d
        return run_in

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
