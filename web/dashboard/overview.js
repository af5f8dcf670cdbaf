// Overview: what has been recorded, how often players succeed over time, and the jobs in flight.
import { api, card, el, figureCard, fmt, message, onToken, page, progressBar, table, when } from "./common.js";

const main = page("Overview", "Recorded demonstrations and the researcher jobs running on this server.");
const stats = el("div", { class: "stats", id: "stats" });
const bins = el("select", { id: "bins", onchange: () => drawSuccess() },
  [12, 24, 48, 96].map((n) => el("option", { value: n, selected: n === 24 }, `${n} bins`)));
const source = el("select", { id: "success-source", onchange: () => drawSuccess() },
  el("option", { value: "" }, "all sources"), el("option", { value: "human" }, "human"),
  el("option", { value: "bot" }, "bot"));
const success = figureCard("Success rate over time", "success-over-time", { controls: [source, bins] });
const jobsBody = el("div", { id: "jobs" });
const recentBody = el("div", { id: "recent-jobs" });
main.append(stats, success.root,
  el("div", { class: "grid" }, card("Jobs in flight", jobsBody), card("Recent jobs", recentBody)));

const bars = new Map();

function stat(label, value, id) {
  return el("div", { class: "stat" }, el("div", { class: "value", id }, value), el("div", { class: "label" }, label));
}

async function drawStats() {
  try {
    const s = await api("/api/stats");
    const bySource = Object.entries(s.by_source || {}).map(([k, v]) => `${k}: ${fmt(v.episodes)}`).join(" · ");
    stats.replaceChildren(
      stat("players", fmt(s.players), "stat-players"), stat("games", fmt(s.games), "stat-games"),
      stat("episodes", fmt(s.episodes), "stat-episodes"),
      stat("successful episodes", fmt(s.successful_episodes), "stat-successful"),
      stat("success rate", s.success_rate === null ? "-" : `${fmt(100 * s.success_rate, 1)} %`, "stat-rate"),
      stat("by source", bySource || "-", "stat-sources"));
  } catch (err) {
    message(stats, err.message);
  }
}

function drawSuccess() {
  const q = new URLSearchParams({ bins: bins.value });
  if (source.value) q.set("source", source.value);
  return success.draw(`/api/figures/overview/success?${q}`);
}

function link(job) {
  const href = job.links.dashboard;
  const label = job.kind === "run" ? "run" : "analysis";
  return href ? el("a", { href: href.replace("/dashboard/", "") }, label) : label;
}

function jobRow(job) {
  let bar = bars.get(job.id);
  if (!bar) {
    bar = progressBar();
    bars.set(job.id, bar);
  }
  bar.set(job);
  return [link(job), el("code", {}, job.id.slice(0, 8)), when(job.created_at), bar.root];
}

async function drawJobs() {
  try {
    const [running, queued, recent] = await Promise.all([
      api("/api/jobs?status=running"), api("/api/jobs?status=queued"), api("/api/jobs?limit=8")]);
    const live = [...running.items, ...queued.items];
    jobsBody.replaceChildren(live.length
      ? table(["kind", "job", "submitted", "progress"], live.map(jobRow))
      : el("p", { class: "empty" }, "No job is queued or running."));
    recentBody.replaceChildren(recent.items.length
      ? table(["kind", "job", "submitted", "progress"], recent.items.map(jobRow))
      : el("p", { class: "empty" }, "No jobs yet: create an analysis or a run."));
  } catch (err) {
    message(jobsBody, err.message);
    recentBody.replaceChildren();
  }
}

function load() {
  drawStats();
  drawSuccess();
  drawJobs();
}

load();
onToken(load);
setInterval(drawJobs, 2000);
setInterval(drawStats, 10000);
