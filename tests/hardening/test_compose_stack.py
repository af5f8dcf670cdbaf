"""The compose stack, built and run for real: ``scripts/deploy-test`` (docs/operations.md, "Deploy") installs the
Docker engine, compose v2 and debootstrap where they are missing, builds the base stand-ins, the wheelhouse and
the image, and checks the running stack (health, pages, 20 bot games stored in PostgreSQL, researcher routes,
non-root, a SIGKILL of the app mid-play, the volume across down/up and down -v, missing secrets, a wrong
database URL). It fails, never skips: what it needs it installs, and anything it cannot do is a failure."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_compose_stack_runs_end_to_end() -> None:
    r = subprocess.run(
        ["nice", "-n", "10", sys.executable, str(ROOT / "scripts" / "deploy-test")],
        capture_output=True,
        text=True,
        timeout=3600,
    )
    print(r.stdout)  # the timings and image sizes, shown with -rA or -s
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-3000:]
    assert "[deploy-test] passed in" in r.stdout
