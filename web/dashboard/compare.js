// Compare: two or more runs' learning curves overlaid, for the conditions picked.
import { api, badge, card, el, figureCard, message, onToken, page, qs, table, when } from "./common.js";
import { baselines, HEADERS, scorecardRows } from "./scorecard.js";

const main = page("Compare runs", "Overlay the learning curves of two or more runs: one dash pattern per run.");
const runList = el("div", { class: "scroll", id: "compare-runs" });
const condList = el("div", { class: "checks", id: "compare-conditions" });
const log = el("input", { type: "checkbox", id: "compare-log", checked: true });
const what = el("select", { id: "compare-what" }, el("option", { value: "return" }, "returns"),
  el("option", { value: "steps" }, "steps per episode"));
const fig = figureCard("Runs overlaid", "compare", { controls: [el("label", {}, log, " log scale"), what], tall: true });
const hint = el("div", { id: "compare-hint" });
const scores = el("div", { id: "compare-scorecard" });
main.append(el("div", { class: "grid" }, card("Runs", runList), card("Conditions", condList, hint)), fig.root,
  card("Scorecards", scores));
log.addEventListener("change", () => draw());
what.addEventListener("change", () => draw());

const wanted = new URLSearchParams(location.search).getAll("run");
const summaries = new Map();
const runsPicked = () => [...runList.querySelectorAll("input:checked")].map((i) => i.value);
const condsPicked = () => [...condList.querySelectorAll("input:checked")].map((i) => i.value);

async function conditions() {
  const picked = runsPicked();
  await Promise.all(picked.filter((r) => !summaries.has(r)).map(async (r) => {
    try { summaries.set(r, await api(`/api/dashboard/runs/${encodeURIComponent(r)}/summary`)); } catch { /* skipped */ }
  }));
  const names = [...new Set(picked.flatMap((r) => (summaries.get(r)?.conditions || []).map((c) => c.name)))];
  const keep = new Set(condsPicked());
  const first = !condList.children.length;
  condList.replaceChildren(...names.map((n) => el("label", {}, el("input", { type: "checkbox", value: n,
    checked: keep.has(n) || (first || !keep.size) && (n === "none" || n === names.find((x) => x !== "none")),
    onchange: () => draw() }), n)));
  draw();
}

function drawScores() {
  const rows = runsPicked().flatMap((r) => {
    const s = summaries.get(r);
    const base = baselines(s?.scorecard)[0];
    if (!base) return [];
    return scorecardRows(s.scorecard, base, condsPicked()).map((row) => [s.name || r, base, ...row]);
  });
  if (!rows.length) return message(scores, "No picked run has a scorecard for the picked conditions.", "info");
  scores.replaceChildren(table(["run", "against", ...HEADERS], rows), el("p", { class: "muted" },
    "Each run against its own baseline (its results document's scorecard; the run page explains each column)."));
}

function draw() {
  drawScores();
  const runs = runsPicked();
  if (runs.length < 2) {
    message(hint, "Pick two or more runs.", "info");
    return fig.clear("Pick two or more runs with results.");
  }
  message(hint, "");
  return fig.draw(`/api/figures/compare${qs({ run: runs, condition: condsPicked(), log: String(log.checked),
    what: what.value })}`);
}

async function load() {
  try {
    const doc = await api("/api/runs?limit=100");
    const items = doc.items.filter((r) => r.has_results);
    if (!items.length) {
      runList.replaceChildren(el("p", { class: "empty" }, "No run has results yet."));
      return;
    }
    runList.replaceChildren(...items.map((r) => el("label", { class: "run-pick" },
      el("input", { type: "checkbox", value: r.id, checked: wanted.includes(r.id), onchange: conditions }),
      " ", el("span", {}, r.name || r.id), " ", badge(r.job ? r.job.status : "-"),
      el("span", { class: "muted" }, ` ${r.params.config?.maze || ""} · ${when(r.created_at)}`))));
    conditions();
  } catch (err) {
    message(runList, err.message);
  }
}

load();
onToken(load);
