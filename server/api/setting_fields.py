"""Request-model fields generated from the domain's settings (:mod:`demoshape.core.settings_spec`).

A field has the setting's type (tuples become JSON arrays), default, help and bounds: the domain's plus the
server's limits on one request. So ``/openapi.json`` shows the same defaults and bounds as the CLI and the
dataclasses, and the dashboards read their form defaults from it.
"""

from __future__ import annotations

from types import GenericAlias
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field

from demoshape.core.settings_spec import Spec

ENUM_DESCRIPTIONS = "x-enum-descriptions"
"""Schema keyword (as openapi-generator reads it) with one description per ``enum`` value, in order."""


def _not_a_bool(value: Any) -> Any:
    if isinstance(value, bool):
        raise ValueError("a number, not true or false")
    return value


NUMBER_NOT_BOOL = BeforeValidator(_not_a_bool)
"""pydantic reads JSON true/false as 1/0 for a number; a setting's number must be a JSON number."""


def choice_type(values: tuple[str, ...], descriptions: tuple[str, ...] | None = None) -> Any:
    """A Literal of ``values``; with ``descriptions``, its schema carries them under :data:`ENUM_DESCRIPTIONS`."""
    kind: Any = Literal.__getitem__(values)
    if descriptions is None:
        return kind
    return Annotated[kind, Field(json_schema_extra={ENUM_DESCRIPTIONS: list(descriptions)})]


def bounded(
    kind: Any, ge: float | None = None, gt: float | None = None, le: float | None = None, lt: float | None = None
) -> Any:
    """``kind`` with its bounds and, for a number, :data:`NUMBER_NOT_BOOL`.

    The bounds sit inside the bool check: pydantic (2.14) writes bounds given beside a validator as ``ge``/``le``
    into the JSON schema instead of ``minimum``/``maximum``, and the dashboards' forms read the latter.
    """
    if any(x is not None for x in (ge, gt, le, lt)):
        kind = Annotated[kind, Field(ge=ge, gt=gt, le=le, lt=lt)]
    return Annotated[kind, NUMBER_NOT_BOOL] if kind in (int, float) or _number(kind) else kind


def _number(kind: Any) -> bool:
    return getattr(kind, "__origin__", None) in (int, float)


GROUP = "x-group"
"""Schema keyword naming a group of settings that a dashboard form builds as a whole from the schema."""


def field(
    spec: Spec, *, optional: bool = False, description: str | None = None, item: Any = None, group: str | None = None
) -> tuple[Any, Any]:
    """``(annotation, FieldInfo)`` for ``pydantic.create_model``.

    ``optional``: the default is null, meaning the server derives the value (e.g. from an analysis).
    ``item``: the type of one value, when it is not the spec's own (a Literal with descriptions).
    ``group``: written under :data:`GROUP`, so a form can list the group's settings without naming them."""
    b = spec.server_bounds
    text = description or help_text(spec)
    one = item if item is not None else choice_type(spec.choices) if spec.choices else spec.item_type
    checked = bounded(one, ge=b.ge, gt=b.gt, le=b.le, lt=b.lt)
    extra: dict[str, Any] | None = {GROUP: group} if group else None
    if spec.is_tuple:
        annotation: Any = GenericAlias(list, (checked,))
        default = None if optional else list(spec.default)
        info = Field(
            default,
            description=text,
            min_length=spec.min_items,
            max_length=spec.server_max_items,
            json_schema_extra=extra,
        )
    else:
        annotation = checked
        default = None if optional else spec.default
        info = Field(default, description=text, json_schema_extra=extra)
    return (annotation | None if optional else annotation), info


def help_text(spec: Spec) -> str:
    return spec.help.replace("``", "`")
