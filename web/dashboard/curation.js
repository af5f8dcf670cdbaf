// Curation on the dashboards: the mark of an analysis, run or sweep built on withdrawn data (with its one-click
// recompute), and the labels-state line of an analysis (docs/curation.md).
import { api, card, el, fmt, message, when } from "./common.js";

const PAGE = { analysis: "analysis.html", run: "run.html", sweep: "sweep.html" };
const PATH = { analysis: "analyses", run: "runs", sweep: "sweeps" };

/** Shows (or clears) the withdrawn-data notice under the page title; ``doc`` is the API document. */
export function showWithdrawn(main, kind, doc) {
  let box = document.getElementById("withdrawn-mark");
  if (!box) {
    box = el("div", { id: "withdrawn-mark" });
    main.querySelector(".title").after(box);
  }
  const mark = doc && doc.withdrawn;
  if (!mark) {
    box.replaceChildren();
    box.hidden = true;
    return;
  }
  box.hidden = false;
  const note = el("div", { class: "msg-line" });
  const again = el("button", { type: "button", id: "recompute", onclick: async () => {
    again.disabled = true;
    try {
      const job = await api(`/api/${PATH[kind]}/${encodeURIComponent(doc.id)}/recompute`, { method: "POST" });
      const link = job.links && job.links.dashboard;
      note.replaceChildren(el("p", { class: "msg ok", id: "recompute-queued" }, "Queued a new one without the " +
        "withdrawn data: ", link ? el("a", { href: link }, "open it") : `job ${job.id}`));
    } catch (err) {
      message(note, err.message);
      again.disabled = false;
    }
  } }, "Recompute without the withdrawn data");
  const dates = mark.withdrawals.map((w) => when(w.at)).join(", ");
  box.replaceChildren(card(null, el("div", { class: "banner withdrawn", role: "status" },
    el("strong", {}, "Built on withdrawn data. "),
    `${fmt(mark.episodes)} of its episodes were withdrawn (${mark.withdrawals.length} withdrawal` +
    `${mark.withdrawals.length === 1 ? "" : "s"}: ${dates}). The results are kept as they were computed; ` +
    "recompute to get them without those episodes."), el("div", { class: "actions" }, again), note));
  box.querySelector(".banner").hidden = false;
}

/** The labels state an analysis was selected under, as table rows. */
export function labelsRows(params) {
  const s = params && params.labels;
  if (!s) return [["labels state", "not recorded (made before curation)"]];
  return [["labels state", `audit entry ${s.audit_id}; ${fmt(s.excluded_episodes)} episodes excluded at selection`],
    ["episode ids (SHA-256)", el("code", {}, s.episode_ids_sha256.slice(0, 16) + "…")],
    ...(params.recomputed_from ? [["recomputed from", el("a", { href: `${PAGE.analysis}?id=${params.recomputed_from}` },
      params.recomputed_from)]] : [])];
}
