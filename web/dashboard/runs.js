// Runs: the list, and the form that submits a learning run (maze, conditions, analysis, settings) as a job.
// The settings' defaults, bounds and the condition kinds come from /openapi.json (settings.js).
import { api, badge, card, el, field, fmt, follow, message, onToken, page, progressBar, table, when } from "./common.js";
import { AGENT_GROUP, openapi, RUN_NUMBERS, runForm } from "./settings.js";
import { settingGroup } from "./setting_group.js";

const main = page("Runs", "Q-learning in a maze under several transfer conditions, N runs each.");

const name = el("input", { id: "r-name", maxlength: "128", placeholder: "optional" });
const mazeSource = el("select", { id: "r-maze-source" }, el("option", { value: "shipped" }, "a shipped maze"),
  el("option", { value: "upload" }, "an uploaded ASCII layout"));
const maze = el("select", { id: "r-maze" });
const layout = el("textarea", { id: "r-layout", rows: "8", placeholder: "S....G  (. free, C cliff, W wall, S start, G goal, 1-5 beacons)" });
const file = el("input", { id: "r-layout-file", type: "file", accept: ".txt,text/plain" });
const preview = el("pre", { class: "layout", id: "r-maze-preview" });
const uploadBox = el("div", { class: "wide", hidden: true }, field("Layout", layout), field("or a file", file));
const analysis = el("select", { id: "r-analysis" }, el("option", { value: "" }, "scripted demonstrator (no analysis)"));
const conditionBox = el("div", { class: "checks", id: "r-conditions" });
const numbers = Object.fromEntries(RUN_NUMBERS.map((key) => [key, el("input", { id: `r-${key}`, type: "number" })]));
const { runs, episodes, alpha, gamma, epsilon, scale, seed, beacon_draws: beaconDraws } = numbers;
let defaultMaze = "";
const submit = el("button", { type: "submit", id: "r-submit", disabled: true }, "Submit run");
const agent = settingGroup("r", "Agent space and L");
const status = el("div", { id: "r-status" });
const form = el("form", { id: "run-form", onsubmit: (ev) => { ev.preventDefault(); send(); } },
  el("div", { class: "form-grid" }, field("Name", name), field("Maze from", mazeSource), field("Shipped maze", maze),
    field("Demonstrations", analysis, "init/shaping/flat use its L"), uploadBox),
  el("fieldset", {}, el("legend", {}, "Conditions"), conditionBox),
  el("div", { class: "form-grid" }, field("Runs per condition", runs), field("Episodes", episodes),
    field("alpha", alpha), field("gamma", gamma), field("epsilon", epsilon), field("V scale", scale),
    field("Seed", seed), field("Beacon draws", beaconDraws, "K placements of the beacons: K times the work")),
  agent.root,
  el("div", { class: "actions" }, submit), status);
const listBody = el("div", { id: "run-list" });
main.append(el("div", { class: "grid" }, card("New run", form), card("Maze", preview)), card("Runs", listBody));

let mazes = [];
mazeSource.addEventListener("change", () => {
  uploadBox.hidden = mazeSource.value !== "upload";
  maze.disabled = mazeSource.value === "upload";
  showPreview();
});
maze.addEventListener("change", showPreview);
layout.addEventListener("input", showPreview);
file.addEventListener("change", async () => {
  if (file.files.length) {
    layout.value = await file.files[0].text();
    showPreview();
  }
});

function showPreview() {
  if (mazeSource.value === "upload") {
    preview.textContent = layout.value || "(paste or choose a layout)";
  } else {
    const m = mazes.find((x) => x.name === maze.value);
    preview.textContent = m ? `${m.name}: ${m.rows} x ${m.cols}, optimal return ${m.optimal_return}\n\n${m.layout}` : "";
  }
}

