// One analysis: its filter and demonstrations, L's coefficients and R^2 per radius, the counts for a radius, and
// the value V that L predicts over a chosen maze.
import { api, badge, card, el, field, figureCard, fmt, follow, message, onToken, page, param, progressBar, table,
  when } from "./common.js";
import { labelsRows, showWithdrawn } from "./curation.js";

const id = param("id") || "";
const main = page("Analysis", "Counts, L and the value it transfers to a maze.");
const head = el("div", { id: "analysis-head" });
const coefBody = el("div", { id: "coefficients" });
const radius = el("select", { id: "radius" });
const maze = el("select", { id: "maze" });
const scale = el("input", { id: "scale", type: "number", step: "any", value: "1", style: "width:6rem" });
const fit = figureCard("L per radius", "model-fit");
const counts = figureCard("Visit counts (Fig. 5)", "analysis-counts", { controls: [field("radius", radius)], tall: true });
const values = figureCard("V over a maze", "analysis-values",
  { controls: [field("maze", maze), field("scale", scale)], tall: true });
main.append(card(null, head), el("div", { class: "grid" }, card("L: coefficients and fit", coefBody), fit.root),
  el("div", { class: "grid" }, counts.root, values.root));
radius.addEventListener("change", () => drawRadius());
maze.addEventListener("change", () => drawValues());
scale.addEventListener("change", () => drawValues());

const enc = encodeURIComponent(id);

function drawRadius() {
  counts.draw(`/api/figures/analysis/${enc}/counts?radius=${radius.value}`);
  drawValues();
}

function drawValues() {
  if (!maze.value) return;
  values.draw(`/api/figures/analysis/${enc}/values?radius=${radius.value}&maze=${encodeURIComponent(maze.value)}` +
    `&scale=${encodeURIComponent(scale.value || 1)}`);
}

async function load() {
  if (!id) {
    message(head, "No analysis id in the address (analysis.html?id=...).");
    return;
  }
  let a;
  try {
    a = await api(`/api/analyses/${enc}`);
  } catch (err) {
    message(head, err.message);
    return;
  }
  const f = a.params.filter || {};
  const filterText = [f.player ? `player ${f.player}` : "any player", f.source || "any source",
    f.success ? "successful" : "all episodes"].join(", ");
  const bar = progressBar();
  showWithdrawn(main, "analysis", a);
  head.replaceChildren(el("h2", { id: "analysis-name" }, a.name || a.id),
    table([], [["filter", filterText], ["demonstrations", fmt(a.params.episode_ids.length)],
      ["radii", a.params.radii.join(", ")], ["beacon seed", String(a.params.beacon_seed)],
      ...Object.entries(a.params.agent || {}).map(([k, v]) => [k.replaceAll("_", " "),
        Array.isArray(v) ? (v.join(", ") || "-") : String(v)]),
      ...labelsRows(a.params),
      ["created", when(a.created_at)], ["status", a.job ? badge(a.job.status) : "-"]], "kv"),
    a.job && a.job.status !== "succeeded" ? bar.root : "");
  if (a.job && !["succeeded", "failed", "cancelled"].includes(a.job.status)) {
    bar.set(a.job);
    await follow(a.job.id, (j) => bar.set(j));
    return load();
  }
  if (!a.result) {
    message(coefBody, "The analysis has no results.", "info");
    return;
  }
  const keys = Object.keys(a.result.radii).sort((x, y) => Number(x) - Number(y));
  const cv = (r) => (r.cv_r2 === undefined || r.cv_r2 === null ? "-" : r.cv_r2.toExponential(3));
  coefBody.replaceChildren(table(["r", "demos", "b0", "b1", "b2", "b3", "b4", "b5", "R^2", "CV R^2"], keys.map((k) => {
    const r = a.result.radii[k];
    return [k, fmt(r.demos), ...r.coefficients.map((b) => b.toPrecision(4)), r.r2.toExponential(3), cv(r)];
  })), el("p", { class: "muted" }, "n ~ b0 + sum_j b_j d_j, d_j = 1/((dist_j / unit)^2 + 0.1) to beacon j (eq. 10-11);" +
    " CV R^2: on held-out states (k-fold)."));
  const keep = radius.value;
  radius.replaceChildren(...keys.map((k) => el("option", { value: k, selected: k === keep || (!keep && k === "2") }, k)));
  if (!maze.options.length) {
    try {
      const m = await api("/api/dashboard/mazes");
      maze.replaceChildren(...m.items.map((x) => el("option", { value: x.name }, `${x.name} (${x.rows}x${x.cols})`)));
    } catch { /* shown by the banner */ }
  }
  fit.draw(`/api/figures/analysis/${enc}/fit`);
  drawRadius();
}

load();
onToken(load);
