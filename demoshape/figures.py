"""Plotly figures of the paper (Figs. 3-7) built from the documents the study writes.

This module knows Plotly and the result formats of ``docs/formats.md``, nothing of HTTP or the database: the
offline report and the server's dashboards draw the same figures from the same documents.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

from demoshape.maze import ACTION_ARROWS

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf", "#393b79", "#637939")
_KIND_CODE = {".": 0, "C": 1, "W": 2}


def _rgba(hex_colour: str, alpha: float) -> str:
    r, g, b = (int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))
    return f"rgba({r},{g},{b},{alpha})"


def maze_policy(results: dict[str, Any], condition: str, max_arrows: int = 4000) -> go.Figure:
    """Fig. 3: cells (free, cliff, wall), the greedy action of every open cell, beacons, start and goal."""
    maze = results["maze"]
    cond = next(c for c in results["conditions"] if c["name"] == condition)
    grid = maze["layout"]
    rows, cols = maze["rows"], maze["cols"]
    kinds = np.array([[_KIND_CODE.get(ch, 0) for ch in line] for line in grid])
    fig = go.Figure(go.Heatmap(z=kinds, colorscale=[[0, "#f4f4f4"], [0.5, "#6baed6"], [1, "#404040"]],
                               zmin=0, zmax=2, showscale=False, hoverinfo="skip"))
    policy = np.asarray(cond["greedy_policy"]).reshape(rows, cols)
    rr, cc = np.nonzero(kinds == 0)
    if len(rr) <= max_arrows:
        arrows = [ACTION_ARROWS[policy[r, c]] for r, c in zip(rr, cc, strict=True)]
        fig.add_trace(go.Scatter(x=cc, y=rr, mode="text", text=arrows,
                                 textfont={"size": 9, "color": "#555"}, hoverinfo="skip", name="greedy action"))
    beacons = np.asarray(maze["beacons"])
    fig.add_trace(go.Scatter(x=beacons[:, 1], y=beacons[:, 0], mode="markers+text", name="beacons",
                             text=[str(i + 1) for i in range(len(beacons))], textposition="top center",
                             marker={"symbol": "star", "size": 16, "color": "gold", "line": {"width": 1}}))
    fig.add_trace(go.Scatter(x=[maze["start"][1]], y=[maze["start"][0]], mode="markers", name="start",
                             marker={"symbol": "x", "size": 14, "color": "green"}))
    fig.add_trace(go.Scatter(x=[maze["goal"][1]], y=[maze["goal"][0]], mode="markers", name="goal",
                             marker={"symbol": "circle", "size": 16, "color": "green"}))
    fig.update_yaxes(autorange="reversed", scaleanchor="x", title="row")
    fig.update_xaxes(title="column")
    fig.update_layout(title=f"Fig. 3 - greedy policy after learning ({condition})", height=640)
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


def trajectories(demos: Sequence[dict[str, Any]], limit: int = 30) -> go.Figure:
    """Fig. 4: demonstrations in the counting state; black circles where the player flapped."""
    fig = go.Figure()
    for i, d in enumerate(demos[:limit]):
        dx, dy, flap = np.asarray(d["dx"]), np.asarray(d["dy"]), np.asarray(d["flap"], dtype=bool)
        colour = PALETTE[i % len(PALETTE)]
        fig.add_trace(go.Scatter(x=dx, y=dy, mode="lines+markers", line={"color": colour, "width": 1},
                                 marker={"symbol": "star", "size": 4, "color": colour},
                                 name=str(d.get("episode_id", i)), showlegend=False))
        fig.add_trace(go.Scatter(x=dx[flap], y=dy[flap], mode="markers", showlegend=False,
                                 marker={"symbol": "circle-open", "size": 8, "color": "black"},
                                 hoverinfo="skip"))
    fig.update_xaxes(autorange="reversed", title="dx: distance to the next tube's right edge")
    fig.update_yaxes(title="dy: height above the window's middle line")
    fig.update_layout(title=f"Fig. 4 - demonstration trajectories ({min(limit, len(demos))} episodes)",
                      height=520)
    return fig


def visit_counts(analysis: dict[str, Any]) -> go.Figure:
    """Fig. 5: visit counts n_i over the counting domain, with the source task's beacons."""
    d = analysis["domain"]
    counts = np.asarray(analysis["counts"], dtype=float)
    xs = np.arange(d["x_min"], d["x_max"] + 1)
    ys = np.arange(d["y_min"], d["y_max"] + 1)
    fig = go.Figure(go.Heatmap(x=xs, y=ys, z=counts.T, colorscale="Hot", reversescale=True,
                               colorbar={"title": "n_i"}))
    beacons = np.asarray(analysis["beacons"])
    fig.add_trace(go.Scatter(x=beacons[:, 0], y=beacons[:, 1], mode="markers+text", name="beacons",
                             text=[str(i + 1) for i in range(len(beacons))], textposition="top center",
                             marker={"symbol": "star", "size": 14, "color": "gold", "line": {"width": 1}}))
    fig.update_xaxes(autorange="reversed", title="dx")
    fig.update_yaxes(title="dy")
    fig.update_layout(title=f"Fig. 5 - visit counts, {analysis['demos']} demonstrations, radius "
                            f"{analysis['radius']:g}", height=520)
    return fig


def learning_curves(results: dict[str, Any], names: Sequence[str], title: str, log: bool = True,
                    what: str = "return") -> go.Figure:
    """Figs. 6/7: mean over the runs with a 95 % band, per condition; ``log`` plots the cost -return."""
    fig = go.Figure()
    by_name = {c["name"]: c for c in results["conditions"]}
    for i, name in enumerate(n for n in names if n in by_name):
        c = by_name[name]
        colour = PALETTE[i % len(PALETTE)]
        if what == "steps":
            mean, lo, hi = (np.asarray(c["mean_steps"]),) * 3
        else:
            sign = -1.0 if log else 1.0
            mean = sign * np.asarray(c["mean_return"])
            lo, hi = sign * np.asarray(c["ci_low"]), sign * np.asarray(c["ci_high"])
            if log:
                lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
                lo = np.maximum(lo, 1.0)
        episodes = np.arange(1, len(mean) + 1)
        fig.add_trace(go.Scatter(x=np.concatenate([episodes, episodes[::-1]]),
                                 y=np.concatenate([hi, lo[::-1]]), fill="toself", line={"width": 0},
                                 fillcolor=_rgba(colour, 0.15), hoverinfo="skip", showlegend=False,
                                 legendgroup=name))
        fig.add_trace(go.Scatter(x=episodes, y=mean, mode="lines", name=name, line={"color": colour},
                                 legendgroup=name))
    ylabel = {"steps": "agent steps per episode"}.get(what, "cost = -return (log)" if log else "return")
    fig.update_yaxes(type="log" if log else "linear", title=ylabel)
    fig.update_xaxes(title="episode")
    fig.update_layout(title=title + " (mean of the runs, 95 % band)", height=520)
    return fig
