"""Study subcommands: ``reproduce`` (the paper's experiment) and ``analyze`` (counts and L of a demonstrations file)."""

from __future__ import annotations

import argparse
import json
import sys
import textwrap
from pathlib import Path
from typing import Any

from demoshape.cli import setting_flags
from demoshape.core.configs import AgentSettings, AnalysisSettings, LearningSettings, StudyConfig
from demoshape.core.settings_spec import specs
from demoshape.core.transfer import CONDITION_KINDS, ValueScale

KIND_HELP = "Comma-separated, some of: " + " ".join(f"{k.name}: {k.description}" for k in CONDITION_KINDS)


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``reproduce`` and ``analyze``; their settings' flags are generated from the domain's dataclasses."""
    p = sub.add_parser("reproduce", help="run the paper's experiment and write results.json and report.html")
    setting_flags.add_all(p, StudyConfig, ("maze",))
    setting_flags.add_all(p, LearningSettings, ("runs", "episodes"))
    setting_flags.add_all(p, StudyConfig, ("demos", "radii", "conditions"), conditions=KIND_HELP)
    p.add_argument("--demos-file", help="demonstrations (JSON Lines); default: the scripted demonstrator")
    setting_flags.add_all(
        p, LearningSettings, ("seed", "alpha", "gamma", "epsilon"), seed="It also seeds the demonstrator's games."
    )
    setting_flags.add_all(p, ValueScale, ("scale", "offset"))
    setting_flags.add_all(p, StudyConfig, ("beacon_seed", "beacon_draws", "baseline"))
    setting_flags.add_all(p, AgentSettings, specs(AgentSettings))
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_reproduce)

    a = sub.add_parser("analyze", help="visit counts and L of a demonstrations file")
    a.add_argument("--demos-file", required=True)
    setting_flags.add(a, setting_flags.item(specs(AnalysisSettings)["radii"], "radius"), required=True)
    setting_flags.add_all(a, AnalysisSettings, ("beacon_seed",))
    setting_flags.add_all(a, AgentSettings, specs(AgentSettings))
    a.add_argument("--out", required=True)
    a.set_defaults(run=_analyze)


def _fail(message: str) -> int:
    print(f"demoshape: {message}", file=sys.stderr)
    return 2


def _reproduce(args: argparse.Namespace) -> int:
    from demoshape.core import demos_format, maze
    from demoshape.core.study import results_document, run_study
    from demoshape.presentation import report

    try:
        maze.load(args.maze)
        demos = demos_format.read(args.demos_file) if args.demos_file else None
        config = StudyConfig(
            **setting_flags.values(args, StudyConfig),
            learning=LearningSettings(**setting_flags.values(args, LearningSettings)),
            value_scale=ValueScale(**setting_flags.values(args, ValueScale)),
            agent=AgentSettings(**setting_flags.values(args, AgentSettings)),
            demo_seed=args.seed,
        )
    except (OSError, ValueError) as exc:
        return _fail(str(exc))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=1, unit=" run-episodes", unit_scale=True, dynamic_ncols=True, file=sys.stderr)

    def progress(name: str, done: int, total: int) -> None:
        if bar is not None:
            bar.total = total
            bar.set_description(name)
            bar.update(done - bar.n)

    try:
        result = run_study(config, demos, progress)
    except ValueError as exc:
        return _fail(str(exc))
    finally:
        if bar is not None:
            bar.close()
    doc = results_document(result)
    demos_format.write(str(out / "demos.jsonl"), result.demos)
    (out / "results.json").write_text(json.dumps(doc))
    analyses = [a.to_dict() for a in result.analyses.values()]
    demo_docs = [d.to_json() for d in result.demos if d.success]
    (out / "report.html").write_text(report.build(doc, demo_docs, analyses), encoding="utf-8")
    _print_summary(doc)
    _print_fits(doc)
    print(
        f"wrote {out / 'results.json'}, {out / 'report.html'}, {out / 'demos.jsonl'} in {doc['timing']['wall_s']:.1f} s"
    )
    return 0


def _print_summary(doc: dict[str, Any]) -> None:
    print(f"maze {doc['maze']['name']}: optimal return {doc['maze']['optimal_return']:g}")
    print(f"{'condition':24s} {'ep 1':>10s} {'ep 3':>10s} {'ep 10':>9s} {'last':>8s} {'summed':>11s}")
    for c in doc["conditions"]:
        m = c["mean_return"]
        cells = [f"{m[i]:10.0f}" if i < len(m) else f"{'-':>10s}" for i in (0, 2)]
        cells.append(f"{m[9]:9.0f}" if len(m) > 9 else f"{'-':>9s}")
        print(f"{c['name']:24s} {' '.join(cells)} {m[-1]:8.0f} {c['total_return']['mean']:11.0f}")
    from demoshape.presentation import scorecard_table

    chosen = scorecard_table.baselines(doc)
    if chosen:
        print()
        print(scorecard_table.text(doc))
        print(textwrap.fill(scorecard_table.caption(doc, chosen[0]), width=118))
    if any("greedy_optimum" in c for c in doc["conditions"]):
        print()
        _print_greedy(doc)
    if doc.get("draws"):
        print()
        _print_draws(doc["draws"])


def _print_greedy(doc: dict[str, Any]) -> None:
    """Runs whose greedy policy reaches the optimum (and when, at block resolution), and the walk's progress."""
    print("greedy policy from the start, evaluated every block of episodes (block resolution):")
    print(f"{'condition':24s} {'optimal':>9s} {'first (median)':>15s} {'reaching':>9s} {'progress':>9s}")
    for c in doc["conditions"]:
        g = c.get("greedy_optimum")
        if not g:
            continue
        runs = len(g["first_optimal"])
        firsts = sorted(f for f in g["first_optimal"] if f is not None)
        median = f"{firsts[len(firsts) // 2]}" if firsts else "-"
        progress = g["mean_progress"][-1] if g["mean_progress"] else 0.0
        print(
            f"{c['name']:24s} {g['runs_optimal']:>4d}/{runs:<4d} {median:>15s} "
            f"{g['runs_reaching']:>4d}/{runs:<4d} {progress:9.3f}"
        )


