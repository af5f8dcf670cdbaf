// Analyses: the list, and the form that submits one (a demonstration filter and the radii) as a job.
// The radii's and the beacon seed's defaults and bounds come from /openapi.json (settings.js).
import { api, badge, card, el, field, fmt, follow, message, onToken, page, progressBar, table, when } from "./common.js";
import { AGENT_GROUP, analysisForm, openapi } from "./settings.js";
import { settingGroup } from "./setting_group.js";

const main = page("Analyses", "Visit counts and the linear model L fitted to a set of demonstrations.");

const name = el("input", { id: "a-name", name: "name", maxlength: "128", placeholder: "optional" });
const player = el("input", { id: "a-player", name: "player", maxlength: "64", placeholder: "any player" });
const source = el("select", { id: "a-source", name: "source" }, el("option", { value: "" }, "any"),
  el("option", { value: "human" }, "human"), el("option", { value: "bot" }, "bot"));
const success = el("select", { id: "a-success" }, el("option", { value: "true" }, "successful only"),
  el("option", { value: "" }, "all (only successful ones count)"));
const minLength = el("input", { id: "a-min-length", type: "number", placeholder: "any" });
const radii = el("input", { id: "a-radii", pattern: "[0-9., ]+" });
const radiiHint = el("span", {});
const beaconSeed = el("input", { id: "a-beacon-seed", type: "number" });
const submit = el("button", { type: "submit", id: "a-submit", disabled: true }, "Submit analysis");
const agent = settingGroup("a", "Agent space and L");
const status = el("div", { id: "a-status" });
const form = el("form", { id: "analysis-form", onsubmit: (ev) => { ev.preventDefault(); send(); } },
  el("div", { class: "form-grid" }, field("Name", name), field("Player", player, "exact name"),
    field("Source", source), field("Episodes", success), field("Min. length (ticks)", minLength),
    field("Radii", radii, radiiHint), field("Beacon seed", beaconSeed)),
  agent.root,
  el("div", { class: "actions" }, submit), status);
const listBody = el("div", { id: "analysis-list" });
main.append(card("New analysis", form), card("Analyses", listBody));

async function send() {
  const values = radii.value.split(/[ ,]+/).filter(Boolean).map(Number);
  if (!values.length || values.some((r) => Number.isNaN(r))) {
    message(status, "Radii: numbers separated by commas, e.g. 0, 2, 5");
    return;
  }
  const filter = { success: success.value === "true" ? true : null };
  if (player.value.trim()) filter.player = player.value.trim();
  if (source.value) filter.source = source.value;
  if (minLength.value) filter.min_length = Number(minLength.value);
  const body = { name: name.value.trim(), filter, radii: values, ...agent.values() };
  if (beaconSeed.value !== "") body.beacon_seed = Number(beaconSeed.value);
  submit.disabled = true;
  try {
    const job = await api("/api/analyses", { method: "POST", body });
    const bar = progressBar();
    const result = el("div", { class: "result" });
    status.replaceChildren(bar.root, result);
    const end = await follow(job.id, (j) => bar.set(j));
    if (end.status === "succeeded") {
      result.replaceChildren(el("p", { class: "msg ok" }, "Done: ",
        el("a", { href: end.links.dashboard.replace("/dashboard/", ""), id: "a-result-link" }, "open the analysis")));
    }
    loadList();
  } catch (err) {
    message(status, err.message);
  } finally {
    submit.disabled = false;
  }
}

async function loadList() {
  try {
    const doc = await api("/api/analyses?limit=100");
    if (!doc.items.length) {
      listBody.replaceChildren(el("p", { class: "empty" }, "No analyses yet."));
      return;
    }
    const rows = doc.items.map((a) => {
      const r2 = a.summary ? Object.entries(a.summary).map(([r, s]) => `r=${r}: ${s.r2.toExponential(1)}`).join(", ") : "-";
      return [el("a", { href: `analysis.html?id=${encodeURIComponent(a.id)}` }, a.name || a.id),
        fmt(a.demonstrations), (a.params.radii || []).join(", "), r2,
        a.job ? badge(a.job.status) : "-", when(a.created_at)];
    });
    listBody.replaceChildren(table(["name", "demonstrations", "radii", "R^2", "status", "created"], rows));
  } catch (err) {
    message(listBody, err.message);
  }
}

/** Defaults and bounds from the API's schema; the form is sent only once they are in. */
async function loadSettings() {
  try {
    const doc = await openapi();
    const form = analysisForm(doc);
    agent.load(doc, "/api/analyses", AGENT_GROUP);
    // value attributes: shown unless the researcher has already typed into the input
    radii.setAttribute("value", form.radii);
    radiiHint.textContent = form.radiiHint;
    for (const [input, attrs] of [[beaconSeed, form.beacon_seed], [minLength, form.min_length]]) {
      for (const [attr, value] of Object.entries(attrs)) input.setAttribute(attr, value);
    }
    submit.disabled = false;
  } catch (err) {
    message(status, `The form's settings could not be read: ${err.message}`);
  }
}

loadSettings();
loadList();
onToken(loadList);
