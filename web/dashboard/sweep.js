// A sweep: its cells' settings against their scorecard metrics, as parallel coordinates (Plotly parcoords) and a
// sortable table with the intervals, each cell linked to its run. Without ?id= the page lists the sweeps.
// The numbers are each cell's scorecard summary (GET /api/sweeps/{id}); nothing is computed here but the order.
import { api, badge, card, el, fmt, follow, message, onToken, page, param, progressBar, table, when } from "./common.js";
import { showWithdrawn } from "./curation.js";

const main = page("Sweep", "One study per cell of a grid over settings: how the transfer changes with them.");
const id = param("id");
const status = el("div", { id: "sweep-status" });
const bar = progressBar();
const pick = el("select", { id: "sweep-condition", "aria-label": "Condition" });
const plot = el("div", { id: "fig-sweep", class: "graph tall" });
const cells = el("div", { id: "sweep-cells", class: "scroll" });
const list = el("div", { id: "sweep-list" });
let doc = null;
let sortBy = { column: -1, down: true };

// the metrics of the selected condition, from a cell's summary row (null when the cell is not done)
const METRICS = [
  ["AUC gain", (c) => c.auc_gain],
  ["ratio", (c) => c.transfer_ratio],
  ["IQM", (c) => c.iqm?.value],
  ["P(improve)", (c) => c.probability_of_improvement?.value],
  ["jumpstart", (c) => c.jumpstart],
];
const missing = (x) => x === null || x === undefined;
const two = (x) => (missing(x) ? "-" : Number(x).toFixed(2));
const signedPct = (x) => (missing(x) ? "-" : `${x > 0 ? "+" : ""}${(100 * x).toFixed(1)}%`);
const shown = (v) => (missing(v) ? "-" : Array.isArray(v) ? v.join("+") : String(v));

function factors() {
  return Object.keys(doc.params.grid || Object.assign({}, ...(doc.params.cells || [])));
}

function row(cell) {
  return cell.summary?.conditions.find((c) => c.name === pick.value) || null;
}

function drawPlot() {
  const done = doc.cells.filter((c) => row(c));
  if (!done.length) {
    plot.replaceChildren(el("p", { class: "empty" }, "No cell has finished yet."));
    return;
  }
  const dims = factors().map((name) => {
    const values = done.map((c) => c.settings[name]);
    if (values.every((v) => typeof v === "number")) return { label: name, values };
    const labels = [...new Set(values.map(shown))];
    return { label: name, values: values.map((v) => labels.indexOf(shown(v))), tickvals: labels.map((_, i) => i),
      ticktext: labels };
  });
  for (const [label, get] of METRICS) {
    const values = done.map((c) => get(row(c)));
    if (!values.some((v) => !missing(v))) continue;
    const dim = { label, values: values.map((v) => (missing(v) ? NaN : v)) };
    if (label === "P(improve)") dim.range = [0, 1];
    dims.push(dim);
  }
  const colour = done.map((c) => row(c).iqm?.value ?? 0);
  plot.replaceChildren();
  window.Plotly.react(plot, [{ type: "parcoords", dimensions: dims,
    line: { color: colour, colorscale: "Viridis", showscale: true, colorbar: { title: { text: "IQM" } } } }],
  { margin: { l: 60, r: 60, t: 40, b: 30 } },
  { responsive: true, displaylogo: false });
}

function baseline() {
  return doc.cells.find((c) => c.summary)?.summary.baseline || "-";
}

