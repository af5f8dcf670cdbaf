"""The paper's whole experiment as one study: demonstrations -> analyses -> conditions -> results.

Fig. 6 sweeps the number of demonstrations (``init`` at ``fig6_radius``), Fig. 7 the counting radius (``init``
with ``fig7_demos`` demonstrations, plus ``rl-value``). ``shaping``, its twin ``init-v`` and the control ``flat``
use the Fig. 6 radius and the Fig. 7 demonstration count; ``reward-only`` and the oracles (``oracle-shape``,
``oracle-q``: the solved maze) run once per study, needing no demonstrations. Every condition is compared with
``none`` episode by episode, and in the transfer scorecard (:mod:`.scorecard`) with the config's baseline
and ``none``. The result is the ``results.json`` document of ``docs/formats.md``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from demoshape.core import draws as beacon_draws
from demoshape.core import greedy_optimum, scorecard, statistics
from demoshape.core import maze as maze_mod
from demoshape.core.analysis import Analysis, analyze, analyze_rl, successful
from demoshape.core.configs import StudyConfig as StudyConfig  # defined there, re-exported
from demoshape.core.configs import plan as plan
from demoshape.core.demonstrator import Skill, play
from demoshape.core.demos_format import Demonstration, from_game
from demoshape.core.experiment import (
    BlockResult,
    Condition,
    ConditionResult,
    Progress,
    RunBlock,
    blocks,
    generator_states,
    merge,
    run_block,
)
from demoshape.core.flappy import Physics
from demoshape.core.maze import Maze
from demoshape.core.results_format import FORMAT_VERSION, per_run_document
from demoshape.core.transfer import NEEDS_MODEL, condition_values

StudyProgress = Callable[[str, int, int], None]
"""Called with (what is running, units done, units in all); units are run-episodes."""
Executor = Callable[[list[RunBlock], Progress], list[BlockResult]]
"""Computes blocks of runs, reporting run-episodes done over all the blocks given; any order, same numbers."""


def local_executor(todo: list[RunBlock], progress: Progress) -> list[BlockResult]:
    """In this process, one block after another; the kernel spreads each block's runs over the cores."""
    out: list[BlockResult] = []
    base = 0
    total = sum(b.count * b.settings.episodes for b in todo)
    for b in todo:

        def report(done: int, _all: int, base: int = base) -> None:
            progress(base + done, total)

        out.append(run_block(b, report))
        base += b.count * b.settings.episodes
    return out


def bot_demonstrations(
    count: int, seed: int = 0, physics: Physics | None = None, skill: Skill | None = None, max_ticks: int = 4000
) -> list[Demonstration]:
    """Games by the demonstrator until ``count`` successful episodes exist; every episode of them is returned."""
    physics = physics or Physics()
    out: list[Demonstration] = []
    wins = 0
    game_no = 0
    while wins < count:
        game = play(seed * 1_000_003 + game_no, seed * 7_919 + game_no + 1, skill, physics, max_ticks)
        episodes = from_game(game, f"bot-{seed}-{game_no}", "demonstrator", "bot")
        for e in episodes:
            if wins >= count:
                break
            out.append(e)
            wins += e.success
        game_no += 1
    return out


@dataclass
class StudyResult:
    """A study's inputs and every condition's merged runs, before they become a document."""

    config: StudyConfig
    maze: Maze
    demos: list[Demonstration]
    analyses: dict[tuple[int, float], Analysis]
    rl_analysis: Analysis | None
    conditions: list[ConditionResult]
    wall_s: float
    draws: list[beacon_draws.Draw] = field(default_factory=list)
    """With ``beacon_draws`` > 1, every draw's per-run summaries (draw 0 is this result's own); else empty."""

    def condition(self, name: str) -> ConditionResult:
        """The result of the condition called ``name``."""
        return next(c for c in self.conditions if c.condition.name == name)


