"""The whole researcher path on one machine, timed: what the README's quick start and docs/jobs.md promise.

serve -> bot games -> successful demonstrations listed and exported -> ``demoshape verify`` -> an analysis and a
run of the paper's sweep (Fig. 6 and Fig. 7, every condition) through the REST API, watched while it fills in ->
the same run through a Dask cluster -> both compared with ``demoshape reproduce --demos-file`` on the export.

Usage: ``.venv/bin/python scripts/walkthrough.py [--games 20] [--runs 40] [--episodes 100] [--out DIR]``.
Prints one JSON summary (wall times, counts, whether the three results are equal); exits 1 when they differ.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx

from demoshape.tools.dask_local import local_cluster
from demoshape.tools.devserver import free_port, start_server

BIN = Path(sys.executable).parent
TOKEN = "walkthrough-researcher-token"


class Server:
    """``demoshape serve`` with its embedded worker (:func:`demoshape.tools.devserver.start_server`) and an API
    client."""

    def __init__(self, data: Path, env: dict[str, str]) -> None:
        data.mkdir(parents=True, exist_ok=True)
        port = free_port()
        self.url = f"http://127.0.0.1:{port}"
        self.proc = start_server(data, port, env={"DEMOSHAPE_RESEARCHER_TOKEN": TOKEN, **env})
        self.api = httpx.Client(base_url=self.url, timeout=60, headers={"Authorization": f"Bearer {TOKEN}"})

    def get(self, path: str) -> Any:
        return self._json(self.api.get(path))

    def post(self, path: str, body: dict[str, Any]) -> Any:
        return self._json(self.api.post(path, json=body))

    @staticmethod
    def _json(r: httpx.Response) -> Any:
        if r.is_error:  # the API's own error document says what was wrong
            raise RuntimeError(f"{r.request.method} {r.request.url.path}: {r.status_code} {r.text[:500]}")
        return r.json()

    def stop(self) -> None:
        self.api.close()
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(timeout=60)


FINISHED = ("succeeded", "failed", "cancelled")


def _run_job(server: Server, body: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Submits a run, watches it (progress, partial results) and returns (results, what was seen)."""
    start = time.monotonic()
    job = server.post("/api/runs", body)
    seen: list[tuple[int, int, int]] = []  # (done, total, conditions in the results so far), one per poll
    while True:
        job = server.get(f"/api/jobs/{job['id']}")
        partial = server.api.get(job["links"]["results"])  # 404 until the first condition is in
        seen.append((job["done"], job["total"], len(partial.json()["conditions"]) if partial.is_success else 0))
        if job["status"] in FINISHED:
            break
        time.sleep(0.5)
    wall = time.monotonic() - start
    if job["status"] != "succeeded":
        raise RuntimeError(f"run {job['status']}: {job.get('error')}")
    dones = [done for done, _, _ in seen]
    results = server.get(job["links"]["results"])
    return results, {
        "wall_s": round(wall, 1),
        "polls": len(seen),
        "progress_monotone": dones == sorted(dones),
        "done_equals_total_only_at_success": [d == t for d, t, _ in seen] == [False] * (len(seen) - 1) + [True],
        "conditions_seen_while_running": sorted({n for _, _, n in seen[:-1]}),
        "conditions": len(results["conditions"]),
    }


def _numbers(doc: dict[str, Any]) -> list[tuple[Any, ...]]:
    return [(c["name"], c["mean_return"], c["std_return"], c["greedy_return"]) for c in doc["conditions"]]


def _demoshape(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(BIN / "demoshape"), *args], capture_output=True, text=True)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--games", type=int, default=20)
    p.add_argument("--runs", type=int, default=40)
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None, help="keep the data here (default: a temporary folder)")
    args = p.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="walkthrough-"))
    out.mkdir(parents=True, exist_ok=True)
    summary: dict[str, Any] = {"folder": str(out)}
    demos_file = out / "export.jsonl"

    server = Server(out / "data", {})
    try:
        t = time.monotonic()
        bot = _demoshape("bot", "--server", server.url, "--games", str(args.games), "--concurrency", "10", "--json")
        bot.check_returncode()
        summary["bot"] = {"wall_s": round(time.monotonic() - t, 1), **json.loads(bot.stdout)}
        summary["listed_successful"] = server.get("/api/demonstrations?success=true&limit=1")["total"]
        export = server.api.get("/api/demonstrations/export.jsonl", params={"success": "true"})
        export.raise_for_status()
        demos_file.write_text(export.text)
        summary["exported_lines"] = len(export.text.splitlines())

        t = time.monotonic()
        job = server.post("/api/analyses", {"radii": [0, 2, 5, 10]})
        while (job := server.get(f"/api/jobs/{job['id']}"))["status"] not in FINISHED:
            time.sleep(0.3)
        analysis = server.get(job["links"]["analysis"])
        summary["analysis"] = {
            "wall_s": round(time.monotonic() - t, 1),
            "status": job["status"],
            "demonstrations": len(analysis["params"]["episode_ids"]),
            "r2": {r: a["r2"] for r, a in analysis["result"]["radii"].items()},
        }
        body = {
            "maze": "fig3",
            "analysis_id": analysis["id"],
            "demos": [5, 20, 100],
            "runs": args.runs,
            "episodes": args.episodes,
            "seed": args.seed,
        }
        local, summary["run_local"] = _run_job(server, body)
    finally:
        server.stop()

    verify = _demoshape("verify", "--data-dir", str(out / "data"), "--json")
    summary["verify"] = {"rc": verify.returncode, **json.loads(verify.stdout or "{}")}

    with local_cluster(out, workers=os.cpu_count() or 2) as address:
        server = Server(out / "data", {"DEMOSHAPE_DASK_SCHEDULER": address})
        try:
            dask, summary["run_dask"] = _run_job(server, body)
        finally:
            server.stop()

    t = time.monotonic()
    _demoshape(
        "reproduce",
        "--demos-file",
        str(demos_file),
        "--runs",
        str(args.runs),
        "--episodes",
        str(args.episodes),
        "--seed",
        str(args.seed),
        "--out",
        str(out / "reproduce"),
        "--quiet",
    ).check_returncode()
    summary["reproduce_wall_s"] = round(time.monotonic() - t, 1)
    cli = json.loads((out / "reproduce" / "results.json").read_text())
    summary["local_equals_reproduce"] = _numbers(local) == _numbers(cli) and local["config"] == cli["config"]
    summary["dask_equals_local"] = _numbers(dask) == _numbers(local)
    print(json.dumps(summary, indent=2))
    ok = summary["local_equals_reproduce"] and summary["dask_equals_local"] and verify.returncode == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
