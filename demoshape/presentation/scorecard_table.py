"""The transfer scorecard of a results document as table rows: the CLI's summary and ``report.html`` share them.

One row per condition against one baseline (``scorecard.against[baseline]``): jumpstart, AUC, transfer ratio,
time to threshold, IQM [95 % CI] of the runs' summed returns, P(improve) [95 % CI], the share of the oracle's
AUC gain, and how many episodes are significantly better / worse after Holm's correction.
"""

from __future__ import annotations

import html
from collections.abc import Callable
from typing import Any

HEADERS = (
    "condition",
    "jumpstart",
    "AUC",
    "ratio",
    "reaches at",
    "IQM [95 % CI]",
    "P(improve) [CI]",
    "oracle share",
    "Holm +/-",
)
Number = Callable[[float], str]


def compact(x: float | None) -> str:
    """A return in few characters: ``-1.661M``, ``-39.2k``, ``-417``."""
    if x is None:
        return "-"
    a = abs(x)
    if a >= 1e6:
        return f"{x / 1e6:.3f}M"
    if a >= 1e4:
        return f"{x / 1e3:.1f}k"
    return f"{x:.0f}"


def full(x: float | None) -> str:
    """A return with thousands separators: ``-1,660,625``."""
    return "-" if x is None else f"{x:,.0f}"


def _signed(text: str) -> str:
    return text if text.startswith("-") or text == "-" else "+" + text


def baselines(results: dict[str, Any]) -> list[str]:
    """The baselines the document's scorecard has tables for, the chosen one first (none for an old document)."""
    card = results.get("scorecard") or {}
    return list(card.get("against", {}))


def rows(results: dict[str, Any], baseline: str, number: Number = compact) -> list[list[str]]:
    """One row of :data:`HEADERS` per condition, against ``baseline``."""
    card = results["scorecard"]
    own = {c["name"]: c for c in card["conditions"]}
    out = []
    for r in card["against"][baseline]["conditions"]:
        c = own[r["name"]]
        iqm, p = c["iqm"], r["probability_of_improvement"]
        ratio = r["transfer_ratio"]
        share = (r["oracle_share"] or {}).get("auc")
        holm = r["episodes"]["significant"]["holm"]
        out.append(
            [
                r["name"],
                _signed(number(r["jumpstart"])),
                number(c["auc"]),
                "-" if ratio is None else f"{ratio:+.1%}",
                "never" if r["time_to_threshold"] is None else str(r["time_to_threshold"]),
                f"{number(iqm['value'])} [{number(iqm['ci_low'])}, {number(iqm['ci_high'])}]",
                f"{p['value']:.2f} [{p['ci_low']:.2f}, {p['ci_high']:.2f}]",
                "-" if share is None else f"{share:.2f}",
                f"{len(holm['better'])}/{len(holm['worse'])}",
            ]
        )
    return out


def caption(results: dict[str, Any], baseline: str) -> str:
    """What the table against ``baseline`` shows, in one sentence with its settings."""
    card = results["scorecard"]
    s = card["settings"]
    threshold = card["against"][baseline]["threshold"]
    how = f"{baseline}'s final-episode mean" if s["threshold"] is None else "given"
    oracle = f"of {card['oracle']}'s AUC gain" if card["oracle"] else "(no oracle condition in this study)"
    return (
        f"Against {baseline}: jumpstart = episode-1 mean minus {baseline}'s; AUC = a run's summed return, mean over "
        f"runs; ratio = (AUC - AUC_base) / |AUC_base|; reaches at = first episode whose mean return is >= "
        f"{threshold:,.0f} ({how}); IQM of the runs' summed returns and P(a run beats a {baseline} run) with 95 % "
        f"bootstrap intervals ({s['resamples']:,} resamples, seed {s['seed']}); oracle share {oracle}; Holm +/-: "
        f"episodes significantly better / worse (Welch, p < {s['alpha']:g} after Holm's correction over the episodes)."
    )


def text(results: dict[str, Any]) -> str:
    """The CLI's tables: one per baseline, fixed-width columns."""
    parts = []
    for baseline in baselines(results):
        body = rows(results, baseline)
        table = [list(HEADERS), *body]
        widths = [max(len(r[i]) for r in table) for i in range(len(HEADERS))]
        lines = [
            "  ".join(
                cell.ljust(w) if i == 0 else cell.rjust(w) for i, (cell, w) in enumerate(zip(r, widths, strict=True))
            )
            for r in table
        ]
        threshold = results["scorecard"]["against"][baseline]["threshold"]
        parts.append(f"scorecard against {baseline} (threshold {threshold:,.0f}):\n" + "\n".join(lines))
    return "\n\n".join(parts)


def html_tables(results: dict[str, Any]) -> str:
    """The report's tables, with full numbers and a caption each; empty for a document without a scorecard."""
    parts = []
    for baseline in baselines(results):
        head = "".join(f"<th>{html.escape(h)}</th>" for h in HEADERS)
        body = "".join(
            "<tr>" + "".join(f"<td>{html.escape(cell)}</td>" for cell in row) + "</tr>"
            for row in rows(results, baseline, full)
        )
        parts.append(
            f"<h3>Against {html.escape(baseline)}</h3><table class='scorecard'><tr>{head}</tr>{body}</table>"
            f"<p>{html.escape(caption(results, baseline))}</p>"
        )
    return "".join(parts)