def run_study(
    config: StudyConfig,
    demos: Sequence[Demonstration] | None = None,
    progress: StudyProgress | None = None,
    executor: Executor = local_executor,
    runs_per_block: int | None = None,
    on_condition: Callable[[StudyResult], None] | None = None,
) -> StudyResult:
    """The whole study, over ``config.beacon_draws`` beacon placements (:mod:`.draws`).

    ``executor`` computes the blocks of runs (``runs_per_block``, default all runs of a condition in one block);
    a progress callback that raises stops the study between episode blocks; ``on_condition`` sees the partial
    result after each condition of draw 0 (for live views). Draw 0 is the study as configured and is what the
    result holds; draws 1.. run after it, one condition after another through the same executor, and only their
    per-run summaries are kept (``draws``).
    """
    began = time.perf_counter()
    maze = maze_mod.parse(config.layout, name=config.maze) if config.layout else maze_mod.load(config.maze)
    if config.agent.distance_unit != 1.0:  # the maze reads its beacons in the unit L was fitted in
        maze = replace(maze, agent_space=replace(maze.agent_space, unit=config.agent.distance_unit))
    analyses_wanted, _ = plan(config)
    need = max([d for d, _ in analyses_wanted], default=0)
    if demos is None:
        demos = bot_demonstrations(need, seed=config.demo_seed)
    wins = successful(demos)
    if len(wins) < need:
        raise ValueError(f"the study needs {need} successful demonstrations, the file has {len(wins)}")
    used = list(demos) if need == 0 else list(demos)[: list(demos).index(wins[need - 1]) + 1]
    run = _DrawRunner(config, used, progress, executor, runs_per_block, began)
    result = run.draw(config, maze, {}, on_condition)
    if config.beacon_draws > 1:
        kept = {c.condition.name: c for c in result.conditions if c.condition.kind not in NEEDS_MODEL}
        result.draws = [_draw_summary(0, config.beacon_seed, result)]
        for j in range(1, config.beacon_draws):
            seed = beacon_draws.draw_seed(config.beacon_seed, j)
            drawn_maze = beacon_draws.draw_maze(maze, config.beacon_seed, j)
            drawn = run.draw(replace(config, beacon_seed=seed), drawn_maze, kept, label=f"draw {j}: ")
            result.draws.append(_draw_summary(j, seed, drawn))
        result.wall_s = time.perf_counter() - began
    return result


@dataclass
class _DrawRunner:
    """Runs the conditions of one draw, counting progress over every draw of the study."""

    config: StudyConfig
    used: list[Demonstration]
    progress: StudyProgress | None
    executor: Executor
    runs_per_block: int | None
    began: float
    finished: int = 0

    def draw(
        self,
        config: StudyConfig,
        maze: Maze,
        kept: dict[str, ConditionResult],
        on_condition: Callable[[StudyResult], None] | None = None,
        label: str = "",
    ) -> StudyResult:
        """One study at ``config``'s beacon seed in ``maze``; conditions in ``kept`` are reused, not rerun."""
        analyses_wanted, wanted = plan(config)
        wins = successful(self.used)
        analyses = {
            (d, r): analyze(wins[:d], r, beacon_seed=config.beacon_seed, agent=config.agent) for d, r in analyses_wanted
        }
        rl = None
        if "rl-value" in config.conditions:
            physics = wins[0].physics if wins else Physics()
            rl = analyze_rl(
                physics, config.beacon_seed, ticks=config.source_rl_ticks, seed=config.learning.seed, agent=config.agent
            )
        total = self.config.units
        results: list[ConditionResult] = []
        for name, kind, d, r in wanted:
            if name in kept:
                results.append(kept[name])
                continue
            model = None
            if kind == "rl-value" and rl is not None:
                model = rl.model
            elif d is not None and r is not None:
                model = analyses[(d, r)].model
            values = condition_values(kind, maze, model, config.value_scale, config.learning.gamma)
            cond = Condition(name, kind, d, r, values)

            def tick(done: int, _all: int, name: str = name, base: int = self.finished) -> None:
                if self.progress:
                    self.progress(label + name, base + done, total)

            todo = blocks(maze, cond, config.learning, self.runs_per_block or config.learning.runs)
            results.append(merge(cond, config.learning, self.executor(todo, tick)))
            self.finished += config.learning.runs * config.learning.episodes
            if on_condition is not None:
                on_condition(self._result(config, maze, analyses, rl, results))
        return self._result(config, maze, analyses, rl, results)

    def _result(
        self,
        config: StudyConfig,
        maze: Maze,
        analyses: dict[tuple[int, float], Analysis],
        rl: Analysis | None,
        results: list[ConditionResult],
    ) -> StudyResult:
        return StudyResult(config, maze, self.used, analyses, rl, list(results), time.perf_counter() - self.began)


def _draw_summary(draw: int, seed: int, result: StudyResult) -> beacon_draws.Draw:
    first = next(iter(result.analyses.values()), result.rl_analysis)
    return beacon_draws.Draw(
        draw,
        seed,
        first.agent_space.to_list() if first is not None else [],
        result.maze.agent_space.to_list(),
        {c.condition.name: c.returns[:, 0].copy() for c in result.conditions},
        {c.condition.name: c.returns.sum(axis=1) for c in result.conditions},
    )


def _finite_or_none(values: np.ndarray) -> list[float | None]:
    return [None if not np.isfinite(v) else float(v) for v in values]


