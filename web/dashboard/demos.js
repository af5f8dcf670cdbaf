// Demonstrations: the latest episodes (filter by player and source), their trajectories in the counting state
// (Fig. 4) and the visit counts of the successful ones for a chosen radius (Fig. 5), computed on the fly.
import { api, card, el, field, figureCard, fmt, message, onToken, page, qs, table, when } from "./common.js";
import { labelBadge, labelEditor } from "./label_editor.js";

const main = page("Demonstrations", "Episodes recorded from players and bots, tube to tube.");
const player = el("select", { id: "filter-player" }, el("option", { value: "" }, "all players"));
const source = el("select", { id: "filter-source" }, el("option", { value: "" }, "all sources"),
  el("option", { value: "human" }, "human"), el("option", { value: "bot" }, "bot"));
const outcome = el("select", { id: "filter-success" }, el("option", { value: "" }, "all episodes"),
  el("option", { value: "true" }, "successful"), el("option", { value: "false" }, "failed"));
const labelled = el("select", { id: "filter-label" }, el("option", { value: "included" }, "included"),
  el("option", { value: "excluded" }, "excluded"), el("option", { value: "all" }, "included and excluded"));
const qualityFilter = el("select", { id: "filter-quality" }, el("option", { value: "" }, "any quality"),
  ...["good", "ok", "poor", "none"].map((q) => el("option", { value: q }, q === "none" ? "no quality" : q)));
const limit = el("input", { id: "traj-limit", type: "number", min: "1", max: "200", value: "30" });
const radius = el("input", { id: "counts-radius", type: "number", min: "0", max: "50", step: "0.5", value: "2" });
const cap = el("input", { id: "counts-cap", type: "number", min: "1", max: "2000", value: "200" });
const filters = el("form", { class: "form-grid", id: "filters", onsubmit: (ev) => { ev.preventDefault(); load(); } },
  field("Player", player), field("Source", source), field("Outcome", outcome),
  field("Label", labelled, "excluded episodes never enter a new analysis"), field("Quality", qualityFilter),
  field("Trajectories shown", limit, "the latest matching, at most 200"),
  field("Counting radius r", radius), field("Episodes counted", cap, "the latest successful, at most 2000"),
  el("div", { class: "actions wide" }, el("button", { type: "submit" }, "Apply")));
const listBody = el("div", { class: "scroll", id: "demo-list" });
const trajectories = figureCard("Trajectories (Fig. 4)", "trajectories", { tall: true });
const counts = figureCard("Visit counts (Fig. 5)", "visit-counts", { tall: true });
const countsInfo = el("p", { class: "muted", id: "counts-info" });
counts.root.append(countsInfo);
const editor = labelEditor(() => loadList());
main.append(card("Filter", filters), el("div", { class: "grid" }, trajectories.root, counts.root),
  card("Latest matching episodes", listBody), editor.root);

const filter = () => ({ player: player.value, source: source.value });
const labelQuery = () => ({ excluded: labelled.value === "excluded" ? "true" : undefined,
  include_excluded: labelled.value === "all" ? "true" : undefined, quality: qualityFilter.value });

async function loadPlayers() {
  try {
    const doc = await api("/api/dashboard/players");
    const names = [...new Set(doc.items.map((p) => p.player))];
    const keep = player.value;
    player.replaceChildren(el("option", { value: "" }, "all players"),
      ...names.map((n) => el("option", { value: n, selected: n === keep }, n)));  // replaceChildren does not flatten
  } catch { /* the banner says why */ }
}

async function loadList() {
  try {
    const f = { ...filter(), success: outcome.value, limit: 1, ...labelQuery() };
    const total = (await api(`/api/demonstrations${qs(f)}`)).total;
    const page_ = await api(`/api/demonstrations${qs({ ...f, limit: 25, offset: Math.max(0, total - 25) })}`);
    const rows = page_.items.reverse().map((d) => [
      el("a", { href: `player.html#episode=${encodeURIComponent(d.episode_id)}` }, el("code", {}, d.episode_id)), d.player, d.source, d.success ? "yes" : "no", fmt(d.length), when(d.created_at),
      labelBadge(d.label), el("button", { type: "button", class: "small", dataset: { label: d.episode_id },
        onclick: () => editor.edit(d) }, "Label…")]);
    listBody.replaceChildren(el("p", { class: "muted" }, `${fmt(total)} matching episodes; the latest 25:`),
      table(["episode", "player", "source", "success", "ticks", "recorded", "label", ""], rows));
  } catch (err) {
    message(listBody, err.message);
  }
}

async function load() {
  loadList();
  trajectories.draw(`/api/figures/demonstrations/trajectories${qs({ ...filter(), success: outcome.value,
    limit: limit.value })}`);
  const fig = await counts.draw(`/api/figures/demonstrations/counts${qs({ ...filter(), radius: radius.value,
    cap: cap.value })}`);
  if (fig) {
    const m = fig.layout.meta;
    countsInfo.textContent = `${fmt(m.counted)} of ${fmt(m.matching)} matching successful episodes counted; ` +
      `L: R^2 = ${m.r2.toExponential(2)}, b = [${m.coefficients.map((b) => b.toPrecision(3)).join(", ")}]`;
  } else {
    countsInfo.textContent = "";
  }
}

loadPlayers().then(load);
onToken(() => loadPlayers().then(load));
