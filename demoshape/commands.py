"""Core subcommands: ``reproduce``, ``analyze`` and ``bench``."""

from __future__ import annotations

import argparse


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Registered by :mod:`demoshape.cli`."""