def condition_document(
    c: ConditionResult,
    baseline: ConditionResult | None,
    rng_state: np.ndarray | None = None,
    maze: Maze | None = None,
) -> dict[str, Any]:
    """One condition's curves, totals and policy as JSON; with a baseline, where it beats it (per episode).

    With ``rng_state`` (the runs' start states) it keeps every run too (``per_run``, format 2); with the
    ``maze``, when its greedy policies reach the optimum (``greedy_optimum``).
    """
    curve = statistics.curve(c.returns)
    totals = c.returns.sum(axis=1)
    total_curve = statistics.curve(totals[:, None])
    doc: dict[str, Any] = {
        "name": c.condition.name,
        "kind": c.condition.kind,
        "demos": c.condition.demos,
        "radius": c.condition.radius,
        "runs": int(c.returns.shape[0]),
        "mean_return": curve.mean.tolist(),
        "std_return": curve.std.tolist(),
        "ci_low": curve.ci_low.tolist(),
        "ci_high": curve.ci_high.tolist(),
        "mean_steps": c.steps.mean(axis=0).tolist(),
        "total_return": {
            "mean": float(total_curve.mean[0]),
            "ci_low": float(total_curve.ci_low[0]),
            "ci_high": float(total_curve.ci_high[0]),
        },
        "settle_episode": statistics.settle_episode(curve.mean),
        "greedy_return": _finite_or_none(c.greedy),
        "truncated_episodes": c.truncated,
        "greedy_policy": c.mean_q.argmax(axis=1).tolist(),
        "state_value": np.round(c.mean_q.max(axis=1), 4).tolist(),
        "initial_value": None if c.condition.values is None else np.round(c.condition.values, 4).tolist(),
        "wall_s": c.wall_s,
    }
    if baseline is not None and baseline is not c:
        doc["vs_none"] = statistics.compare(c.returns, baseline.returns)
    if maze is not None and c.greedy_curve.size:
        doc["greedy_optimum"] = greedy_optimum.greedy_optimum_document(
            c.greedy_curve,
            c.closest_curve,
            c.greedy_episodes,
            maze.optimal_return(),
            int(greedy_optimum.goal_distances(maze)[maze.index(maze.start)]),
        )
    if rng_state is not None:
        doc["per_run"] = per_run_document(c.returns, c.steps, rng_state)
    return doc


PARTIAL_RESAMPLES = 1000
"""Bootstrap resamples of the scorecard in a partial document (a live view, rebuilt after every condition); the
final document has the full :data:`~demoshape.core.intervals.RESAMPLES`."""


def scorecard_document(result: StudyResult, resamples: int | None = None) -> dict[str, Any]:
    """The transfer scorecard of the study's conditions against its baseline (and ``none``), from the runs' returns."""
    settings = scorecard.ScorecardSettings(baselines=(result.config.scorecard_baseline, scorecard.ALSO_SHOWN))
    if resamples is not None:
        settings = replace(settings, resamples=resamples)
    return scorecard.scorecard({c.condition.name: c.returns for c in result.conditions}, settings)


def results_document(result: StudyResult, partial: bool = False) -> dict[str, Any]:
    """``results.json``: everything needed to rerun, and everything measured.

    ``partial``: a live view of a study still running (marked so, its scorecard's intervals from fewer resamples).
    """
    baseline = next((c for c in result.conditions if c.condition.kind == "none"), None)
    steps = int(sum(int(c.steps.sum()) for c in result.conditions))
    learn_s = sum(c.wall_s for c in result.conditions)
    analyses = [
        {
            "demos": a.demos,
            "radius": a.radius,
            "coefficients": a.model.coefficients.tolist(),
            "r2": a.model.r2,
            "cv_r2": a.model.cv_r2,
            "beacons": a.agent_space.to_list(),
        }
        for a in result.analyses.values()
    ]
    if result.rl_analysis is not None:
        analyses.append(
            {
                "demos": 0,
                "radius": None,
                "source": "rl-value",
                "coefficients": result.rl_analysis.model.coefficients.tolist(),
                "r2": result.rl_analysis.model.r2,
                "cv_r2": result.rl_analysis.model.cv_r2,
                "beacons": result.rl_analysis.agent_space.to_list(),
            }
        )
    m = result.maze
    rng_state = generator_states(result.config.learning)
    return {
        "format_version": FORMAT_VERSION,
        "config": result.config.to_dict(),
        "maze": {
            "name": m.name,
            "rows": m.rows,
            "cols": m.cols,
            "optimal_return": m.optimal_return(),
            "layout": list(m.grid),
            "start": list(m.start),
            "goal": list(m.goal),
            "beacons": m.agent_space.to_list(),
        },
        "demonstrations": {
            "episodes": len(result.demos),
            "successful": len(successful(result.demos)),
            "episode_ids": [d.episode_id for d in result.demos],
        },
        "analyses": analyses,
        "conditions": [condition_document(c, baseline, rng_state, m) for c in result.conditions],
        "timing": {
            "wall_s": result.wall_s,
            "learning_s": learn_s,
            "agent_steps": steps,
            "agent_steps_per_s": steps / learn_s if learn_s > 0 else 0.0,
        },
        "scorecard": scorecard_document(result, PARTIAL_RESAMPLES if partial else None),
        **({"draws": beacon_draws.draws_document(result.draws)} if result.draws else {}),
        **({"partial": True} if partial else {}),
    }


def with_learning(config: StudyConfig, **changes: Any) -> StudyConfig:
    """A copy of ``config`` with some :class:`LearningSettings` changed."""
    return replace(config, learning=replace(config.learning, **changes))
