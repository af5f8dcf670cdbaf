"""The ``demoshape`` command. Each subcommand lives with the layer it drives; this file only wires them up.

Imports of the heavy layers (numba kernels, the server, the database) happen inside the commands, so that
``demoshape --help`` is instant and the domain never depends on the shell around it.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable


def _commands() -> list[tuple[str, Callable[[argparse._SubParsersAction], None]]]:
    from demoshape import commands

    out = [("core", commands.add_commands)]
    try:
        from server import cli as server_cli
    except ImportError:  # pragma: no cover - the server layer is part of the distribution
        return out
    out.append(("server", server_cli.add_commands))
    return out


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="demoshape", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for _, add in _commands():
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    code = args.run(args)
    return int(code or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
