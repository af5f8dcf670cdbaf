// One run: learning curves per condition (live while the job runs), steps per episode, the greedy policy and the
// value heatmap of a chosen condition, the per-condition numbers and the run's full configuration.
import { api, badge, card, downloadApi, el, field, figureCard, finished, fmt, message, onToken, page, param,
  progressBar, table } from "./common.js";
import { showWithdrawn } from "./curation.js";
import { baselines, HEADERS, scorecardNote, scorecardRows } from "./scorecard.js";

const id = param("id") || "";
const enc = encodeURIComponent(id);
const main = page("Run", "Learning curves fill in as each condition finishes.");

const head = el("div", { id: "run-head" });
const bar = progressBar();
bar.root.id = "run-progress";
const resultsButton = el("button", { type: "button", class: "secondary", id: "results-json", disabled: true,
  onclick: () => downloadApi(`/api/runs/${enc}/results.json`, `results-${id.slice(0, 8)}.json`).catch((e) => message(actionsNote, e.message)) },
  "Download results.json");
const cancelButton = el("button", { type: "button", class: "danger", id: "cancel", hidden: true, onclick: cancel }, "Cancel job");
const actionsNote = el("div");
const summaryBody = el("div", { id: "summary" });
const pick = el("div", { class: "checks", id: "curve-conditions" });
const log = el("input", { type: "checkbox", id: "log", checked: true });
const curves = figureCard("Learning curves (Figs. 6/7)", "curves",
  { controls: [pick, el("label", {}, log, " log scale (cost = -return)")], tall: true });
const steps = figureCard("Steps per episode", "steps");
const policyCond = el("select", { id: "policy-condition" });
const valueCond = el("select", { id: "value-condition" });
const which = el("select", { id: "value-which" }, el("option", { value: "state_value" }, "max_a Q after learning"),
  el("option", { value: "initial_value" }, "transferred V (start)"));
const policy = figureCard("Greedy policy (Fig. 3)", "policy", { controls: [field("condition", policyCond)], tall: true });
const values = figureCard("Value heatmap", "values", { controls: [field("condition", valueCond), field("show", which)], tall: true });
const configBody = el("div", { id: "config" });
const scoreBase = el("select", { id: "scorecard-baseline" });
const scoreBody = el("div", { id: "scorecard" });
main.append(card(null, head, bar.root, el("div", { class: "actions" }, resultsButton, cancelButton,
  el("a", { href: `compare.html?run=${enc}` }, "compare with other runs")), actionsNote),
curves.root, el("div", { class: "grid" }, card("Conditions", summaryBody), steps.root),
card("Transfer scorecard", field("against", scoreBase), scoreBody),
el("div", { class: "grid" }, policy.root, values.root), card("Configuration", configBody));

let names = [];
let signature = "";
let job = null;
let scorecard = null;
const selected = () => [...pick.querySelectorAll("input:checked")].map((i) => i.value);
log.addEventListener("change", () => drawCurves());
policyCond.addEventListener("change", () => drawPolicy());
valueCond.addEventListener("change", () => drawValues());
which.addEventListener("change", () => drawValues());
scoreBase.addEventListener("change", () => showScorecard());

function drawCurves() {
  const q = new URLSearchParams({ log: String(log.checked) });
  for (const n of selected()) q.append("condition", n);
  if (!selected().length) return curves.clear("Pick a condition.");
  return curves.draw(`/api/figures/run/${enc}/curves?${q}`);
}

function drawSteps() {
  const q = new URLSearchParams({ what: "steps", log: "false" });
  for (const n of selected()) q.append("condition", n);
  return steps.draw(`/api/figures/run/${enc}/curves?${q}`);
}

const drawPolicy = () => policyCond.value && policy.draw(`/api/figures/run/${enc}/policy?condition=${encodeURIComponent(policyCond.value)}`);
const drawValues = () => valueCond.value && values.draw(`/api/figures/run/${enc}/values?condition=${encodeURIComponent(valueCond.value)}&which=${which.value}`);

function setOptions(select, list) {
  const keep = select.value;
  select.replaceChildren(...list.map((n) => el("option", { value: n, selected: n === keep }, n)));
  if (!list.includes(keep) && list.length) select.value = list[list.length - 1];
}

function flatten(obj, prefix = "") {
  return Object.entries(obj).flatMap(([k, v]) => (v && typeof v === "object" && !Array.isArray(v)
    ? flatten(v, `${prefix}${k}.`) : [[`${prefix}${k}`, Array.isArray(v) ? v.join(", ") : String(v)]]));
}

