// A study (issue 12; docs/studies.md): participants by status, time to complete, episodes and successes per
// participant, each participant's learning curve (running success rate over their episodes), and one-click export
// of the study's demonstrations (JSON Lines, .npz). Panel ids are shown as a SHA-256 prefix unless revealed.
// Without ?slug= the page lists the studies. Every number is the server's (GET /api/studies/{slug}/participants).
import { api, ApiError, badge, card, el, fmt, message, onToken, page, param, table, token, when } from "./common.js";

const main = page("Studies", "Recruited participants: consent, progress on the server's count, completion.");
const slug = param("slug");
const note = el("div", { id: "study-note" });
const head = el("div", { id: "study-head" });
const figStatus = el("div", { id: "fig-study-status", class: "graph" });
const figTimes = el("div", { id: "fig-study-times", class: "graph" });
const figCurves = el("div", { id: "fig-study-curves", class: "graph tall" });
const rows = el("div", { id: "study-participants", class: "scroll" });
const reveal = el("input", { type: "checkbox", id: "study-reveal", onchange: () => load() });
const STATUSES = ["consented", "playing", "completed", "screened_out", "withdrawn"];
const COLOURS = { consented: "#f0a23a", playing: "#3d6bd8", completed: "#3bb273", screened_out: "#e0483e",
  withdrawn: "#8a93a6" };
const PLOT = { responsive: true, displaylogo: false };

