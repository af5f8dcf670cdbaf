"""The deployment files, checked offline; the stack itself is built and run by ``scripts/deploy-test``
(tests/hardening/test_compose_stack.py), which covers what this file used to read from the files (secrets that
fail fast, health checks, the volume, the user, the normal install serving and migrating). What stays here is what
the live run cannot see: the compose file against the compose-spec schema, a Dockerfile that works unchanged with
Docker Hub's base image, a build context holding the wheelhouse only; and the startup's one-line refusal of a
database that does not answer."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from demoshape.storage.db import DatabaseUnreachable, check_reachable, make_engine
from demoshape.tools.devserver import free_port

ROOT = Path(__file__).resolve().parents[2]
COMPOSE = ROOT / "docker-compose.yml"
DOCKERFILE = ROOT / "Dockerfile"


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


def test_the_images_default_to_docker_hubs_and_ports_stay_on_loopback() -> None:
    """scripts/deploy-test swaps in stand-ins through variables; elsewhere the files use the upstream images."""
    compose = yaml.safe_load(COMPOSE.read_text())
    app, db = compose["services"]["app"], compose["services"]["db"]
    assert db["image"] == "${POSTGRES_IMAGE:-postgres:15}"
    assert compose["services"]["proxy"]["image"] == "${HAPROXY_IMAGE:-haproxy:2.6}"
    assert app["build"]["args"]["PYTHON_IMAGE"] == "${PYTHON_IMAGE:-python:3.11-slim}"
    assert all(str(p).startswith("127.0.0.1:") for s in compose["services"].values() for p in s.get("ports", []))
    lines = [ln for ln in DOCKERFILE.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    assert lines[0] == "ARG PYTHON_IMAGE=python:3.11-slim"
    assert [ln for ln in lines if ln.startswith("FROM ")] == ["FROM ${PYTHON_IMAGE} AS install", "FROM ${PYTHON_IMAGE}"]


def test_the_build_context_is_the_wheelhouse_only() -> None:
    """No source, .git, .venv, data or .env reaches the engine: the image installs the package's wheel."""
    patterns = [ln for ln in (ROOT / ".dockerignore").read_text().splitlines() if ln and not ln.startswith("#")]
    assert patterns == ["*", "!build/wheelhouse"]
    copies = [ln.split()[1:] for ln in DOCKERFILE.read_text().splitlines() if ln.startswith("COPY ")]
    assert copies == [
        ["build/wheelhouse/deps", "/wheelhouse/deps"],
        ["build/wheelhouse/app", "/wheelhouse/app"],
        ["--from=install", "/opt/demoshape", "/opt/demoshape"],
    ]
    assert DOCKERFILE.read_text().count("pip install --no-index") == 2


def test_an_unreachable_database_is_one_line_naming_its_host_not_its_password() -> None:
    url = f"postgresql+psycopg://demoshape:sekrit-pw@127.0.0.1:{free_port()}/nothing"
    with pytest.raises(DatabaseUnreachable) as caught:
        check_reachable(make_engine(url))
    message = str(caught.value)
    assert "127.0.0.1" in message and "nothing" in message and "sekrit-pw" not in message
    assert "\n" not in message and caught.value.__cause__ is None


def test_serve_with_a_wrong_database_url_exits_with_one_line(tmp_path: Path) -> None:
    url = "postgresql+psycopg://demoshape:sekrit-pw@no-such-db.invalid:5432/demoshape"
    r = subprocess.run(
        [sys.executable, "-m", "demoshape.cli", "serve", "--port", str(free_port()), "--database", url],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=60,
    )
    lines = (r.stdout + r.stderr).strip().splitlines()
    assert r.returncode == 2, r.stdout + r.stderr
    assert len(lines) == 1 and "no-such-db.invalid" in lines[0] and "sekrit-pw" not in lines[0], lines


def test_every_package_folder_is_in_the_wheel() -> None:
    """pyproject.toml lists the packages by hand (server/, storage/ and web/ install inside demoshape); a folder
    left out works in the editable install and is missing from the image (server.dashboard and storage.data were)."""
    import tomllib

    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    roots = {"demoshape": "demoshape"} | {folder: name for name, folder in tool["package-dir"].items()}
    folders = {
        ".".join([roots[d.relative_to(ROOT).parts[0]], *d.relative_to(ROOT).parts[1:]])
        for top in roots
        for d in [ROOT / top, *(ROOT / top).rglob("*")]
        if d.is_dir() and d.name != "__pycache__" and any(d.glob("*.py"))
    }
    assert folders - set(tool["packages"]) == set()
