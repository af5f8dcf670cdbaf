"""Plotly figures of the paper (Figs. 3-7) built from the documents the study writes.

This module knows Plotly and the result formats of ``docs/formats.md``, nothing of HTTP or the database: the
offline report and the server's dashboards draw the same figures from the same documents.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

PALETTE = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#ff7f0e",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
    "#393b79",
    "#637939",
)


def _rgba(hex_colour: str, alpha: float) -> str:
    r, g, b = (int(hex_colour[i : i + 2], 16) for i in (1, 3, 5))
    return f"rgba({r},{g},{b},{alpha})"


def trajectories(demos: Sequence[dict[str, Any]], limit: int = 30) -> go.Figure:
    """Fig. 4: demonstrations in the counting state; black circles where the player flapped."""
    fig = go.Figure()
    for i, d in enumerate(demos[:limit]):
        dx, dy, flap = np.asarray(d["dx"]), np.asarray(d["dy"]), np.asarray(d["flap"], dtype=bool)
        colour = PALETTE[i % len(PALETTE)]
        fig.add_trace(
            go.Scatter(
                x=dx,
                y=dy,
                mode="lines+markers",
                line={"color": colour, "width": 1},
                marker={"symbol": "star", "size": 4, "color": colour},
                name=str(d.get("episode_id", i)),
                showlegend=False,
            )
        )
        fig.add_trace(
            go.Scatter(
                x=dx[flap],
                y=dy[flap],
                mode="markers",
                showlegend=False,
                marker={"symbol": "circle-open", "size": 8, "color": "black"},
                hoverinfo="skip",
            )
        )
    fig.update_xaxes(autorange="reversed", title="dx: distance to the next tube's right edge")
    fig.update_yaxes(title="dy: height above the window's middle line")
    fig.update_layout(title=f"Fig. 4 - demonstration trajectories ({min(limit, len(demos))} episodes)", height=520)
    return fig


def visit_counts(analysis: dict[str, Any]) -> go.Figure:
    """Fig. 5: visit counts n_i over the counting domain, with the source task's beacons."""
    d = analysis["domain"]
    counts = np.asarray(analysis["counts"], dtype=float)
    xs = np.arange(d["x_min"], d["x_max"] + 1)
    ys = np.arange(d["y_min"], d["y_max"] + 1)
    fig = go.Figure(go.Heatmap(x=xs, y=ys, z=counts.T, colorscale="Hot", reversescale=True, colorbar={"title": "n_i"}))
    beacons = np.asarray(analysis["beacons"])
    fig.add_trace(
        go.Scatter(
            x=beacons[:, 0],
            y=beacons[:, 1],
            mode="markers+text",
            name="beacons",
            text=[str(i + 1) for i in range(len(beacons))],
            textposition="top center",
            marker={"symbol": "star", "size": 14, "color": "gold", "line": {"width": 1}},
        )
    )
    fig.update_xaxes(autorange="reversed", title="dx")
    fig.update_yaxes(title="dy")
    fig.update_layout(
        title=f"Fig. 5 - visit counts, {analysis['demos']} demonstrations, radius {analysis['radius']:g}", height=520
    )
    return fig


def _curve_traces(
    c: dict[str, Any], colour: str, label: str, log: bool, what: str, dash: str | None = None
) -> list[go.Scatter]:
    """The band and the mean line of one condition's learning curve."""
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
    line: dict[str, Any] = {"color": colour} | ({"dash": dash} if dash else {})
    return [
        go.Scatter(
            x=np.concatenate([episodes, episodes[::-1]]),
            y=np.concatenate([hi, lo[::-1]]),
            fill="toself",
            line={"width": 0},
            fillcolor=_rgba(colour, 0.15),
            hoverinfo="skip",
            showlegend=False,
            legendgroup=label,
            name=f"{label} (95 % band)",
        ),
        go.Scatter(x=episodes, y=mean, mode="lines", name=label, line=line, legendgroup=label),
    ]


def _curve_axes(fig: go.Figure, log: bool, what: str) -> None:
    ylabel = {"steps": "agent steps per episode"}.get(what, "cost = -return (log)" if log else "return")
    fig.update_yaxes(type="log" if log else "linear", title=ylabel, dtick="D2" if log else None)
    fig.update_xaxes(title="episode")


def learning_curves(
    results: dict[str, Any], names: Sequence[str], title: str, log: bool = True, what: str = "return"
) -> go.Figure:
    """Figs. 6/7: mean over the runs with a 95 % band, per condition; ``log`` plots the cost -return."""
    fig = go.Figure()
    by_name = {c["name"]: c for c in results["conditions"]}
    for i, name in enumerate(n for n in names if n in by_name):
        fig.add_traces(_curve_traces(by_name[name], PALETTE[i % len(PALETTE)], name, log, what))
    _curve_axes(fig, log, what)
    fig.update_layout(title=title + " (mean of the runs, 95 % band)", height=520)
    return fig


_DASHES = ("solid", "dash", "dot", "dashdot", "longdash", "longdashdot")