async function downloadFile(path, name) {
  const res = await fetch(path, { headers: token() ? { Authorization: `Bearer ${token()}` } : {} });
  if (!res.ok) {
    let e = { code: "error", message: res.statusText };
    try { e = (await res.json()).error; } catch { /* not JSON */ }
    throw new ApiError(res.status, e.code, e.message);
  }
  const url = URL.createObjectURL(await res.blob());
  const a = el("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function exportButton(ext) {
  return el("button", { type: "button", id: `study-export-${ext}`, onclick: async () => {
    try {
      await downloadFile(`/api/demonstrations/export.${ext}?study=${encodeURIComponent(slug)}`, `${slug}.${ext}`);
      message(note, `Exported ${slug}.${ext}.`, "ok");
    } catch (err) {
      message(note, err.message);
    }
  } }, ext === "jsonl" ? "Export JSON Lines" : "Export .npz");
}

function ruleText(rule) {
  const parts = [];
  if (rule.min_successes) parts.push(`${rule.min_successes} successful episodes`);
  if (rule.min_play_minutes) parts.push(`${fmt(rule.min_play_minutes, 1)} min of play`);
  return parts.join(rule.combine === "all" ? " and " : " or ");
}

function drawHead(s) {
  const toggle = el("button", { type: "button", class: "small", id: "study-toggle", onclick: async () => {
    try {
      await api(`/api/studies/${encodeURIComponent(slug)}`, { method: "PATCH", body: { open: !s.open } });
      load();
    } catch (err) { message(note, err.message); }
  } }, s.open ? "Close the study" : "Open the study");
  const stats = el("div", { class: "stats" }, STATUSES.map((st) => el("div", { class: "stat" },
    el("div", { class: "value", id: `count-${st}` }, fmt(s.participants[st])), el("div", { class: "label" }, st.replace("_", " ")))));
  head.replaceChildren(card(s.name,
    el("p", {}, badge(s.open ? "open" : "closed"), " ", s.participant_cap ? `cap ${fmt(s.participant_cap)}` : "no cap",
      ` · completes after ${ruleText(s.rule)} · consent version ${s.consent.version}`),
    el("p", { class: "study-link" }, `${location.origin}${s.link}`),
    el("div", { class: "actions" }, exportButton("jsonl"), exportButton("npz"), toggle,
      el("label", { for: "study-reveal" }, reveal, " show panel ids (hashed by default)"))), stats);
}

function running(outcomes) {
  let wins = 0;
  return outcomes.map((o, i) => { wins += o; return wins / (i + 1); });
}

function drawFigures(t) {
  window.Plotly.react(figStatus, [{ type: "bar", x: STATUSES, y: STATUSES.map((s) => t.counts[s]),
    marker: { color: STATUSES.map((s) => COLOURS[s]) } }],
  { title: { text: "Participants by status" }, margin: { l: 50, r: 20, t: 50, b: 50 }, yaxis: { rangemode: "tozero" } }, PLOT);
  const done = t.items.filter((p) => p.seconds_to_complete !== null).map((p) => p.seconds_to_complete / 60);
  window.Plotly.react(figTimes, [{ type: "histogram", x: done, marker: { color: COLOURS.completed } }],
    { title: { text: `Time to complete (min), ${done.length} completed` }, margin: { l: 50, r: 20, t: 50, b: 50 },
      xaxis: { title: { text: "minutes from consent to completion" } }, yaxis: { title: { text: "participants" } } }, PLOT);
  const curves = t.items.filter((p) => p.outcomes.length).map((p) => ({
    type: "scatter", mode: "lines+markers", name: p.panel, x: p.outcomes.map((_, i) => i + 1), y: running(p.outcomes),
    line: { color: COLOURS[p.status] || undefined, width: 1.5 }, marker: { size: 4 } }));
  window.Plotly.react(figCurves, curves, { title: { text: "Learning curves: success rate over each participant's episodes" },
    margin: { l: 60, r: 20, t: 50, b: 50 }, xaxis: { title: { text: "episode" } },
    yaxis: { title: { text: "success rate so far" }, range: [0, 1.05] } }, PLOT);
}

const duration = (s) => (s < 90 ? `${fmt(s, 1)} s` : `${fmt(s / 60, 1)} min`);

function drawTable(t) {
  const body = t.items.map((p) => [p.panel, badge(p.status), `v${p.consent_version}`, when(p.consented_at),
    p.seconds_to_complete === null ? "-" : duration(p.seconds_to_complete), fmt(p.games),
    fmt(p.episodes), fmt(p.successes), p.episodes ? `${fmt((100 * p.successes) / p.episodes, 0)} %` : "-",
    duration(p.play_seconds), p.screen_out_reason || (p.idle_strikes ? `${p.idle_strikes} idle` : "")]);
  rows.replaceChildren(t.items.length
    ? table(["panel id", "status", "consent", "consented", "to complete", "games", "episodes", "successes",
      "success", "play", "notes"], body)
    : el("p", { class: "empty" }, "No participant yet: share the study link."));
}

async function load() {
  if (!slug) return list();
  try {
    const s = await api(`/api/studies/${encodeURIComponent(slug)}`);
    const t = await api(`/api/studies/${encodeURIComponent(slug)}/participants${reveal.checked ? "?reveal=true" : ""}`);
    s.participants = t.counts;
    message(note, "");
    drawHead(s);
    drawFigures(t);
    drawTable(t);
  } catch (err) {
    message(note, err.message, err.status === 404 ? "info" : "error");
  }
}

async function list() {
  try {
    const doc = await api("/api/studies");
    const body = doc.items.map((s) => [el("a", { href: `study.html?slug=${encodeURIComponent(s.slug)}` }, s.name),
      s.slug, badge(s.open ? "open" : "closed"), ...STATUSES.map((st) => fmt(s.participants[st])), when(s.created_at)]);
    head.replaceChildren(card("Studies", doc.items.length
      ? table(["name", "slug", "state", ...STATUSES.map((st) => st.replace("_", " ")), "created"], body)
      : el("p", { class: "empty" }, "No study yet: POST /api/studies (docs/studies.md).")));
  } catch (err) {
    message(note, err.message);
  }
}

if (slug) {
  main.append(note, head, el("div", { class: "grid" }, card(null, figStatus), card(null, figTimes)),
    card(null, figCurves), card("Participants", rows));
} else {
  main.append(note, head);
}
onToken(load);
load();
