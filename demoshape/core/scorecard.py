"""The transfer scorecard: how much each condition gains over a baseline, with uncertainty and corrected tests.

Per condition, from its ``(runs, episodes)`` returns, against a baseline condition (by default ``reward-only``:
the rewards known without any demonstration, the fair baseline for "did the demonstrations help?"; ``none`` is
shown too). The metrics (Taylor & Stone 2009 for the first five; Agarwal et al. 2021 for IQM and P(improve)):

- **jumpstart**: mean return of episode 1 minus the baseline's.
- **AUC** (total reward): a run's summed return, averaged over the runs; ``auc_gain`` is the difference.
- **transfer ratio**: ``(AUC_cond - AUC_base) / |AUC_base|``, the area gained as a fraction of the baseline's
  area. Returns are negative costs here, so the textbook ``AUC_cond / AUC_base`` would read backwards; this
  one is 0 for no change, > 0 for better, and -1 for twice the baseline's cost.
- **time to threshold**: the first episode (1-based) whose mean return reaches the threshold (default: the
  baseline's final-episode mean), or None when the curve never does.
- **asymptote**: the mean return of the last 10 % of the episodes (at least one).
- **share of the oracle's gain**: ``(cond - base) / (oracle - base)`` on the AUC and on episode 1, when the
  oracle condition (``oracle-q``: Q0 = Q*, the ceiling) is in the study; None otherwise.
- **IQM** of the runs' summed returns with a stratified bootstrap 95 % interval (:mod:`.intervals`).
- **P(improve)**: the chance that a run of the condition has a larger summed return than a run of the baseline.
- **per-episode tests**: Welch p per episode, raw and corrected (Holm, Benjamini-Hochberg; :mod:`.multiple_testing`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from demoshape.core import intervals, multiple_testing, statistics

DEFAULT_BASELINE = "reward-only"
ALSO_SHOWN = "none"
ORACLE = "oracle-q"


@dataclass(frozen=True)
class ScorecardSettings:
    """How a scorecard is computed; stored beside it in the results document."""

    baselines: tuple[str, ...] = (DEFAULT_BASELINE, ALSO_SHOWN)
    """Conditions every condition is compared with; the first is the chosen one."""
    oracle: str = ORACLE
    """The condition whose gain is the reachable ceiling (ignored when the study does not run it)."""
    threshold: float | None = None
    """Return the time to threshold waits for; None: each baseline's final-episode mean."""
    tail_fraction: float = 0.1
    """Share of the last episodes whose mean is the asymptote."""
    alpha: float = statistics.ALPHA
    """Significance level of the per-episode tests (raw and corrected)."""
    resamples: int = intervals.RESAMPLES
    confidence: float = intervals.CONFIDENCE
    seed: int = intervals.SEED

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON values."""
        out = asdict(self)
        out["baselines"] = list(self.baselines)
        out["score"] = "summed return of a run"
        return out


def jumpstart(returns: np.ndarray, baseline: np.ndarray) -> float:
    """Mean return of episode 1 minus the baseline's."""
    return float(returns[:, 0].mean() - baseline[:, 0].mean())


def auc(returns: np.ndarray) -> float:
    """Area under the learning curve: the summed return of a run, averaged over the runs."""
    return float(returns.sum(axis=1).mean())


def transfer_ratio(returns: np.ndarray, baseline: np.ndarray) -> float | None:
    """``(AUC - AUC_base) / |AUC_base|``; None when the baseline's area is 0."""
    base = auc(baseline)
    return None if base == 0 else (auc(returns) - base) / abs(base)


def time_to_threshold(returns: np.ndarray, threshold: float) -> int | None:
    """First episode (1-based) whose mean return over the runs is >= ``threshold``; None if none is."""
    reached = np.flatnonzero(returns.mean(axis=0) >= threshold)
    return int(reached[0]) + 1 if reached.size else None


