"""Job rows under races: claims are exclusive, a late heartbeat never undoes the end, progress never goes down."""

from __future__ import annotations

from demoshape.storage import jobs
from demoshape.storage.db import make_engine, make_sessionmaker, upgrade
from demoshape.storage.models import Job


def _some(job: Job | None) -> Job:
    assert job is not None
    return job


def test_claim_beat_finish_and_the_races_between_them(database_url: str) -> None:
    engine = make_engine(database_url)
    upgrade(engine)
    maker = make_sessionmaker(engine)
    with maker.begin() as db:
        job_id = jobs.create_job(db, kind="run", params={}, total=100).id
    with maker.begin() as db:
        assert jobs.claim_next(db, "a") is not None
    with maker.begin() as db:
        assert jobs.claim_next(db, "b") is None  # nothing else queued: the job is a's
        assert jobs.heartbeat(db, job_id, "b", 50, "x") == (False, False)
        assert jobs.heartbeat(db, job_id, "a", 60, "x") == (True, False)
        assert jobs.heartbeat(db, job_id, "a", 40, "x") == (True, False)
        assert jobs.heartbeat(db, job_id, "a", 500, "x") == (True, False)
    with maker() as db:
        assert _some(jobs.get_job(db, job_id)).done == 99  # never down, never the total before success
    with maker.begin() as db:
        jobs.request_cancel(db, job_id)
        assert jobs.heartbeat(db, job_id, "a", 70, "x") == (True, True)
        assert not jobs.finish(db, job_id, "b", "succeeded")
        assert jobs.finish(db, job_id, "a", "succeeded")
        assert jobs.heartbeat(db, job_id, "a", 10, "late") == (False, False)
    with maker() as db:
        job = _some(jobs.get_job(db, job_id))
        assert (job.status, job.done, job.total) == ("succeeded", 100, 100)
    engine.dispose()


def test_cancel_a_queued_job_and_requeue_a_stale_one(database_url: str) -> None:
    engine = make_engine(database_url)
    upgrade(engine)
    maker = make_sessionmaker(engine)
    with maker.begin() as db:
        first = jobs.create_job(db, kind="run", params={}, total=10).id
        second = jobs.create_job(db, kind="run", params={}, total=10).id
    with maker.begin() as db:
        assert _some(jobs.request_cancel(db, second)).status == "cancelled"
        assert _some(jobs.claim_next(db, "w")).id == first
    with maker.begin() as db:
        assert jobs.requeue_stale(db, jobs.stale_cutoff(-1)) == 1  # its heartbeat is older than "now + 1 s"
        assert _some(jobs.get_job(db, first)).status == "queued"
        assert _some(jobs.claim_next(db, "v")).attempts == 2
    engine.dispose()
