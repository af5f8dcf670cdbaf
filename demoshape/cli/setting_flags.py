"""Command-line flags generated from the domain's settings (:mod:`demoshape.core.settings_spec`).

A flag is ``--`` + the field's name with dashes; its default, its help and the bounds it checks are the
field's. Tuple settings take comma-separated values. The server's request limits do not apply here.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Callable, Iterable
from typing import Any

from demoshape.core.settings_spec import SYMBOLS, Spec, specs

NOUNS = {int: "an integer", float: "a number", str: "a string"}


def _one(spec: Spec) -> Callable[[str], Any]:
    kind = spec.item_type

    def convert(text: str) -> Any:
        try:
            return kind(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {NOUNS.get(kind, kind.__name__)}, got {text!r}") from None

    return convert


def converter(spec: Spec) -> Callable[[str], Any]:
    """Text -> the setting's value, refused (ArgumentTypeError) outside the domain's bounds."""
    one = _one(spec)

    def convert(text: str) -> Any:
        if spec.is_tuple:
            value: Any = tuple(one(x) for x in text.split(",") if x.strip())
        else:
            value = one(text)
        why = spec.problem(value)
        if why:
            raise argparse.ArgumentTypeError(why)
        return value

    convert.__name__ = spec.name
    return convert


def shown(value: Any) -> str:
    if isinstance(value, tuple):
        return ",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else str(value)


def help_text(spec: Spec, extra: str = "") -> str:
    """The field's docstring, then its default and domain bounds (``%`` escaped for argparse)."""
    notes = [f"default {shown(spec.default)}"] if spec.default not in ("", None, ()) else []
    notes += [f"{SYMBOLS[k]} {v:g}" for k, v in spec.bounds.as_dict().items()]
    text = " ".join(x for x in (spec.help.replace("``", ""), extra) if x)
    text += f" ({'; '.join(notes)})" if notes else ""
    return text.replace("%", "%%")


def item(spec: Spec, name: str) -> Spec:
    """One item of a tuple setting as a setting of its own (``--radius`` of ``radii``), without a default."""
    return dataclasses.replace(spec, name=name, type=spec.item_type, default=None, min_items=None)


def add(parser: argparse.ArgumentParser, spec: Spec, required: bool = False, extra: str = "") -> None:
    """One generated flag."""
    parser.add_argument(
        spec.flag,
        type=converter(spec),
        default=None if required else spec.default,
        required=required,
        metavar=spec.name.upper(),
        help=help_text(spec, extra),
    )


def add_all(parser: argparse.ArgumentParser, cls: type, names: Iterable[str], **extra: str) -> None:
    """Flags for some settings of a config dataclass; ``extra`` adds a sentence to a flag's help."""
    for name in names:
        add(parser, specs(cls)[name], extra=extra.get(name, ""))


def values(args: argparse.Namespace, cls: type) -> dict[str, Any]:
    """The parsed values of the settings of ``cls`` that have flags: keyword arguments for ``cls``."""
    return {name: getattr(args, name) for name in specs(cls) if hasattr(args, name)}
