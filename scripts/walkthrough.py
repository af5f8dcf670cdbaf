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
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

BIN = Path(sys.executable).parent
TOKEN = "walkthrough-researcher-token"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _http(method: str, url: str, body: Any = None, token: bool = True, raw: bool = False) -> Any:
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", "application/json")
    if token:
        req.add_header("Authorization", f"Bearer {TOKEN}")
    with urllib.request.urlopen(req, timeout=60) as r:
        answer = r.read()
    return answer.decode() if raw else json.loads(answer)


class Server:
    """``demoshape serve`` with its embedded worker, in its own process group."""

    def __init__(self, data: Path, env: dict[str, str]) -> None:
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc = subprocess.Popen([str(BIN / "demoshape"), "serve", "--port", str(self.port), "--data-dir",
                                      str(data)], env={**os.environ, "DEMOSHAPE_RESEARCHER_TOKEN": TOKEN, **env},
                                     start_new_session=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                _http("GET", f"{self.url}/api/health", token=False)
                return
            except OSError:
                time.sleep(0.2)
        raise RuntimeError("server did not start")

    def stop(self) -> None:
        os.killpg(self.proc.pid, signal.SIGTERM)
        self.proc.wait(timeout=60)


def _run_job(server: Server, body: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Submits a run, watches it (progress, partial results) and returns (results, what was seen)."""
    start = time.monotonic()
    job = _http("POST", f"{server.url}/api/runs", body)
    seen: list[tuple[float, int, int, int]] = []  # (t, done, total, conditions in results so far)
    while True:
        job = _http("GET", f"{server.url}/api/jobs/{job['id']}")
        conditions = 0
        if job["status"] in ("running", "succeeded"):
            try:
                partial = _http("GET", f"{server.url}{job['links']['results']}")
                conditions = len(partial.get("conditions", []))
            except OSError:
                pass
        seen.append((time.monotonic() - start, job["done"], job["total"], conditions))
        if job["status"] in ("succeeded", "failed", "cancelled"):
            break
        time.sleep(0.5)
    wall = time.monotonic() - start
    if job["status"] != "succeeded":
        raise RuntimeError(f"run {job['status']}: {job.get('error')}")
    dones = [s[1] for s in seen]
    results = _http("GET", f"{server.url}{job['links']['results']}")
    return results, {
        "wall_s": round(wall, 1),
        "polls": len(seen),
        "progress_monotone": dones == sorted(dones),
        "done_equals_total_only_at_success": all((d == t) == (i == len(seen) - 1) for i, (_, d, t, _) in
                                                 enumerate(seen)),
        "conditions_seen_while_running": sorted({s[3] for s in seen[:-1]}),
        "conditions": len(results["conditions"]),
    }


def _same(a: dict[str, Any], b: dict[str, Any]) -> bool:
    return [(c["name"], c["mean_return"], c["std_return"], c["greedy_return"]) for c in a["conditions"]] == \
        [(c["name"], c["mean_return"], c["std_return"], c["greedy_return"]) for c in b["conditions"]]


def _dask_cluster(folder: Path, workers: int) -> tuple[str, list[subprocess.Popen[bytes]]]:
    info = folder / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    procs = [subprocess.Popen([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--dashboard-address", "127.0.0.1:0", "--scheduler-file", str(info)],
                              cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    deadline = time.monotonic() + 60
    while not info.exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    address = json.loads(info.read_text())["address"]
    procs.append(subprocess.Popen([str(BIN / "dask"), "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                                   "--nworkers", str(workers), "--dashboard-address", "127.0.0.1:0",
                                   "--local-directory", str(folder)],
                                  cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    time.sleep(3)
    return address, procs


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

    server = Server(out / "data", {})
    try:
        t = time.monotonic()
        bot = subprocess.run([str(BIN / "demoshape"), "bot", "--server", server.url, "--games", str(args.games),
                              "--concurrency", "10", "--json"], check=True, capture_output=True, text=True)
        summary["bot"] = {"wall_s": round(time.monotonic() - t, 1), **json.loads(bot.stdout)}
        listed = _http("GET", f"{server.url}/api/demonstrations?success=true&limit=1", token=False)
        summary["listed_successful"] = listed["total"]
        export = _http("GET", f"{server.url}/api/demonstrations/export.jsonl?success=true", token=False, raw=True)
        demos_file = out / "export.jsonl"
        demos_file.write_text(export)
        summary["exported_lines"] = len(export.splitlines())

        t = time.monotonic()
        analysis_job = _http("POST", f"{server.url}/api/analyses", {"radii": [0, 2, 5, 10]})
        while (job := _http("GET", f"{server.url}/api/jobs/{analysis_job['id']}"))["status"] in ("queued",
                                                                                                  "running"):
            time.sleep(0.3)
        analysis = _http("GET", f"{server.url}{job['links']['analysis']}")
        summary["analysis"] = {"wall_s": round(time.monotonic() - t, 1), "status": job["status"],
                               "demonstrations": len(analysis["params"]["episode_ids"]),
                               "r2": {r: a["r2"] for r, a in analysis["result"]["radii"].items()}}
        body = {"maze": "fig3", "analysis_id": analysis["id"], "demos": [5, 20, 100], "runs": args.runs,
                "episodes": args.episodes,
                "seed": args.seed}
        local, summary["run_local"] = _run_job(server, body)
    finally:
        server.stop()

    verify = subprocess.run([str(BIN / "demoshape"), "verify", "--data-dir", str(out / "data"), "--json"],
                            capture_output=True, text=True)
    summary["verify"] = {"rc": verify.returncode, **json.loads(verify.stdout or "{}")}

    address, cluster = _dask_cluster(out, workers=os.cpu_count() or 2)
    server = Server(out / "data", {"DEMOSHAPE_DASK_SCHEDULER": address})
    try:
        dask, summary["run_dask"] = _run_job(server, body)
    finally:
        server.stop()
        for proc in reversed(cluster):
            proc.terminate()
            proc.wait(timeout=30)

    t = time.monotonic()
    subprocess.run([str(BIN / "demoshape"), "reproduce", "--demos-file", str(demos_file), "--runs", str(args.runs),
                    "--episodes", str(args.episodes), "--seed", str(args.seed), "--out", str(out / "reproduce"),
                    "--quiet"], check=True, capture_output=True)
    summary["reproduce_wall_s"] = round(time.monotonic() - t, 1)
    cli = json.loads((out / "reproduce" / "results.json").read_text())
    summary["local_equals_reproduce"] = _same(local, cli) and local["config"] == cli["config"]
    summary["dask_equals_local"] = _same(dask, local)
    print(json.dumps(summary, indent=2))
    return 0 if summary["local_equals_reproduce"] and summary["dask_equals_local"] and verify.returncode == 0 \
        else 1


if __name__ == "__main__":
    sys.exit(main())
