"""The deployment files, checked offline (no Docker engine here): the compose file against the compose-spec JSON
schema, its required secrets failing fast, health checks, the volume; the Dockerfile's base, user and command; and
the install the Dockerfile makes (a normal, non-editable one of what it copies) serving and migrating by itself."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
import yaml
from alembic.script import ScriptDirectory

from demoshape.storage.db import alembic_config
from demoshape.storage.models import Base
from demoshape.tools.devserver import free_port, wait_healthy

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


def _dockerfile_lines() -> list[str]:
    joined = DOCKERFILE.read_text().replace("\\\n", " ")  # continuation lines joined
    return [ln.strip() for ln in joined.splitlines() if ln.strip() and not ln.startswith("#")]


def _copied() -> list[str]:
    """The sources the Dockerfile copies into the image (the first arguments of its COPY lines)."""
    return [src for ln in _dockerfile_lines() if ln.startswith("COPY ") for src in ln.split()[1:-1]]


def test_dockerfile_base_user_command_and_context() -> None:
    lines = _dockerfile_lines()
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
    # what the image installs from them is checked by test_a_normal_install_serves_the_pages_and_migrates
    assert {"web", "storage", "server", "demoshape", "pyproject.toml"} <= set(_copied())
    ignored = (ROOT / ".dockerignore").read_text().split()
    for must in (".git", ".venv", "data", ".env"):
        assert must in ignored


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A wheel built from exactly what the Dockerfile copies, installed (not editable, no dependencies) into a
    folder of its own; the dependencies come from this environment."""
    base = tmp_path_factory.mktemp("install")
    src, wheels, site = base / "src", base / "wheels", base / "site"
    src.mkdir()
    for name in _copied():
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(ROOT / name, src / name)
    pip = [sys.executable, "-m", "pip", "-q", "--disable-pip-version-check"]
    subprocess.run([*pip, "wheel", "--no-deps", "-w", str(wheels), str(src)], check=True, timeout=600)
    (wheel,) = wheels.glob("demoshape-*.whl")
    subprocess.run([*pip, "install", "--no-deps", "--target", str(site), str(wheel)], check=True, timeout=600)
    return site


def _env(site: Path, data_dir: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("DEMOSHAPE_")}
    return env | {
        "PYTHONPATH": str(site),  # ahead of this environment's editable install of the repository
        "DEMOSHAPE_DATA_DIR": str(data_dir),
        "DEMOSHAPE_RESEARCHER_TOKEN": "t" * 32,
        "DEMOSHAPE_EMBEDDED_WORKER": "false",
    }


def test_the_install_holds_one_name_and_imports_from_itself(installed: Path, tmp_path: Path) -> None:
    tops = {p.name for p in installed.iterdir() if p.name not in ("bin", "__pycache__")}
    assert tops == {"demoshape", "demoshape-0.1.0.dist-info"}  # no generic "server" or "storage" in site-packages
    code = (
        "import importlib, json; from importlib import resources\n"
        "names = ['demoshape', 'demoshape.cli', 'demoshape.core.flappy', 'demoshape.server.app',"
        " 'demoshape.storage.db', 'demoshape.storage.migrations', 'demoshape.web']\n"
        "mods = {n: importlib.import_module(n) for n in names}\n"
        "files = {n: [m.__file__] if m.__file__ else list(m.__path__) for n, m in mods.items()}\n"
        "files['web'] = [str(resources.files('demoshape.web') / 'index.html')]\n"
        "files['layout'] = [str(resources.files('demoshape.core.layouts') / 'cliff-walk.txt')]\n"
        "print(json.dumps(files))"
    )  # the migrations (like web/dashboard) are a namespace package: a __path__, no __file__
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, env=_env(installed, tmp_path), capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    for name, files in json.loads(out.stdout).items():
        assert files and all(Path(f).is_relative_to(installed) and Path(f).exists() for f in files), (name, files)


@pytest.fixture
def served(installed: Path, tmp_path: Path) -> Iterator[tuple[str, Path]]:
    """``python -m demoshape.cli serve`` of the install, run from a folder outside the repository."""
    marker = "<!-- the installed copy -->"
    with (installed / "demoshape" / "web" / "index.html").open("a") as f:
        f.write(marker + "\n")  # so that the page served is known to come from the install
    data, run = tmp_path / "data", tmp_path / "run"
    run.mkdir()
    port = free_port()
    with (tmp_path / "server.log").open("wb") as log:
        proc = subprocess.Popen(
            [sys.executable, "-m", "demoshape.cli", "serve", "--port", str(port)],
            cwd=run,
            env=_env(installed, data),
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    try:
        url = f"http://127.0.0.1:{port}"
        wait_healthy(url, proc)
        yield url, data
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def test_a_normal_install_serves_the_pages_and_migrates(served: tuple[str, Path]) -> None:
    url, data = served
    with httpx.Client(base_url=url, timeout=10) as c:
        page = c.get("/")
        assert page.status_code == 200 and "<!-- the installed copy -->" in page.text
        dashboards = c.get("/dashboard/")
        assert dashboards.status_code == 200 and dashboards.headers["content-type"].startswith("text/html")
        assert c.get("/dashboard/common.js").status_code == 200
        assert c.get("/api/health").json()["status"] == "ok"
    with sqlite3.connect(data / "demoshape.sqlite3") as db:
        tables = {row[0] for row in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        (revision,) = db.execute("SELECT version_num FROM alembic_version").fetchone()
    assert tables == set(Base.metadata.tables) | {"alembic_version"}
    assert revision == ScriptDirectory.from_config(alembic_config()).get_current_head()
