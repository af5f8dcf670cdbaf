from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.condition_summary import ConditionSummary
  from ..models.maze_brief import MazeBrief
  from ..models.run_summary_analyses_type_0_item import RunSummaryAnalysesType0Item
  from ..models.run_summary_config_type_0 import RunSummaryConfigType0
  from ..models.run_summary_demonstrations_type_0 import RunSummaryDemonstrationsType0
  from ..models.run_summary_scorecard_type_0 import RunSummaryScorecardType0
  from ..models.run_summary_timing_type_0 import RunSummaryTimingType0





T = TypeVar("T", bound="RunSummary")



@_attrs_define
class RunSummary:
    """ Without results only ``id``, ``name``, ``has_results``, ``partial`` and ``conditions`` are present.

        Attributes:
            id (str):
            name (str):
            has_results (bool):
            partial (bool):
            conditions (list[ConditionSummary]):
            maze (MazeBrief | None | Unset):
            config (None | RunSummaryConfigType0 | Unset):
            demonstrations (None | RunSummaryDemonstrationsType0 | Unset):
            analyses (list[RunSummaryAnalysesType0Item] | None | Unset):
            timing (None | RunSummaryTimingType0 | Unset):
            scorecard (None | RunSummaryScorecardType0 | Unset):
     """

    id: str
    name: str
    has_results: bool
    partial: bool
    conditions: list[ConditionSummary]
    maze: MazeBrief | None | Unset = UNSET
    config: None | RunSummaryConfigType0 | Unset = UNSET
    demonstrations: None | RunSummaryDemonstrationsType0 | Unset = UNSET
    analyses: list[RunSummaryAnalysesType0Item] | None | Unset = UNSET
    timing: None | RunSummaryTimingType0 | Unset = UNSET
    scorecard: None | RunSummaryScorecardType0 | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.condition_summary import ConditionSummary # noqa: PLC0415
        from ..models.maze_brief import MazeBrief # noqa: PLC0415
        from ..models.run_summary_analyses_type_0_item import RunSummaryAnalysesType0Item # noqa: PLC0415
        from ..models.run_summary_config_type_0 import RunSummaryConfigType0 # noqa: PLC0415
        from ..models.run_summary_demonstrations_type_0 import RunSummaryDemonstrationsType0 # noqa: PLC0415
        from ..models.run_summary_scorecard_type_0 import RunSummaryScorecardType0 # noqa: PLC0415
        from ..models.run_summary_timing_type_0 import RunSummaryTimingType0 # noqa: PLC0415
        id = self.id

        name = self.name

        has_results = self.has_results

        partial = self.partial

        conditions = []
        for conditions_item_data in self.conditions:
            conditions_item = conditions_item_data.to_dict()
            conditions.append(conditions_item)



        maze: dict[str, Any] | None | Unset
        if isinstance(self.maze, Unset):
            maze = UNSET
        elif isinstance(self.maze, MazeBrief):
            maze = self.maze.to_dict()
        else:
            maze = self.maze

        config: dict[str, Any] | None | Unset
        if isinstance(self.config, Unset):
            config = UNSET
        elif isinstance(self.config, RunSummaryConfigType0):
            config = self.config.to_dict()
        else:
            config = self.config

        demonstrations: dict[str, Any] | None | Unset
        if isinstance(self.demonstrations, Unset):
            demonstrations = UNSET
        elif isinstance(self.demonstrations, RunSummaryDemonstrationsType0):
            demonstrations = self.demonstrations.to_dict()
        else:
            demonstrations = self.demonstrations

        analyses: list[dict[str, Any]] | None | Unset
        if isinstance(self.analyses, Unset):
            analyses = UNSET
        elif isinstance(self.analyses, list):
            analyses = []
            for analyses_type_0_item_data in self.analyses:
                analyses_type_0_item = analyses_type_0_item_data.to_dict()
                analyses.append(analyses_type_0_item)


        else:
            analyses = self.analyses

        timing: dict[str, Any] | None | Unset
        if isinstance(self.timing, Unset):
            timing = UNSET
        elif isinstance(self.timing, RunSummaryTimingType0):
            timing = self.timing.to_dict()
        else:
            timing = self.timing

        scorecard: dict[str, Any] | None | Unset
        if isinstance(self.scorecard, Unset):
            scorecard = UNSET
        elif isinstance(self.scorecard, RunSummaryScorecardType0):
            scorecard = self.scorecard.to_dict()
        else:
            scorecard = self.scorecard


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "name": name,
            "has_results": has_results,
            "partial": partial,
            "conditions": conditions,
        })
        if maze is not UNSET:
            field_dict["maze"] = maze
        if config is not UNSET:
            field_dict["config"] = config
        if demonstrations is not UNSET:
            field_dict["demonstrations"] = demonstrations
        if analyses is not UNSET:
            field_dict["analyses"] = analyses
        if timing is not UNSET:
            field_dict["timing"] = timing
        if scorecard is not UNSET:
            field_dict["scorecard"] = scorecard

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.condition_summary import ConditionSummary # noqa: PLC0415
        from ..models.maze_brief import MazeBrief # noqa: PLC0415
        from ..models.run_summary_analyses_type_0_item import RunSummaryAnalysesType0Item # noqa: PLC0415
        from ..models.run_summary_config_type_0 import RunSummaryConfigType0 # noqa: PLC0415
        from ..models.run_summary_demonstrations_type_0 import RunSummaryDemonstrationsType0 # noqa: PLC0415
        from ..models.run_summary_scorecard_type_0 import RunSummaryScorecardType0 # noqa: PLC0415
        from ..models.run_summary_timing_type_0 import RunSummaryTimingType0 # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        name = d.pop("name")

        has_results = d.pop("has_results")

        partial = d.pop("partial")

        conditions = []
        _conditions = d.pop("conditions")
        for conditions_item_data in (_conditions):
            conditions_item = ConditionSummary.from_dict(conditions_item_data)



            conditions.append(conditions_item)


        def _parse_maze(data: object) -> MazeBrief | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                maze_type_0 = MazeBrief.from_dict(data)



                return maze_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MazeBrief | None | Unset, data)

        maze = _parse_maze(d.pop("maze", UNSET))


        def _parse_config(data: object) -> None | RunSummaryConfigType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                config_type_0 = RunSummaryConfigType0.from_dict(data)



                return config_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RunSummaryConfigType0 | Unset, data)

        config = _parse_config(d.pop("config", UNSET))


        def _parse_demonstrations(data: object) -> None | RunSummaryDemonstrationsType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                demonstrations_type_0 = RunSummaryDemonstrationsType0.from_dict(data)



                return demonstrations_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RunSummaryDemonstrationsType0 | Unset, data)

        demonstrations = _parse_demonstrations(d.pop("demonstrations", UNSET))


        def _parse_analyses(data: object) -> list[RunSummaryAnalysesType0Item] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                analyses_type_0 = []
                _analyses_type_0 = data
                for analyses_type_0_item_data in (_analyses_type_0):
                    analyses_type_0_item = RunSummaryAnalysesType0Item.from_dict(analyses_type_0_item_data)



                    analyses_type_0.append(analyses_type_0_item)

                return analyses_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[RunSummaryAnalysesType0Item] | None | Unset, data)

        analyses = _parse_analyses(d.pop("analyses", UNSET))


        def _parse_timing(data: object) -> None | RunSummaryTimingType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                timing_type_0 = RunSummaryTimingType0.from_dict(data)



                return timing_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RunSummaryTimingType0 | Unset, data)

        timing = _parse_timing(d.pop("timing", UNSET))


        def _parse_scorecard(data: object) -> None | RunSummaryScorecardType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                scorecard_type_0 = RunSummaryScorecardType0.from_dict(data)



                return scorecard_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RunSummaryScorecardType0 | Unset, data)

        scorecard = _parse_scorecard(d.pop("scorecard", UNSET))


        run_summary = cls(
            id=id,
            name=name,
            has_results=has_results,
            partial=partial,
            conditions=conditions,
            maze=maze,
            config=config,
            demonstrations=demonstrations,
            analyses=analyses,
            timing=timing,
            scorecard=scorecard,
        )


        run_summary.additional_properties = d
        return run_summary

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
