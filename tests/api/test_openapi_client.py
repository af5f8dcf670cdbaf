"""The typed client's sources stay in step with the app: ``clients/openapi.json`` is the live schema, the committed
``clients/python`` is what the pinned generator makes of it, and every operation has a stable id, a tag, a schema
for each 2xx body and the error envelope for each error (full-stack-fastapi-template's check, as a test)."""

from __future__ import annotations

import filecmp
import json
import subprocess
from pathlib import Path
from typing import Any

from demoshape.server.openapi_document import document, dumps

ROOT = Path(__file__).resolve().parents[2]
CLIENTS = ROOT / "clients"
REGENERATE = "run scripts/generate-client and commit clients/"


def _operations(doc: dict[str, Any]) -> list[tuple[str, str, dict[str, Any]]]:
    return [(path, method, op) for path, ops in doc["paths"].items() for method, op in ops.items()]


def test_the_committed_schema_is_the_apps() -> None:
    assert (CLIENTS / "openapi.json").read_text() == dumps(document()), REGENERATE


def test_every_operation_has_a_tagged_stable_id_and_schemas() -> None:
    ops = _operations(document())
    ids = [op["operationId"] for _, _, op in ops]
    assert len(ids) == len(set(ids)) > 30
    for path, method, op in ops:
        assert op["operationId"] == f"{op['tags'][0]}-{op['operationId'].split('-', 1)[1]}", (method, path)
        assert "_api_" not in op["operationId"], (method, path)  # not FastAPI's path-and-method default
        for status, response in op["responses"].items():
            content = response.get("content", {})
            assert content, (method, path, status)
            for media in content.values():
                schema = json.dumps(media.get("schema"))
                assert media.get("schema"), (method, path, status)
                if not status.startswith("2"):
                    assert "#/components/schemas/ErrorOut" in schema or "HTTPValidationError" in schema, (path, status)


def test_the_committed_client_is_what_the_generator_makes_of_the_schema(tmp_path: Path) -> None:
    out = tmp_path / "python"
    subprocess.run([str(ROOT / "scripts/generate-client"), "--only", str(out)], check=True, capture_output=True)
    committed = CLIENTS / "python"

    def files(root: Path) -> dict[str, bytes]:
        return {
            p.relative_to(root).as_posix(): p.read_bytes()
            for p in root.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and ".egg-info" not in str(p)
        }

    mine, fresh = files(committed), files(out)
    assert sorted(mine) == sorted(fresh), REGENERATE
    changed = [name for name in fresh if mine[name] != fresh[name]]
    assert not changed, f"{changed[:5]}: {REGENERATE}"
    assert filecmp.dircmp(committed, out).diff_files == []
