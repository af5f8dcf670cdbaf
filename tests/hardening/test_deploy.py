"""The deployment files, checked offline (no Docker engine here): the compose file against the compose-spec JSON
schema, its required secrets failing fast, health checks, the volume; the Dockerfile's base, user and command."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
COMPOSE = ROOT / "docker-compose.yml"
DOCKERFILE = ROOT / "Dockerfile"
REQUIRED = ("DEMOSHAPE_RESEARCHER_TOKEN", "POSTGRES_PASSWORD")
_VAR = re.compile(r"\$\{(?P<name>[A-Za-z_][A-Za-z0-9_]*)(?:(?P<op>:\?|:-|\?|-)(?P<arg>[^}]*))?\}")


def interpolate(value: str, env: dict[str, str]) -> str:
    """Compose's variable interpolation (``${VAR}``, ``${VAR:-default}``, ``${VAR:?error}``)."""

    def one(m: re.Match[str]) -> str:
        name, op, arg = m["name"], m["op"], m["arg"]
        have = env.get(name)
        if op in (":?", "?") and (have is None or (op == ":?" and have == "")):
            raise ValueError(f"required variable {name} is missing a value: {arg}")
        if op in (":-", "-") and (have is None or (op == ":-" and have == "")):
            return arg
        return have or ""

    return _VAR.sub(one, value)


def _strings(node: object) -> list[str]:
    if isinstance(node, str):
        return [node]
    if isinstance(node, dict):
        return [s for v in node.values() for s in _strings(v)]
    if isinstance(node, list):
        return [s for v in node for s in _strings(v)]
    return []


def _validate(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "check_jsonschema", "--builtin-schema", "vendor.compose-spec", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_compose_file_matches_the_compose_spec() -> None:
    r = _validate(COMPOSE)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_schema_check_does_catch_a_broken_file(tmp_path: Path) -> None:
    broken = yaml.safe_load(COMPOSE.read_text())
    broken["services"]["app"]["helthcheck"] = broken["services"]["app"].pop("healthcheck")
    broken["services"]["db"]["ports"] = "5432"
    path = tmp_path / "docker-compose.yml"
    path.write_text(yaml.safe_dump(broken))
    assert _validate(path).returncode != 0


def test_required_secrets_fail_fast_and_the_scheduler_is_optional() -> None:
    compose = yaml.safe_load(COMPOSE.read_text())
    text = COMPOSE.read_text()
    for name in REQUIRED:
        uses = re.findall(r"\$\{" + name + r"([^}]*)\}", text)
        assert uses and all(u.startswith(":?") and len(u) > 3 for u in uses), (name, uses)
    assert re.search(r"\$\{DEMOSHAPE_DASK_SCHEDULER:-[^}]*\}", text)
    strings = _strings(compose)
    full = {"DEMOSHAPE_RESEARCHER_TOKEN": "t" * 40, "POSTGRES_PASSWORD": "pw"}
    resolved = [interpolate(s, full) for s in strings]  # everything set: resolves
    assert "postgresql+psycopg://demoshape:pw@db:5432/demoshape" in resolved
    for missing in REQUIRED:
        env = {k: v for k, v in full.items() if k != missing}
        for env_case in (env, {**env, missing: ""}):
            with pytest.raises(ValueError, match=missing):
                [interpolate(s, env_case) for s in strings]


def test_services_volume_and_health_checks() -> None:
    compose = yaml.safe_load(COMPOSE.read_text())
    app, db = compose["services"]["app"], compose["services"]["db"]
    assert db["image"] == "postgres:15"
    assert app["build"] == "." and app["depends_on"]["db"]["condition"] == "service_healthy"
    for service in (app, db):
        assert service["healthcheck"]["test"] and service["healthcheck"]["interval"]
    assert "pg_isready" in " ".join(db["healthcheck"]["test"])
    assert "/api/health" in " ".join(app["healthcheck"]["test"])
    volume, _, target = db["volumes"][0].partition(":")
    assert volume in compose["volumes"] and target == "/var/lib/postgresql/data"
    assert app["environment"]["DEMOSHAPE_DATABASE_URL"].startswith("postgresql+psycopg://")


def test_dockerfile_base_user_command_and_context() -> None:
    joined = DOCKERFILE.read_text().replace("\\\n", " ")  # continuation lines joined
    lines = [ln.strip() for ln in joined.splitlines() if ln.strip() and not ln.startswith("#")]
    assert lines[0] == "FROM python:3.11-slim"
    users = [ln.split()[1] for ln in lines if ln.startswith("USER ")]
    assert users and users[-1] not in ("root", "0")
    cmd = [ln for ln in lines if ln.startswith("CMD ")][-1]
    assert '"serve"' in cmd and '"--host", "0.0.0.0"' in cmd
    assert any(ln.startswith("HEALTHCHECK") for ln in lines)
    for ln in lines:
        if ln.startswith("COPY "):
            for src in ln.split()[1:-1]:
                assert (ROOT / src).exists(), src
    # server/app.py serves web/ and storage/db.py finds its migrations next to the sources: an editable install
    # from the copied tree keeps them there (a plain install would put the packages in site-packages without them)
    assert any(re.match(r"RUN pip install (--\S+ )*-e \.", ln) for ln in lines)
    copied = {src for ln in lines if ln.startswith("COPY ") for src in ln.split()[1:-1]}
    assert {"web", "storage", "server", "demoshape", "pyproject.toml"} <= copied
    ignored = (ROOT / ".dockerignore").read_text().split()
    for must in (".git", ".venv", "data", ".env"):
        assert must in ignored