async function send() {
  const conditions = [...conditionBox.querySelectorAll("input:checked")].map((i) => i.value);
  if (!conditions.length) {
    message(status, "Pick at least one condition.");
    return;
  }
  const body = { name: name.value.trim(), conditions, runs: Number(runs.value), episodes: Number(episodes.value),
    alpha: Number(alpha.value), gamma: Number(gamma.value), epsilon: Number(epsilon.value),
    scale: Number(scale.value), seed: Number(seed.value), beacon_draws: Number(beaconDraws.value),
    ...agent.values() };
  if (mazeSource.value === "upload") body.layout = layout.value;
  else body.maze = maze.value;
  if (analysis.value) body.analysis_id = analysis.value;
  submit.disabled = true;
  try {
    const job = await api("/api/runs", { method: "POST", body });
    const bar = progressBar();
    const result = el("div", { class: "result" });
    status.replaceChildren(bar.root, result,
      el("p", { class: "muted" }, "Watch it live: ", el("a", { href: job.links.dashboard.replace("/dashboard/", "") }, "the run page")));
    const end = await follow(job.id, (j) => bar.set(j));
    if (end.status === "succeeded") {
      result.replaceChildren(el("p", { class: "msg ok" }, "Done: ",
        el("a", { href: end.links.dashboard.replace("/dashboard/", ""), id: "r-result-link" }, "open the run")));
    }
    loadList();
  } catch (err) {
    message(status, err.message);
  } finally {
    submit.disabled = false;
  }
}

async function loadChoices() {
  try {
    mazes = (await api("/api/dashboard/mazes")).items;
    const keep = maze.value || defaultMaze;
    maze.replaceChildren(...mazes.map((m) => el("option", { value: m.name, selected: m.name === keep },
      `${m.name} (${m.rows}x${m.cols})`)));
    showPreview();
    const a = await api("/api/analyses?limit=100");
    const keepA = analysis.value;
    analysis.replaceChildren(el("option", { value: "" }, "scripted demonstrator (no analysis)"),
      ...a.items.filter((x) => x.job && x.job.status === "succeeded").map((x) =>
        el("option", { value: x.id, selected: x.id === keepA }, `${x.name || x.id} (${x.demonstrations} demos)`)));
  } catch { /* the banner says why */ }
}

async function loadList() {
  try {
    const doc = await api("/api/runs?limit=100");
    if (!doc.items.length) {
      listBody.replaceChildren(el("p", { class: "empty" }, "No runs yet."));
      return;
    }
    const rows = doc.items.map((r) => {
      const c = r.params.config || {};
      const l = c.learning || {};
      return [el("a", { href: `run.html?id=${encodeURIComponent(r.id)}` }, r.name || r.id), c.maze || "-",
        (c.conditions || []).join(", "), `${fmt(l.runs)} x ${fmt(l.episodes)}`,
        r.job ? badge(r.job.status) : "-", when(r.created_at)];
    });
    listBody.replaceChildren(table(["name", "maze", "conditions", "runs x episodes", "status", "created"], rows));
  } catch (err) {
    message(listBody, err.message);
  }
}

/** Defaults, bounds and condition kinds from the API's schema; the form is sent only once they are in. */
async function loadSettings() {
  try {
    const doc = await openapi();
    const form = runForm(doc);
    agent.load(doc, "/api/runs", AGENT_GROUP);
    defaultMaze = form.maze;
    // the value attribute: shown unless the researcher has already typed into the input
    for (const key of RUN_NUMBERS) {
      for (const [attr, value] of Object.entries(form[key])) numbers[key].setAttribute(attr, value);
    }
    conditionBox.replaceChildren(...form.conditions.map((c) => el("label", { title: c.description },
      el("input", { type: "checkbox", name: "condition", value: c.value, checked: c.checked }), el("span", { class: "kind" }, c.value),
      el("span", { class: "muted" }, c.description))));
    submit.disabled = false;
  } catch (err) {
    message(status, `The form's settings could not be read: ${err.message}`);
  }
}

function load() {
  loadChoices();
  loadList();
}

loadSettings().then(loadChoices);
loadList();
onToken(load);