def tail_length(episodes: int, fraction: float) -> int:
    """Episodes in the tail: ``ceil(fraction * episodes)`` (rounding noise of the product ignored), >= 1."""
    return max(1, math.ceil(round(fraction * episodes, 9)))


def asymptote(returns: np.ndarray, fraction: float = 0.1) -> float:
    """Mean return over the runs and the last ``fraction`` of the episodes."""
    return float(returns[:, -tail_length(returns.shape[1], fraction) :].mean())


def oracle_share(value: float, base: float, oracle: float) -> float | None:
    """``(value - base) / (oracle - base)``: 1 = all the oracle's gain, 0 = none; None when the oracle gains 0."""
    return None if oracle == base else (value - base) / (oracle - base)


def condition_summary(name: str, returns: np.ndarray, s: ScorecardSettings) -> dict[str, Any]:
    """What one condition scores on its own: episode 1, AUC, asymptote, IQM of the runs' sums with its interval."""
    value, low, high = intervals.iqm_interval(returns.sum(axis=1), s.resamples, s.confidence, s.seed)
    return {
        "name": name,
        "runs": int(returns.shape[0]),
        "episodes": int(returns.shape[1]),
        "first_episode": float(returns[:, 0].mean()),
        "auc": auc(returns),
        "asymptote": asymptote(returns, s.tail_fraction),
        "iqm": {"value": value, "ci_low": low, "ci_high": high},
    }


def comparison(
    name: str,
    returns: np.ndarray,
    baseline: np.ndarray,
    oracle: np.ndarray | None,
    threshold: float,
    s: ScorecardSettings,
) -> dict[str, Any]:
    """One condition against one baseline: every metric of the module's docstring that needs a baseline."""
    if returns.shape[1] != baseline.shape[1]:
        raise ValueError(f"{name} has {returns.shape[1]} episodes, the baseline {baseline.shape[1]}")
    share = None
    if oracle is not None:
        share = {
            "jumpstart": oracle_share(
                float(returns[:, 0].mean()), float(baseline[:, 0].mean()), float(oracle[:, 0].mean())
            ),
            "auc": oracle_share(auc(returns), auc(baseline), auc(oracle)),
        }
    p, low, high = intervals.improvement_interval(
        returns.sum(axis=1), baseline.sum(axis=1), s.resamples, s.confidence, s.seed
    )
    return {
        "name": name,
        "jumpstart": jumpstart(returns, baseline),
        "auc_gain": auc(returns) - auc(baseline),
        "transfer_ratio": transfer_ratio(returns, baseline),
        "time_to_threshold": time_to_threshold(returns, threshold),
        "asymptote_gain": asymptote(returns, s.tail_fraction) - asymptote(baseline, s.tail_fraction),
        "oracle_share": share,
        "probability_of_improvement": {"value": p, "ci_low": low, "ci_high": high},
        "episodes": multiple_testing.episode_tests(returns, baseline, s.alpha),
    }


def scorecard(returns: Mapping[str, np.ndarray], settings: ScorecardSettings | None = None) -> dict[str, Any]:
    """The scorecard of the conditions ``returns`` (name -> ``(runs, episodes)``), in their order.

    Baselines not among the conditions are left out of ``against`` (a partial study may not have run them yet);
    ``baseline`` names the chosen one all the same.
    """
    s = settings or ScorecardSettings()
    oracle = returns.get(s.oracle)
    against: dict[str, Any] = {}
    for base_name in dict.fromkeys(s.baselines):
        base = returns.get(base_name)
        if base is None:
            continue
        threshold = float(base[:, -1].mean()) if s.threshold is None else s.threshold
        against[base_name] = {
            "threshold": threshold,
            "conditions": [comparison(n, r, base, oracle, threshold, s) for n, r in returns.items()],
        }
    return {
        "baseline": s.baselines[0],
        "oracle": s.oracle if oracle is not None else None,
        "settings": s.to_dict(),
        "conditions": [condition_summary(n, r, s) for n, r in returns.items()],
        "against": against,
    }
