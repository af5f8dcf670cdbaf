from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_kind import JobKind
from ..models.job_status import JobStatus
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.job_out_links import JobOutLinks
  from ..models.job_out_result import JobOutResult





T = TypeVar("T", bound="JobOut")



@_attrs_define
class JobOut:
    """ A job's status and progress. ``runs_*`` and ``episodes_*`` only for runs.

        Attributes:
            id (str):
            kind (JobKind): ``jobs.kind``.
            status (JobStatus): ``jobs.status``.
            done (int):
            total (int):
            progress (float):
            stage (None | str):
            attempts (int):
            eta_s (float | None):
            error (None | str):
            result (JobOutResult):
            links (JobOutLinks):
            created_at (None | str):
            started_at (None | str):
            finished_at (None | str):
            idempotency_key (None | str):
            runs_total (int | None | Unset): runs only: runs over all conditions
            episodes_total (int | None | Unset): runs only: run-episodes over all conditions
            runs_done (int | None | Unset): runs only
            episodes_done (int | None | Unset): runs only
     """

    id: str
    kind: JobKind
    status: JobStatus
    done: int
    total: int
    progress: float
    stage: None | str
    attempts: int
    eta_s: float | None
    error: None | str
    result: JobOutResult
    links: JobOutLinks
    created_at: None | str
    started_at: None | str
    finished_at: None | str
    idempotency_key: None | str
    runs_total: int | None | Unset = UNSET
    episodes_total: int | None | Unset = UNSET
    runs_done: int | None | Unset = UNSET
    episodes_done: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.job_out_links import JobOutLinks # noqa: PLC0415
        from ..models.job_out_result import JobOutResult # noqa: PLC0415
        id = self.id

        kind = self.kind.value

        status = self.status.value

        done = self.done

        total = self.total

        progress = self.progress

        stage: None | str
        stage = self.stage

        attempts = self.attempts

        eta_s: float | None
        eta_s = self.eta_s

        error: None | str
        error = self.error

        result = self.result.to_dict()

        links = self.links.to_dict()

        created_at: None | str
        created_at = self.created_at

        started_at: None | str
        started_at = self.started_at

        finished_at: None | str
        finished_at = self.finished_at

        idempotency_key: None | str
        idempotency_key = self.idempotency_key

        runs_total: int | None | Unset
        if isinstance(self.runs_total, Unset):
            runs_total = UNSET
        else:
            runs_total = self.runs_total

        episodes_total: int | None | Unset
        if isinstance(self.episodes_total, Unset):
            episodes_total = UNSET
        else:
            episodes_total = self.episodes_total

        runs_done: int | None | Unset
        if isinstance(self.runs_done, Unset):
            runs_done = UNSET
        else:
            runs_done = self.runs_done

        episodes_done: int | None | Unset
        if isinstance(self.episodes_done, Unset):
            episodes_done = UNSET
        else:
            episodes_done = self.episodes_done


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "id": id,
            "kind": kind,
            "status": status,
            "done": done,
            "total": total,
            "progress": progress,
            "stage": stage,
            "attempts": attempts,
            "eta_s": eta_s,
            "error": error,
            "result": result,
            "links": links,
            "created_at": created_at,
            "started_at": started_at,
            "finished_at": finished_at,
            "idempotency_key": idempotency_key,
        })
        if runs_total is not UNSET:
            field_dict["runs_total"] = runs_total
        if episodes_total is not UNSET:
            field_dict["episodes_total"] = episodes_total
        if runs_done is not UNSET:
            field_dict["runs_done"] = runs_done
        if episodes_done is not UNSET:
            field_dict["episodes_done"] = episodes_done

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.job_out_links import JobOutLinks # noqa: PLC0415
        from ..models.job_out_result import JobOutResult # noqa: PLC0415
        d = dict(src_dict)
        id = d.pop("id")

        kind = JobKind(d.pop("kind"))




        status = JobStatus(d.pop("status"))




        done = d.pop("done")

        total = d.pop("total")

        progress = d.pop("progress")

        def _parse_stage(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        stage = _parse_stage(d.pop("stage"))


        attempts = d.pop("attempts")

        def _parse_eta_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eta_s = _parse_eta_s(d.pop("eta_s"))


        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        result = JobOutResult.from_dict(d.pop("result"))




        links = JobOutLinks.from_dict(d.pop("links"))




        def _parse_created_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        created_at = _parse_created_at(d.pop("created_at"))


        def _parse_started_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        started_at = _parse_started_at(d.pop("started_at"))


        def _parse_finished_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        def _parse_idempotency_key(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        idempotency_key = _parse_idempotency_key(d.pop("idempotency_key"))


        def _parse_runs_total(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        runs_total = _parse_runs_total(d.pop("runs_total", UNSET))


        def _parse_episodes_total(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        episodes_total = _parse_episodes_total(d.pop("episodes_total", UNSET))


        def _parse_runs_done(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        runs_done = _parse_runs_done(d.pop("runs_done", UNSET))


        def _parse_episodes_done(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        episodes_done = _parse_episodes_done(d.pop("episodes_done", UNSET))


        job_out = cls(
            id=id,
            kind=kind,
            status=status,
            done=done,
            total=total,
            progress=progress,
            stage=stage,
            attempts=attempts,
            eta_s=eta_s,
            error=error,
            result=result,
            links=links,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
            idempotency_key=idempotency_key,
            runs_total=runs_total,
            episodes_total=episodes_total,
            runs_done=runs_done,
            episodes_done=episodes_done,
        )


        job_out.additional_properties = d
        return job_out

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
