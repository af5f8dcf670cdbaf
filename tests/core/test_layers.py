"""The domain imports no web or database framework, and nothing of the layers above it."""

from __future__ import annotations

import ast
from pathlib import Path

import demoshape

SHELL = {"cli.py", "commands.py", "figures.py", "report.py"}
"""Modules of the package that are the shell around the domain, not the domain."""
FORBIDDEN = {"fastapi", "starlette", "uvicorn", "websockets", "sqlalchemy", "alembic", "psycopg", "plotly",
             "server", "storage", "pydantic", "pydantic_settings", "httpx", "dask", "distributed"}


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module.split(".")[0])
    return out


def test_domain_modules_import_only_numerics() -> None:
    root = Path(demoshape.__file__).parent
    checked = 0
    for path in root.rglob("*.py"):
        if path.name in SHELL:
            continue
        bad = _imports(path) & FORBIDDEN
        assert not bad, f"{path.relative_to(root)} imports {sorted(bad)}"
        checked += 1
    assert checked >= 12


def test_figures_know_plotly_but_not_http_or_the_database() -> None:
    root = Path(demoshape.__file__).parent
    for name in ("figures.py", "report.py"):
        assert not _imports(root / name) & (FORBIDDEN - {"plotly"})
