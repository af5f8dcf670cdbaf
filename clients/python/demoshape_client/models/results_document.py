from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.results_document_analyses_item import ResultsDocumentAnalysesItem
  from ..models.results_document_conditions_item import ResultsDocumentConditionsItem
  from ..models.results_document_config import ResultsDocumentConfig
  from ..models.results_document_demonstrations import ResultsDocumentDemonstrations
  from ..models.results_document_maze import ResultsDocumentMaze
  from ..models.results_document_scorecard_type_0 import ResultsDocumentScorecardType0
  from ..models.results_document_timing import ResultsDocumentTiming





T = TypeVar("T", bound="ResultsDocument")



@_attrs_define
class ResultsDocument:
    """ ``results.json`` (docs/formats.md); ``partial`` is true while the run is still going.

        Attributes:
            config (ResultsDocumentConfig):
            maze (ResultsDocumentMaze):
            demonstrations (ResultsDocumentDemonstrations):
            analyses (list[ResultsDocumentAnalysesItem]):
            conditions (list[ResultsDocumentConditionsItem]):
            timing (ResultsDocumentTiming):
            scorecard (None | ResultsDocumentScorecardType0 | Unset): the transfer scorecard (docs/formats.md)
            partial (bool | None | Unset): present (true) only in a partial document
     """

    config: ResultsDocumentConfig
    maze: ResultsDocumentMaze
    demonstrations: ResultsDocumentDemonstrations
    analyses: list[ResultsDocumentAnalysesItem]
    conditions: list[ResultsDocumentConditionsItem]
    timing: ResultsDocumentTiming
    scorecard: None | ResultsDocumentScorecardType0 | Unset = UNSET
    partial: bool | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.results_document_analyses_item import ResultsDocumentAnalysesItem # noqa: PLC0415
        from ..models.results_document_conditions_item import ResultsDocumentConditionsItem # noqa: PLC0415
        from ..models.results_document_config import ResultsDocumentConfig # noqa: PLC0415
        from ..models.results_document_demonstrations import ResultsDocumentDemonstrations # noqa: PLC0415
        from ..models.results_document_maze import ResultsDocumentMaze # noqa: PLC0415
        from ..models.results_document_scorecard_type_0 import ResultsDocumentScorecardType0 # noqa: PLC0415
        from ..models.results_document_timing import ResultsDocumentTiming # noqa: PLC0415
        config = self.config.to_dict()

        maze = self.maze.to_dict()

        demonstrations = self.demonstrations.to_dict()

        analyses = []
        for analyses_item_data in self.analyses:
            analyses_item = analyses_item_data.to_dict()
            analyses.append(analyses_item)



        conditions = []
        for conditions_item_data in self.conditions:
            conditions_item = conditions_item_data.to_dict()
            conditions.append(conditions_item)



        timing = self.timing.to_dict()

        scorecard: dict[str, Any] | None | Unset
        if isinstance(self.scorecard, Unset):
            scorecard = UNSET
        elif isinstance(self.scorecard, ResultsDocumentScorecardType0):
            scorecard = self.scorecard.to_dict()
        else:
            scorecard = self.scorecard

        partial: bool | None | Unset
        if isinstance(self.partial, Unset):
            partial = UNSET
        else:
            partial = self.partial


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "config": config,
            "maze": maze,
            "demonstrations": demonstrations,
            "analyses": analyses,
            "conditions": conditions,
            "timing": timing,
        })
        if scorecard is not UNSET:
            field_dict["scorecard"] = scorecard
        if partial is not UNSET:
            field_dict["partial"] = partial

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.results_document_analyses_item import ResultsDocumentAnalysesItem # noqa: PLC0415
        from ..models.results_document_conditions_item import ResultsDocumentConditionsItem # noqa: PLC0415
        from ..models.results_document_config import ResultsDocumentConfig # noqa: PLC0415
        from ..models.results_document_demonstrations import ResultsDocumentDemonstrations # noqa: PLC0415
        from ..models.results_document_maze import ResultsDocumentMaze # noqa: PLC0415
        from ..models.results_document_scorecard_type_0 import ResultsDocumentScorecardType0 # noqa: PLC0415
        from ..models.results_document_timing import ResultsDocumentTiming # noqa: PLC0415
        d = dict(src_dict)
        config = ResultsDocumentConfig.from_dict(d.pop("config"))




        maze = ResultsDocumentMaze.from_dict(d.pop("maze"))




        demonstrations = ResultsDocumentDemonstrations.from_dict(d.pop("demonstrations"))




        analyses = []
        _analyses = d.pop("analyses")
        for analyses_item_data in (_analyses):
            analyses_item = ResultsDocumentAnalysesItem.from_dict(analyses_item_data)



            analyses.append(analyses_item)


        conditions = []
        _conditions = d.pop("conditions")
        for conditions_item_data in (_conditions):
            conditions_item = ResultsDocumentConditionsItem.from_dict(conditions_item_data)



            conditions.append(conditions_item)


        timing = ResultsDocumentTiming.from_dict(d.pop("timing"))




        def _parse_scorecard(data: object) -> None | ResultsDocumentScorecardType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                scorecard_type_0 = ResultsDocumentScorecardType0.from_dict(data)



                return scorecard_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ResultsDocumentScorecardType0 | Unset, data)

        scorecard = _parse_scorecard(d.pop("scorecard", UNSET))


        def _parse_partial(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        partial = _parse_partial(d.pop("partial", UNSET))


        results_document = cls(
            config=config,
            maze=maze,
            demonstrations=demonstrations,
            analyses=analyses,
            conditions=conditions,
            timing=timing,
            scorecard=scorecard,
            partial=partial,
        )


        results_document.additional_properties = d
        return results_document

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