def _print_draws(draws: dict[str, Any]) -> None:
    """The spread of the per-draw means across beacon draws beside the runs' spread within a draw."""
    print(f"beacon draws: {draws['count']} placements ({draws['seed_rule']})")
    print(
        f"{'condition':24s} {'ep 1 mean':>11s} {'sd draws':>9s} {'sd runs':>9s} {'summed mean':>12s} "
        f"{'sd draws':>9s} {'sd runs':>9s} {'summed range':>21s}"
    )
    for c in draws["conditions"]:
        e, t = c["episode_1"], c["summed"]
        span = f"{t['min']:.0f}..{t['max']:.0f}"
        print(
            f"{c['name']:24s} {e['mean']:11.0f} {e['sd']:9.0f} {e['run_sd']:9.0f} {t['mean']:12.0f} "
            f"{t['sd']:9.0f} {t['run_sd']:9.0f} {span:>21s}"
        )


def _analyze(args: argparse.Namespace) -> int:
    from demoshape.core import demos_format
    from demoshape.core.analysis import analyze

    try:
        agent = AgentSettings(**setting_flags.values(args, AgentSettings))
        demos = demos_format.read(args.demos_file)
        result = analyze(demos, args.radius, beacon_seed=args.beacon_seed, agent=agent)
    except (OSError, ValueError) as exc:
        return _fail(str(exc))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    doc = result.to_dict()
    (out / "analysis.json").write_text(json.dumps(doc))
    print(
        f"{result.demos} successful demonstrations, radius {args.radius:g}: "
        f"coefficients {[round(b, 4) for b in result.model.coefficients.tolist()]}, R^2 {result.model.r2:.4f}"
        f" ({agent.cv_folds}-fold cross-validated {_r2(result.model.cv_r2)})"
    )
    return 0


def _r2(value: float | None) -> str:
    return "-" if value is None else f"{value:.4f}"


def _print_fits(doc: dict[str, Any]) -> None:
    """L's fit quality per analysis: in-sample and cross-validated R^2 (the agent settings are in the config)."""
    agent = doc["config"]["agent"]
    print(f"L ({agent['l_model']} on {agent['count_target']}, distance unit {agent['distance_unit']:g}):")
    for a in doc["analyses"]:
        what = a.get("source") or f"d={a['demos']} r={a['radius']:g}"
        print(f"  {what:16s} R^2 {_r2(a['r2'])}, {agent['cv_folds']}-fold cross-validated {_r2(a.get('cv_r2'))}")