function drawTable() {
  const names = factors();
  const headers = [...names, "status", "AUC gain", "ratio", "IQM [95 % CI]", "P(improve) [CI]", "jumpstart",
    "oracle share", "Holm +/-", "run"];
  const sortKey = (cell, column) => {
    if (column < names.length) return cell.settings[names[column]];
    const r = row(cell);
    if (column === names.length) return cell.status;
    const metric = [null, (c) => c.auc_gain, (c) => c.transfer_ratio, (c) => c.iqm?.value,
      (c) => c.probability_of_improvement?.value, (c) => c.jumpstart, (c) => c.oracle_share_auc,
      (c) => c.holm_better][column - names.length];
    return r && metric ? metric(r) : null;
  };
  const ordered = [...doc.cells];
  if (sortBy.column >= 0) {
    ordered.sort((a, b) => {
      const x = sortKey(a, sortBy.column);
      const y = sortKey(b, sortBy.column);
      if (missing(x) || missing(y)) return missing(x) - missing(y);
      const d = typeof x === "number" && typeof y === "number" ? x - y : shown(x).localeCompare(shown(y));
      return sortBy.down ? -d : d;
    });
  }
  const rows = ordered.map((cell) => {
    const r = row(cell);
    const q = r?.iqm;
    const p = r?.probability_of_improvement;
    const link = cell.links.dashboard ? el("a", { href: `run.html?id=${encodeURIComponent(cell.run_id)}` }, "run")
      : "-";
    return [...names.map((n) => shown(cell.settings[n])), badge(cell.status),
      r ? fmt(r.auc_gain) : "-", r ? signedPct(r.transfer_ratio) : "-",
      q ? `${fmt(q.value)} [${fmt(q.ci_low)}, ${fmt(q.ci_high)}]` : "-",
      p ? `${two(p.value)} [${two(p.ci_low)}, ${two(p.ci_high)}]` : "-",
      r ? fmt(r.jumpstart) : "-", r ? two(r.oracle_share_auc) : "-",
      r && !missing(r.holm_better) ? `${r.holm_better}/${r.holm_worse}` : "-", link];
  });
  const t = table(headers, rows, "sortable");
  t.querySelectorAll("th").forEach((th, column) => {
    if (column === headers.length - 1) return;
    th.style.cursor = "pointer";
    th.title = "sort";
    if (column === sortBy.column) th.textContent += sortBy.down ? " ▼" : " ▲";
    th.addEventListener("click", () => {
      sortBy = { column, down: sortBy.column === column ? !sortBy.down : true };
      drawTable();
    });
  });
  cells.replaceChildren(t, el("p", { class: "muted" }, `${pick.value} in each cell against the cell's baseline ` +
    `(${baseline()}): AUC gain = difference of the runs' mean summed return; ratio = AUC gain / |AUC_base|; ` +
    "IQM of the runs' summed returns and P(a run beats a baseline run) with 95 % bootstrap intervals; Holm +/-: " +
    "episodes significantly better / worse. Click a header to sort."));
}

function draw() {
  drawPlot();
  drawTable();
}

async function loadSweep() {
  doc = await api(`/api/sweeps/${encodeURIComponent(id)}`);
  showWithdrawn(main, "sweep", doc);
  const names = [...new Set(doc.cells.flatMap((c) => (c.summary?.conditions || []).map((r) => r.name)))];
  const keep = pick.value;
  const base = baseline();
  pick.replaceChildren(...names.map((n) => el("option", { value: n }, n)));
  pick.value = names.includes(keep) ? keep : names.find((n) => n !== base && n !== "none") || names[0] || "";
  status.replaceChildren(el("p", {}, `${doc.name}: ${doc.cells_done} of ${doc.cells_total} cells done · `,
    `created ${when(doc.created_at)}`));
  if (doc.job) bar.set(doc.job);
  draw();
}

async function load() {
  if (!id) {
    try {
      const all = await api("/api/sweeps?limit=100");
      if (!all.items.length) return list.replaceChildren(el("p", { class: "empty" }, "No sweep yet (POST /api/sweeps)."));
      return list.replaceChildren(table(["sweep", "cells", "status", "created"], all.items.map((s) => [
        el("a", { href: `sweep.html?id=${encodeURIComponent(s.id)}` }, s.name || s.id),
        `${s.cells_done} / ${s.cells_total}`, badge(s.job ? s.job.status : "-"), when(s.created_at)])));
    } catch (err) {
      return message(list, err.message);
    }
  }
  try {
    await loadSweep();
    if (doc.job && !["succeeded", "failed", "cancelled"].includes(doc.job.status)) {
      let seen = doc.cells_done;
      await follow(doc.job.id, async (job) => {
        bar.set(job);
        const now = await api(`/api/sweeps/${encodeURIComponent(id)}`);
        if (now.cells_done !== seen || job.status !== "running") {
          seen = now.cells_done;
          await loadSweep();
        }
      });
      await loadSweep();
    }
  } catch (err) {
    message(status, err.message);
  }
}

pick.addEventListener("change", draw);
if (id) {
  main.append(card("Progress", status, bar.root),
    card("Settings → scorecard", el("label", {}, "Condition ", pick, " against each cell's baseline; colour: IQM"),
      plot), card("Cells", cells));
} else {
  main.append(card("Sweeps", list));
}
load();
onToken(load);
