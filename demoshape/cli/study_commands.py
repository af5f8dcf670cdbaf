"""Study subcommands: ``reproduce`` (the paper's experiment) and ``analyze`` (counts and L of a demonstrations file)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from demoshape.core.transfer import KINDS


def _ints(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}") from None


def _floats(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}") from None


def _kinds(text: str) -> tuple[str, ...]:
    kinds = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise argparse.ArgumentTypeError(f"unknown conditions {bad}; expected some of {', '.join(KINDS)}")
    return kinds


def add_commands(sub: argparse._SubParsersAction[Any]) -> None:
    """Adds ``reproduce`` and ``analyze``."""
    p = sub.add_parser("reproduce", help="run the paper's experiment and write results.json and report.html")
    p.add_argument("--maze", default="fig3", help="shipped layout name or layout file (default fig3)")
    p.add_argument("--runs", type=int, default=40)
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--demos", type=_ints, default=(5, 20, 100), help="Fig. 6 demonstration counts")
    p.add_argument("--radii", type=_floats, default=(0.0, 2.0, 5.0, 10.0), help="Fig. 7 counting radii")
    p.add_argument("--conditions", type=_kinds, default=KINDS, help=f"some of {','.join(KINDS)}")
    p.add_argument("--demos-file", help="demonstrations (JSON Lines); default: the scripted demonstrator")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--alpha", type=float, default=0.1)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--epsilon", type=float, default=0.05)
    p.add_argument("--scale", type=float, default=1.0, help="height of V's range over the maze (default 1)")
    p.add_argument("--offset", type=float, default=0.0, help="V's lowest value over the maze (default 0)")
    p.add_argument("--beacon-seed", type=int, default=0, help="places the source task's random beacons")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_reproduce)

    a = sub.add_parser("analyze", help="visit counts and L of a demonstrations file")
    a.add_argument("--demos-file", required=True)
    a.add_argument("--radius", type=float, required=True)
    a.add_argument("--beacon-seed", type=int, default=0)
    a.add_argument("--out", required=True)
    a.set_defaults(run=_analyze)


def _fail(message: str) -> int:
    print(f"demoshape: {message}", file=sys.stderr)
    return 2


def _reproduce(args: argparse.Namespace) -> int:
    from demoshape.core import demos_format, maze
    from demoshape.core.experiment import LearningSettings
    from demoshape.core.study import StudyConfig, results_document, run_study
    from demoshape.core.transfer import ValueScale
    from demoshape.presentation import report

    try:
        maze.load(args.maze)
        demos = demos_format.read(args.demos_file) if args.demos_file else None
        config = StudyConfig(
            maze=args.maze,
            demos=args.demos,
            radii=args.radii,
            conditions=args.conditions,
            learning=LearningSettings(
                runs=args.runs,
                episodes=args.episodes,
                alpha=args.alpha,
                gamma=args.gamma,
                epsilon=args.epsilon,
                seed=args.seed,
            ),
            value_scale=ValueScale(scale=args.scale, offset=args.offset),
            beacon_seed=args.beacon_seed,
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


def _analyze(args: argparse.Namespace) -> int:
    from demoshape.core import demos_format
    from demoshape.core.analysis import analyze

    try:
        demos = demos_format.read(args.demos_file)
        result = analyze(demos, args.radius, beacon_seed=args.beacon_seed)
    except (OSError, ValueError) as exc:
        return _fail(str(exc))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    doc = result.to_dict()
    (out / "analysis.json").write_text(json.dumps(doc))
    print(
        f"{result.demos} successful demonstrations, radius {args.radius:g}: "
        f"coefficients {[round(b, 4) for b in result.model.coefficients.tolist()]}, R^2 {result.model.r2:.4f}"
    )
    return 0