def compare_curves(
    runs: Sequence[tuple[str, dict[str, Any]]], names: Sequence[str], log: bool = True, what: str = "return"
) -> go.Figure:
    """Several runs' learning curves overlaid: one colour per (run, condition), one dash pattern per run."""
    fig = go.Figure()
    i = 0
    for k, (label, results) in enumerate(runs):
        by_name = {c["name"]: c for c in results["conditions"]}
        for name in (n for n in names if n in by_name):
            fig.add_traces(
                _curve_traces(
                    by_name[name],
                    PALETTE[i % len(PALETTE)],
                    f"{label}: {name}",
                    log,
                    what,
                    dash=_DASHES[k % len(_DASHES)],
                )
            )
            i += 1
    _curve_axes(fig, log, what)
    what_label = "steps per episode" if what == "steps" else "learning curves"
    fig.update_layout(title=f"{len(runs)} runs compared - {what_label} (mean of the runs, 95 % band)", height=560)
    return fig


def success_over_time(times: Sequence[float], success: Sequence[bool], bins: int = 24) -> go.Figure:
    """Episodes binned by when they were recorded (``times`` in seconds since the epoch, UTC): the episodes
    per bin as bars and the fraction that reached the tube as a line."""
    t = np.asarray(times, dtype=float)
    ok = np.asarray(success, dtype=bool)
    fig = go.Figure()
    if len(t):
        lo, hi = float(t.min()), float(t.max())
        n = bins
        edges = np.linspace(lo, max(hi, lo + 60.0 * bins), n + 1)  # bins of a minute at least
        which = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, n - 1)
        counts = np.bincount(which, minlength=n)
        wins = np.bincount(which, weights=ok, minlength=n)
        keep = counts > 0
        centres = (edges[:-1] + edges[1:]) / 2
        when = (centres[keep] * 1000).astype("datetime64[ms]").astype(str)
        rate = wins[keep] / counts[keep]
        fig.add_trace(
            go.Bar(
                x=when,
                y=counts[keep],
                name="episodes",
                marker={"color": "#c9d6ea"},
                hovertemplate="%{y} episodes<extra></extra>",
            )
        )
        fig.add_trace(
            go.Scatter(
                x=when,
                y=rate,
                mode="lines+markers",
                name="success rate",
                yaxis="y2",
                line={"color": PALETTE[0], "width": 2},
                hovertemplate="%{y:.1%} successful<extra></extra>",
            )
        )
    fig.update_layout(
        title=f"Success rate over time ({len(t)} episodes)",
        height=420,
        yaxis={"title": "episodes", "rangemode": "tozero"},
        yaxis2={
            "title": "success rate",
            "range": [0, 1.05],
            "tickformat": ".0%",
            "overlaying": "y",
            "side": "right",
            "showgrid": False,
        },
        xaxis={"title": "recorded (UTC)"},
        legend={"orientation": "h", "y": -0.25},
    )
    return fig


def model_fit(radii: dict[str, dict[str, Any]]) -> go.Figure:
    """L's coefficients b0..b5 per counting radius (grouped bars) and its R^2 per radius."""
    from plotly.subplots import make_subplots

    fig = make_subplots(
        rows=1,
        cols=2,
        column_widths=[0.68, 0.32],
        horizontal_spacing=0.1,
        subplot_titles=("coefficients of L", "R^2 (fit quality)"),
    )
    labels = ["b0"] + [f"b{j} (beacon {j})" for j in range(1, 6)]
    keys = sorted(radii, key=float)
    for i, key in enumerate(keys):
        a = radii[key]
        fig.add_trace(
            go.Bar(
                x=labels, y=a["coefficients"], name=f"r = {float(key):g}", marker={"color": PALETTE[i % len(PALETTE)]}
            ),
            row=1,
            col=1,
        )
    fig.add_trace(
        go.Bar(
            x=[f"r = {float(k):g}" for k in keys],
            y=[radii[k]["r2"] for k in keys],
            marker={"color": [PALETTE[i % len(PALETTE)] for i in range(len(keys))]},
            showlegend=False,
            name="R^2",
        ),
        row=1,
        col=2,
    )
    fig.update_layout(title="L: n ~ b0 + sum b_j d_j (eq. 11), per counting radius", barmode="group", height=440)
    return fig


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, dict) and "bdata" in value and "dtype" in value:
        array = np.frombuffer(base64.b64decode(value["bdata"]), dtype=np.dtype(value["dtype"]))
        if "shape" in value:
            shape = value["shape"]
            array = array.reshape([int(n) for n in shape.split(",")] if isinstance(shape, str) else shape)
        return _plain(array.tolist())
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    if isinstance(value, np.generic):
        return _plain(value.item())
    return value


def to_json(fig: go.Figure, template: str | None = "plotly_white") -> dict[str, Any]:
    """The figure as a plain JSON document ``{"data": [...], "layout": {...}}`` for ``Plotly.react``: lists, not
    typed arrays, so that the page can read the traces' columns back; NaN as null (a gap)."""
    if template is not None:
        fig.update_layout(template=template)
    doc = fig.to_plotly_json()
    return {"data": _plain(doc.get("data", [])), "layout": _plain(doc.get("layout", {}))}
