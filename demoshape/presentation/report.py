"""``report.html``: one self-contained page (plotly.js inlined, works offline) with the study's figures and table."""

from __future__ import annotations

import html
from collections.abc import Sequence
from typing import Any

import plotly.io as pio

from demoshape.presentation import figures, maze_figures, scorecard_table


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:,.0f}"


def episode_ranges(episodes: list[int]) -> str:
    """``[1, 2, 3, 7, 9, 10]`` -> ``"1-3, 7, 9-10"``."""
    runs: list[list[int]] = []
    for e in episodes:
        if runs and e == runs[-1][1] + 1:
            runs[-1][1] = e
        else:
            runs.append([e, e])
    return ", ".join(str(a) if a == b else f"{a}-{b}" for a, b in runs) or "none"


def significance_list(results: dict[str, Any]) -> str:
    items = []
    for c in results["conditions"]:
        vs = c.get("vs_none")
        if vs is None:
            continue
        items.append(
            f"<li><b>{html.escape(c['name'])}</b>: better in episodes {episode_ranges(vs['better'])}; "
            f"worse in {episode_ranges(vs['worse'])}</li>"
        )
    return f"<ul>{''.join(items)}</ul>"


def summary_table(results: dict[str, Any]) -> str:
    """The measured table: returns at chosen episodes, totals, settling, greedy policies, significance."""
    optimal = results["maze"]["optimal_return"]
    head = (
        "<tr><th>condition</th><th>episode 1</th><th>episode 3</th><th>episode 10</th><th>last</th>"
        "<th>summed return</th><th>settles at</th><th>greedy = optimal</th>"
        "<th>better than none</th><th>worse than none</th></tr>"
    )
    rows = []
    for c in results["conditions"]:
        m = c["mean_return"]

        def at(i: int, m: list[float] = m) -> str:
            return _fmt(m[i]) if i < len(m) else "-"

        greedy = c["greedy_return"]
        optimal_runs = sum(1 for g in greedy if g is not None and g == optimal)
        vs = c.get("vs_none")
        better = "-" if vs is None else str(len(vs["better"]))
        worse = "-" if vs is None else str(len(vs["worse"]))
        rows.append(
            f"<tr><td>{html.escape(c['name'])}</td><td>{at(0)}</td><td>{at(2)}</td><td>{at(9)}</td>"
            f"<td>{at(len(m) - 1)}</td><td>{_fmt(c['total_return']['mean'])}</td>"
            f"<td>{c['settle_episode']}</td><td>{optimal_runs}/{c['runs']}</td>"
            f"<td>{better}</td><td>{worse}</td></tr>"
        )
    return f"<table>{head}{''.join(rows)}</table>"


def _scorecard_section(results: dict[str, Any]) -> str:
    tables = scorecard_table.html_tables(results)
    return f"<h2>Transfer scorecard</h2>{tables}" if tables else ""


def build(results: dict[str, Any], demos: Sequence[dict[str, Any]], analyses: Sequence[dict[str, Any]]) -> str:
    """The whole page. ``demos`` are demonstration documents, ``analyses`` analysis documents with counts."""
    names = [c["name"] for c in results["conditions"]]
    cfg = results["config"]
    r6, d7 = cfg["fig6_radius"], cfg["fig7_demos"]
    fig6 = ["none"] + [n for n in names if n.startswith("init ") and n.endswith(f" r={r6:g}")]
    fig7 = ["none"] + [n for n in names if n.startswith(f"init d={d7} ")] + ["rl-value"]
    controls = ["none"] + [n for n in names if not n.startswith("init ") and n not in ("none", "rl-value")]
    transfer = next((n for n in names if n.startswith(f"init d={d7} r={r6:g}")), names[-1])
    figs = [
        figures.learning_curves(results, fig6, "Fig. 6 - number of demonstrations"),
        figures.learning_curves(results, fig7, "Fig. 7 - counting radius"),
        figures.learning_curves(results, controls, "Controls - where the gain comes from"),
        figures.learning_curves(results, list(dict.fromkeys(fig6 + controls)), "Steps per episode", what="steps"),
        maze_figures.maze_policy(results, transfer),
        maze_figures.maze_policy(results, "none") if "none" in names else None,
        maze_figures.maze_values(results, transfer, "initial_value"),
        figures.trajectories(demos),
    ]
    figs += [figures.visit_counts(a) for a in analyses]
    parts = []
    first = True
    for fig in figs:
        if fig is None:
            continue
        parts.append(pio.to_html(fig, full_html=False, include_plotlyjs=first))
        first = False
    maze = results["maze"]
    timing = results["timing"]
    intro = (
        f"<p>Maze <b>{html.escape(str(maze['name']))}</b> ({maze['rows']}x{maze['cols']}), optimal return "
        f"{maze['optimal_return']:g}. {cfg['learning']['runs']} runs per condition, "
        f"{cfg['learning']['episodes']} episodes, alpha {cfg['learning']['alpha']}, gamma "
        f"{cfg['learning']['gamma']}, epsilon {cfg['learning']['epsilon']}, value scale "
        f"{cfg['value_scale']['scale']}. {timing['agent_steps']:,} agent steps in "
        f"{timing['learning_s']:.1f} s ({timing['agent_steps_per_s'] / 1e6:.0f} M/s); study "
        f"{timing['wall_s']:.1f} s.</p>"
    )
    style = (
        "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;color:#222}"
        "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 7px;"
        "text-align:right}td:first-child{text-align:left}"
    )
    return (
        f"<!doctype html><html><head><meta charset='utf-8'><title>demoshape report</title>"
        f"<style>{style}</style></head><body><h1>demoshape: transfer from demonstrations</h1>{intro}"
        f"<h2>Measured</h2>{summary_table(results)}<p>Returns are means over the runs. 'Better/worse "
        f"than none': episodes where Welch's t-test over the runs gives p &lt; 0.05 (no correction for the many "
        f"episodes).</p>{significance_list(results)}"
        f"{_scorecard_section(results)}"
        f"{''.join(parts)}</body></html>"
    )
