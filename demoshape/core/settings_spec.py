"""Each run setting's default, bounds and help, written once: on the domain's config dataclasses.

A setting is a dataclass field made with :func:`setting` (its bounds go into the field's metadata), with its help
as the attribute docstring below it (the CleanRL ``Args`` style). :func:`specs` reads them back; the CLI flags,
the API request models and, through ``/openapi.json``, the dashboards' forms are generated from what it returns,
so a default or a bound cannot differ between them.

Two kinds of bound: ``bounds`` say what a setting means (a learning rate lies in (0, 1]) and hold everywhere,
the dataclass checks them itself; ``server`` bounds are the recording server's limits on one request (at most
1000 runs), which only the API applies: on your own machine the CLI may ask for more.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import itertools
import operator
import textwrap
import typing
from dataclasses import dataclass
from typing import Any, TypeVar

T = TypeVar("T")
KEY = "demoshape.setting"
"""The key of a setting's metadata in its dataclass field."""


@dataclass(frozen=True)
class Bounds:
    """Inclusive (``ge``, ``le``) and exclusive (``gt``, ``lt``) limits; None: no limit."""

    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None

    def tighter(self, other: Bounds) -> Bounds:
        """Both sets of limits at once (the server's on top of the domain's)."""

        def pick(a: float | None, b: float | None, keep: Any) -> float | None:
            return b if a is None else a if b is None else keep(a, b)

        return Bounds(
            pick(self.ge, other.ge, max),
            pick(self.gt, other.gt, max),
            pick(self.le, other.le, min),
            pick(self.lt, other.lt, min),
        )

    def as_dict(self) -> dict[str, float]:
        """The set limits by name (``ge``, ``gt``, ``le``, ``lt``), as pydantic's ``Field`` takes them."""
        return {k: v for k, v in dataclasses.asdict(self).items() if v is not None}

    def violation(self, value: float) -> str | None:
        """Why ``value`` is out of bounds, or None."""
        for name, limit, ok in (
            ("ge", self.ge, operator.ge),
            ("gt", self.gt, operator.gt),
            ("le", self.le, operator.le),
            ("lt", self.lt, operator.lt),
        ):
            if limit is not None and not ok(value, limit):
                return f"must be {SYMBOLS[name]} {limit:g}, got {value!r}"
        return None


SYMBOLS = {"ge": ">=", "gt": ">", "le": "<=", "lt": "<"}


@dataclass(frozen=True)
class Spec:
    """One setting as every surface sees it. For a tuple setting, bounds and choices apply to each item."""

    name: str
    type: Any
    """The field's type: int, float, str, or a ``tuple[X, ...]`` of them."""
    default: Any
    help: str
    bounds: Bounds = Bounds()
    server: Bounds = Bounds()
    """The server's limits on one request, on top of ``bounds``."""
    choices: tuple[str, ...] | None = None
    min_items: int | None = None
    server_max_items: int | None = None

    @property
    def is_tuple(self) -> bool:
        """A list setting (a CLI flag of comma-separated values, a JSON array)."""
        return typing.get_origin(self.type) is tuple

    @property
    def item_type(self) -> Any:
        """The type of one value (of one item, for a tuple)."""
        return typing.get_args(self.type)[0] if self.is_tuple else self.type

    @property
    def server_bounds(self) -> Bounds:
        """The bounds one API request must keep: the domain's, tightened by the server's limits."""
        return self.bounds.tighter(self.server)

    @property
    def flag(self) -> str:
        """The CLI flag of this setting (``--beacon-seed`` for ``beacon_seed``)."""
        return "--" + self.name.replace("_", "-")

    def item_problem(self, value: Any) -> str | None:
        """Why one value (one item) is not allowed by the domain, or None."""
        if self.choices is not None:
            return None if value in self.choices else f"{value!r} is not one of {', '.join(self.choices)}"
        if isinstance(value, int | float) and not isinstance(value, bool):
            return self.bounds.violation(value)
        return None

    def problem(self, value: Any) -> str | None:
        """Why a whole value is not allowed by the domain, or None."""
        if not self.is_tuple:
            return self.item_problem(value)
        if self.min_items is not None and len(value) < self.min_items:
            return f"needs at least {self.min_items} item{'s' * (self.min_items != 1)}"
        for item in value:
            why = self.item_problem(item)
            if why:
                return f"each item {why}" if self.choices is None else why
        return None


def setting(
    default: T,
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    server: Bounds | None = None,
    choices: tuple[str, ...] | None = None,
    min_items: int | None = None,
    server_max_items: int | None = None,
) -> T:
    """A dataclass field with a default and bounds; its help is the docstring written below it."""
    meta = {
        "bounds": Bounds(ge, gt, le, lt),
        "server": server or Bounds(),
        "choices": choices,
        "min_items": min_items,
        "server_max_items": server_max_items,
    }
    return dataclasses.field(default=default, metadata={KEY: meta})


def like(cls: type, name: str) -> Any:
    """The same setting as ``cls.name`` (default, bounds and, unless a docstring is written below it, help)."""
    source = next(f for f in dataclasses.fields(cls) if f.name == name)
    meta = {**source.metadata.get(KEY, {}), "help": specs(cls)[name].help}
    return dataclasses.field(default=source.default, metadata={KEY: meta})


def _docstrings(cls: type) -> dict[str, str]:
    """Attribute docstrings of a class body: the string literal right below ``name: type = ...``."""
    node = ast.parse(textwrap.dedent(inspect.getsource(cls))).body[0]
    assert isinstance(node, ast.ClassDef)
    out: dict[str, str] = {}
    for stmt, after in itertools.pairwise(node.body):
        if (
            isinstance(stmt, ast.AnnAssign)
            and isinstance(stmt.target, ast.Name)
            and isinstance(after, ast.Expr)
            and isinstance(after.value, ast.Constant)
            and isinstance(after.value.value, str)
        ):
            out[stmt.target.id] = " ".join(inspect.cleandoc(after.value.value).split())
    return out


_SPECS: dict[type, dict[str, Spec]] = {}


def specs(cls: type) -> dict[str, Spec]:
    """Every setting of a config dataclass by field name (nested config dataclasses are not settings)."""
    if cls not in _SPECS:
        _SPECS[cls] = _read(cls)
    return _SPECS[cls]


def _read(cls: type) -> dict[str, Spec]:
    hints = typing.get_type_hints(cls)
    docs = _docstrings(cls)
    out: dict[str, Spec] = {}
    for f in dataclasses.fields(cls):
        kind = hints[f.name]
        if dataclasses.is_dataclass(kind):
            continue
        meta = dict(f.metadata.get(KEY, {}))
        help_ = docs.get(f.name) or meta.pop("help", "")
        meta.pop("help", None)
        out[f.name] = Spec(f.name, kind, f.default, help_, **meta)
    return out


def check(config: object) -> None:
    """Raise ValueError naming the first setting of ``config`` out of its domain bounds."""
    for name, spec in specs(type(config)).items():
        why = spec.problem(getattr(config, name))
        if why:
            raise ValueError(f"{name} {why}")
