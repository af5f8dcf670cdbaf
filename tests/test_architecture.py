"""The layers of ``docs/architecture.md``, enforced: an allow-list of which layer may import which (and which
third-party packages each may use), no import cycle between modules, and no import by a generic top-level name.

Every import in the tree counts, also those inside functions: a lazy import is still a dependency.
"""

from __future__ import annotations

import ast
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = {"demoshape": "demoshape", "server": "demoshape.server", "storage": "demoshape.storage"}
"""Folder of the repository -> the name it installs under (``pyproject.toml``'s package-dir)."""


@dataclass(frozen=True)
class Layer:
    prefix: str
    may_import: frozenset[str]
    """Layers (by name) it may import, besides itself."""
    third_party: frozenset[str] | None
    """Third-party top-level packages it may import; None: any."""


def _layer(prefix: str, layers: str, third: str | None) -> Layer:
    return Layer(prefix, frozenset(layers.split()), None if third is None else frozenset(third.split()))


LAYERS = {
    "core": _layer("demoshape.core", "", "numpy scipy numba"),
    "storage": _layer("demoshape.storage", "core", "numpy sqlalchemy alembic"),
    "presentation": _layer("demoshape.presentation", "core", "numpy plotly"),
    "protocol": _layer("demoshape.protocol", "", "orjson"),
    # the Gymnasium environments of the two tasks, built on the domain's own physics and tables
    "envs": _layer("demoshape.envs", "core", "numpy gymnasium"),
    # datasets: demoshape's episodes in other tools' formats (Parquet, Minari, npz): they read storage (a session,
    # hence sqlalchemy for its type) and replay through envs; pyarrow, gymnasium and minari are extras, which the
    # server imports only when asked for such a download.
    "datasets": _layer("demoshape.datasets", "core storage envs", "numpy pyarrow gymnasium minari sqlalchemy"),
    "jobs": _layer("demoshape.server.jobs", "core storage", "numpy sqlalchemy distributed"),
    "server": _layer(
        "demoshape.server",
        "core storage presentation protocol jobs datasets",
        # uvicorn: the play socket's protocol subclasses uvicorn's (server/play/ws_protocol.py: direct frames)
        # numba: the sender thread's batch of send(2) calls runs compiled, without the GIL (server/play/sender.py)
        "numpy fastapi starlette pydantic pydantic_settings sqlalchemy orjson plotly uvicorn numba",
    ),
    "tools": _layer(
        "demoshape.tools",
        "core storage protocol jobs server",
        # playwright: the latency benchmark drives headless Chromium (imported inside it; the test extra has it)
        "numpy httpx websockets orjson tqdm numba sqlalchemy distributed uvloop playwright",
    ),
    "cli": _layer("demoshape.cli", "core storage presentation protocol jobs server tools envs datasets", None),
    "package": _layer("demoshape", "", ""),
}
"""The allow-list matrix: the app (``server``) never imports ``tools`` or ``cli``; the domain imports no layer."""


def _modules() -> dict[str, Path]:
    out: dict[str, Path] = {}
    for folder, package in SOURCES.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            rel = path.relative_to(ROOT / folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            out[".".join([package, *parts])] = path
    return out


MODULES = _modules()


def layer_of(module: str) -> str:
    best = max(
        (name for name, layer in LAYERS.items() if module == layer.prefix or module.startswith(layer.prefix + ".")),
        key=lambda n: len(LAYERS[n].prefix),
    )
    return best


def _is_package(module: str) -> bool:
    return MODULES[module].name == "__init__.py"


def imports_of(module: str, *, runtime_only: bool = False) -> list[tuple[int, str]]:
    """(line, imported module) of every import; relative imports resolved. ``runtime_only`` leaves out
    ``if TYPE_CHECKING:`` blocks."""
    tree = ast.parse(MODULES[module].read_text(), filename=str(MODULES[module]))
    skip: set[int] = set()
    if runtime_only:
        for node in ast.walk(tree):
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                skip |= {id(n) for stmt in node.body for n in ast.walk(stmt)}
    package = module if _is_package(module) else module.rpartition(".")[0]
    out: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            for a in node.names:  # ``from pkg import mod`` imports the module pkg.mod when there is one
                sub = f"{base}.{a.name}"
                out.append((node.lineno, sub if sub in MODULES else base))
    return out


def _where(module: str, line: int) -> str:
    return f"{MODULES[module].relative_to(ROOT)}:{line} ({module})"


def test_every_module_belongs_to_a_layer() -> None:
    assert len(MODULES) > 55
    assert [m for m in MODULES if layer_of(m) == "package"] == ["demoshape"], "modules outside every layer"


@pytest.mark.parametrize("name", sorted(LAYERS))
def test_each_layer_imports_only_what_the_matrix_allows(name: str) -> None:
    layer = LAYERS[name]
    stdlib = sys.stdlib_module_names
    bad: list[str] = []
    for module in (m for m in MODULES if layer_of(m) == name):
        for line, target in imports_of(module):
            top = target.split(".")[0]
            if top in ("server", "storage"):
                bad.append(f"{_where(module, line)} imports {target!r}: use demoshape.{target}")
            elif top == "demoshape":
                other = layer_of(target)
                if other != name and other not in layer.may_import:
                    bad.append(
                        f"{_where(module, line)} imports {target} (layer {other!r}); "
                        f"{name!r} may import only {sorted(layer.may_import) or 'no other layer'}"
                    )
            elif (
                top not in stdlib
                and top != "__future__"
                and layer.third_party is not None
                and top not in layer.third_party
            ):
                bad.append(
                    f"{_where(module, line)} imports {top!r}; {name!r} may use only "
                    f"{sorted(layer.third_party) or 'the standard library'}"
                )
    assert not bad, "\n".join(bad)


def test_no_generic_top_level_imports_in_tests_and_scripts() -> None:
    bad = []
    for path in [*ROOT.joinpath("tests").rglob("*.py"), *ROOT.joinpath("scripts").glob("*.py")]:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level:
                names = [node.module or ""]
            else:
                continue
            bad += [
                f"{path.relative_to(ROOT)}:{node.lineno} imports {n!r}"
                for n in names
                if n.split(".")[0] in ("server", "storage")
            ]
    assert not bad, "\n".join(bad)


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A cycle of the directed graph as a path that starts and ends at the same node, or None (iterative DFS)."""
    state: dict[str, int] = {}
    for start in sorted(graph):
        if state.get(start):
            continue
        stack: list[tuple[str, list[str]]] = [(start, sorted(graph[start]))]
        path = [start]
        state[start] = 1
        while stack:
            node, todo = stack[-1]
            if not todo:
                stack.pop()
                path.pop()
                state[node] = 2
                continue
            nxt = todo.pop()
            if state.get(nxt) == 1:
                return [*path[path.index(nxt) :], nxt]
            if not state.get(nxt):
                state[nxt] = 1
                path.append(nxt)
                stack.append((nxt, sorted(graph.get(nxt, ()))))
    return None


def test_find_cycle_finds_a_cycle_and_only_a_cycle() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"a"}}) == ["a", "a"]


def test_no_import_cycle_between_modules() -> None:
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for module in MODULES:
        for _, target in imports_of(module, runtime_only=True):
            while target and target not in MODULES:
                target = target.rpartition(".")[0]
            # a module importing its own package's __init__ is Python's normal order, not a cycle
            if target and target != module and not module.startswith(target + "."):
                graph[module].add(target)
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)
