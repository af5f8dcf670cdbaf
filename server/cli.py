"""Server subcommands (``serve``, ``bot``, ``verify``), registered by :mod:`demoshape.cli`."""

from __future__ import annotations

import argparse


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Adds the server's subcommands."""
