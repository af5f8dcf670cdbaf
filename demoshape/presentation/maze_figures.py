"""Plotly figures of the maze (Fig. 3): the greedy policy after learning, and values over the cells.

Like :mod:`demoshape.presentation.figures`, it knows Plotly and the result formats, nothing of HTTP or storage.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

from demoshape.core.maze import ACTION_ARROWS

_KIND_CODE = {".": 0, "C": 1, "W": 2}


def _landmarks(fig: go.Figure, maze: dict[str, Any], size: int, colour: str) -> None:
    """The five beacons (numbered stars), the start (a cross) and the goal (a disc); start and goal in ``colour``,
    the beacons ``size``, start and goal 2 smaller and as large."""
    beacons = np.asarray(maze["beacons"])
    fig.add_trace(
        go.Scatter(
            x=beacons[:, 1],
            y=beacons[:, 0],
            mode="markers+text",
            name="beacons",
            text=[str(i + 1) for i in range(len(beacons))],
            textposition="top center",
            marker={"symbol": "star", "size": size, "color": "gold", "line": {"width": 1}},
        )
    )
    for name, symbol, marker_size in (("start", "x", size - 2), ("goal", "circle", size)):
        fig.add_trace(
            go.Scatter(
                x=[maze[name][1]],
                y=[maze[name][0]],
                mode="markers",
                name=name,
                marker={"symbol": symbol, "size": marker_size, "color": colour},
            )
        )


def maze_policy(results: dict[str, Any], condition: str, max_arrows: int = 4000) -> go.Figure:
    """Fig. 3: cells (free, cliff, wall), the greedy action of every open cell, beacons, start and goal."""
    maze = results["maze"]
    cond = next(c for c in results["conditions"] if c["name"] == condition)
    grid = maze["layout"]
    rows, cols = maze["rows"], maze["cols"]
    kinds = np.array([[_KIND_CODE.get(ch, 0) for ch in line] for line in grid])
    fig = go.Figure(
        go.Heatmap(
            z=kinds,
            colorscale=[[0, "#f4f4f4"], [0.5, "#6baed6"], [1, "#404040"]],
            zmin=0,
            zmax=2,
            showscale=False,
            hoverinfo="skip",
        )
    )
    policy = np.asarray(cond["greedy_policy"]).reshape(rows, cols)
    rr, cc = np.nonzero(kinds == 0)
    if len(rr) <= max_arrows:
        arrows = [ACTION_ARROWS[policy[r, c]] for r, c in zip(rr, cc, strict=True)]
        fig.add_trace(
            go.Scatter(
                x=cc,
                y=rr,
                mode="text",
                text=arrows,
                textfont={"size": 9, "color": "#555"},
                hoverinfo="skip",
                name="greedy action",
            )
        )
    _landmarks(fig, maze, size=16, colour="green")
    fig.update_yaxes(autorange="reversed", scaleanchor="x", title="row", constrain="domain")
    fig.update_xaxes(title="column", constrain="domain")
    fig.update_layout(
        title=f"Fig. 3 - greedy policy after learning ({condition})",
        height=640,
        legend={"orientation": "h", "y": -0.12},
        meta={"aspect": rows / cols},
    )
    return fig


def maze_values(results: dict[str, Any], condition: str, which: str = "state_value") -> go.Figure:
    """A value heatmap over the maze: the learnt max Q (``state_value``) or the transferred V (``initial_value``)."""
    maze = results["maze"]
    cond = next(c for c in results["conditions"] if c["name"] == condition)
    values = cond.get(which)
    if values is None:
        values = [0.0] * (maze["rows"] * maze["cols"])
    z = np.asarray(values, dtype=float).reshape(maze["rows"], maze["cols"])
    fig = go.Figure(go.Heatmap(z=z, colorscale="Viridis", colorbar={"title": "value"}))
    fig.update_yaxes(autorange="reversed", scaleanchor="x")
    label = "transferred V" if which == "initial_value" else "max_a Q after learning"
    fig.update_layout(title=f"{label} ({condition})", height=560)
    return fig


def maze_value_map(maze: dict[str, Any], values: Sequence[float], title: str) -> go.Figure:
    """A value per open cell of a maze (walls and cliffs left blank), with beacons, start and goal."""
    rows, cols = maze["rows"], maze["cols"]
    kinds = np.array([[_KIND_CODE.get(ch, 0) for ch in line] for line in maze["layout"]])
    z = np.asarray(values, dtype=float).reshape(rows, cols).copy()
    z[kinds != 0] = np.nan
    fig = go.Figure(
        go.Heatmap(
            z=z,
            colorscale="Viridis",
            colorbar={"title": "V"},
            name="V",
            hovertemplate="row %{y}, column %{x}: %{z:.3f}<extra></extra>",
        )
    )
    _landmarks(fig, maze, size=14, colour="#d62728")
    fig.update_yaxes(autorange="reversed", scaleanchor="x", title="row", constrain="domain")
    fig.update_xaxes(title="column", constrain="domain")
    fig.update_layout(
        title=title,
        height=560,
        plot_bgcolor="#404040",
        legend={"orientation": "h", "y": -0.12},
        meta={"aspect": rows / cols},
    )
    return fig
