from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.withdrawal_out_subject import WithdrawalOutSubject
from typing import cast

if TYPE_CHECKING:
  from ..models.marked_out import MarkedOut
  from ..models.withdrawal_out_report import WithdrawalOutReport





T = TypeVar("T", bound="WithdrawalOut")



@_attrs_define
class WithdrawalOut:
    """ 
        Attributes:
            id (str):
            at (None | str):
            actor (str):
            subject (WithdrawalOutSubject):
            report (WithdrawalOutReport): players, sessions, games, episodes deleted; analyses... marked
            nothing_left (bool): true when nothing was found to delete (e.g. a repeated request)
            marked (list[MarkedOut]):
            unreachable (list[str]): where copies may remain that the server cannot reach
     """

    id: str
    at: None | str
    actor: str
    subject: WithdrawalOutSubject
    report: WithdrawalOutReport
    nothing_left: bool
    marked: list[MarkedOut]
    unreachable: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.marked_out import MarkedOut # noqa: PLC0415
        from ..models.withdrawal_out_report import WithdrawalOutReport # noqa: PLC0415
        id = self.id

        at: None | str
        at = self.at

        actor = self.actor

        subject = self.subject.value

        report = self.report.to_dict()

        nothing_left = self.nothing_left

        marked = []
        for marked_item_data in self.marked:
            marked_item = marked_item_data.to_dict()
            marked.append(marked_item)



        unreachable = self.unreachable




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "at": at,
            "actor": actor,
            "subject": subject,
            "report": report,
            "nothing_left": nothing_left,
            "marked": marked,
            "unreachable": unreachable,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.marked_out import MarkedOut # noqa: PLC0415
        from ..models.withdrawal_out_report import WithdrawalOutReport # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        def _parse_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        at = _parse_at(d.pop("at"))


        actor = d.pop("actor")

        subject = WithdrawalOutSubject(d.pop("subject"))




        report = WithdrawalOutReport.from_dict(d.pop("report"))




        nothing_left = d.pop("nothing_left")

        marked = []
        _marked = d.pop("marked")
        for marked_item_data in (_marked):
            marked_item = MarkedOut.from_dict(marked_item_data)



            marked.append(marked_item)


        unreachable = cast(list[str], d.pop("unreachable"))


        withdrawal_out = cls(
            id=id,
            at=at,
            actor=actor,
            subject=subject,
            report=report,
            nothing_left=nothing_left,
            marked=marked,
            unreachable=unreachable,
        )


        withdrawal_out.additional_properties = d
        return withdrawal_out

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