function showScorecard() {
  const list = baselines(scorecard);
  if (!list.length) {
    message(scoreBody, scorecard ? "The baselines have not finished yet." : "This run's results have no scorecard.", "info");
    return;
  }
  const keep = list.includes(scoreBase.value) ? scoreBase.value : list[0];
  scoreBase.replaceChildren(...list.map((n) => el("option", { value: n, selected: n === keep }, n)));
  scoreBase.value = keep;
  scoreBody.replaceChildren(table(HEADERS, scorecardRows(scorecard, keep)),
    el("p", { class: "muted" }, scorecardNote(scorecard, keep)));
}

function showSummary(s) {
  scorecard = s.scorecard || null;
  showScorecard();
  const rows = s.conditions.map((c) => [c.name, fmt(c.first), fmt(c.last), fmt(c.total_return),
    String(c.settle_episode), `${c.greedy_optimal}/${c.runs}`, c.kind === "none" ? "-" : `${c.better} / ${c.worse}`]);
  summaryBody.replaceChildren(table(["condition", "episode 1", "last", "summed return", "settles at",
    "greedy = optimal", "better / worse than none"], rows),
  el("p", { class: "muted" }, `Maze ${s.maze.name} (${s.maze.rows}x${s.maze.cols}), optimal return ` +
    `${s.maze.optimal_return}. Mean returns over the runs; better/worse: episodes with Welch p < 0.05.`));
  configBody.replaceChildren(el("div", { class: "grid" },
    el("div", {}, table(["setting", "value"], [...flatten(s.config).filter(([k]) => k !== "layout"),
      ["demonstrations used", `${fmt(s.demonstrations.successful)} successful of ${fmt(s.demonstrations.episodes)}`],
      ["agent steps", fmt(s.timing.agent_steps)], ["wall time", `${fmt(s.timing.wall_s, 2)} s`]], "kv")),
    el("div", {}, el("h3", {}, "Maze layout"), el("pre", { class: "layout" }, s.maze.layout.join("\n")),
      el("h3", {}, "Fits of L used"), table(["demos", "radius", "R^2"], s.analyses.map((a) =>
        [a.source || fmt(a.demos), a.radius === null ? "-" : String(a.radius), a.r2.toExponential(2)])))));
}

async function refresh(force = false) {
  let s;
  try {
    s = await api(`/api/dashboard/runs/${enc}/summary`);
  } catch (err) {
    message(summaryBody, err.message);
    return;
  }
  const sig = `${s.conditions.length}:${s.partial}`;
  if (!force && sig === signature) return;
  signature = sig;
  if (!s.has_results) {
    curves.clear("No condition has finished yet: the curves appear as each one ends.");
    return;
  }
  resultsButton.disabled = false;
  const fresh = s.conditions.map((c) => c.name).filter((n) => !names.includes(n));
  names = s.conditions.map((c) => c.name);
  const keep = new Set(selected());
  pick.replaceChildren(...names.map((n) => el("label", {}, el("input", { type: "checkbox", value: n,
    checked: keep.has(n) || fresh.includes(n), onchange: () => { drawCurves(); drawSteps(); } }), n)));
  setOptions(policyCond, names);
  setOptions(valueCond, names);
  showSummary(s);
  await Promise.all([drawCurves(), drawSteps(), drawPolicy(), drawValues()]);
  document.body.dataset.conditionsDrawn = String(names.length);
}

async function cancel() {
  if (!job) return;
  try {
    job = await api(`/api/jobs/${encodeURIComponent(job.id)}`, { method: "DELETE" });
    bar.set(job);
  } catch (err) {
    message(actionsNote, err.message);
  }
}

async function load() {
  if (!id) {
    message(head, "No run id in the address (run.html?id=...).");
    return;
  }
  let run;
  try {
    run = await api(`/api/runs/${enc}`);
  } catch (err) {
    message(head, err.message);
    return;
  }
  showWithdrawn(main, "run", run);
  head.replaceChildren(el("h2", { id: "run-name" }, run.name || run.id),
    el("p", { class: "muted" }, `run ${run.id}`, run.analysis_id ? " · demonstrations of " : " · scripted demonstrator",
      run.analysis_id ? el("a", { href: `analysis.html?id=${encodeURIComponent(run.analysis_id)}` }, "its analysis") : ""));
  job = run.job;
  if (job) bar.set(job);
  await refresh(true);
  while (job && !finished(job)) {
    cancelButton.hidden = false;
    await new Promise((r) => setTimeout(r, 1000));
    try {
      job = await api(`/api/jobs/${encodeURIComponent(job.id)}`);
      bar.set(job);
    } catch { /* try again */ }
    await refresh(finished(job));
  }
  cancelButton.hidden = true;
  if (job) document.body.dataset.job = job.status;
}

load();
onToken(() => { signature = ""; load(); });
