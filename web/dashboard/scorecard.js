// The transfer scorecard of a run as table rows (the run and compare pages). The numbers are the run's results
// document's `scorecard` (docs/formats.md), brought by the run summary; nothing is computed here.
import { fmt } from "./common.js";

export const HEADERS = ["condition", "jumpstart", "AUC", "ratio", "reaches at", "IQM [95 % CI]",
  "P(improve) [CI]", "oracle share", "Holm +/-"];

const missing = (x) => x === null || x === undefined;
const signed = (x) => (missing(x) ? "-" : `${x > 0 ? "+" : ""}${fmt(x)}`);
const percent = (x) => (missing(x) ? "-" : `${x > 0 ? "+" : ""}${(100 * x).toFixed(1)}%`);
const two = (x) => (missing(x) ? "-" : Number(x).toFixed(2));

/** The baselines a scorecard has tables for, the run's chosen one first. */
export function baselines(card) {
  const names = Object.keys(card?.against || {});
  return card && names.includes(card.baseline) ? [card.baseline, ...names.filter((n) => n !== card.baseline)] : names;
}

/** One row of HEADERS per condition (all, or those in `names`) against `baseline`. */
export function scorecardRows(card, baseline, names = null) {
  const own = new Map(card.conditions.map((c) => [c.name, c]));
  return card.against[baseline].conditions.filter((r) => !names || names.includes(r.name)).map((r) => {
    const c = own.get(r.name);
    const q = c.iqm;
    const p = r.probability_of_improvement;
    const holm = r.episodes.holm;
    return [r.name, signed(r.jumpstart), fmt(c.auc), percent(r.transfer_ratio),
      missing(r.time_to_threshold) ? "never" : String(r.time_to_threshold),
      `${fmt(q.value)} [${fmt(q.ci_low)}, ${fmt(q.ci_high)}]`, `${two(p.value)} [${two(p.ci_low)}, ${two(p.ci_high)}]`,
      two(r.oracle_share ? r.oracle_share.auc : null), `${holm.better}/${holm.worse}`];
  });
}

/** What the table against `baseline` shows, with its settings. */
export function scorecardNote(card, baseline) {
  const s = card.settings;
  const oracle = card.oracle ? `the share of ${card.oracle}'s AUC gain` : "no oracle condition in this run";
  return `Against ${baseline}: jumpstart = episode-1 mean minus ${baseline}'s; AUC = a run's summed return, mean ` +
    `over runs; ratio = (AUC - AUC_base) / |AUC_base|; reaches at = first episode whose mean return is >= ` +
    `${fmt(card.against[baseline].threshold)}${s.threshold === null ? ` (${baseline}'s final-episode mean)` : ""}; ` +
    `IQM of the runs' summed returns and P(a run beats a ${baseline} run) with 95 % bootstrap intervals ` +
    `(${fmt(s.resamples)} resamples); oracle share: ${oracle}; Holm +/-: episodes significantly better / worse ` +
    `(Welch, p < ${s.alpha} after Holm's correction).`;
}
