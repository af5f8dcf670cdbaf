"""The ``demoshape`` command. Each group of subcommands has its own module; this file only wires them up.

Imports of the heavy layers (numba kernels, the server, the database) happen inside the commands, so that
``demoshape --help`` is instant.
"""

from __future__ import annotations

import argparse
import sys

from demoshape.cli import data_commands, server_commands, study_commands, sweep_commands, tool_commands


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="demoshape", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for module in (study_commands, sweep_commands, server_commands, tool_commands, data_commands):
        module.add_commands(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    code = args.run(args)
    return int(code or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
