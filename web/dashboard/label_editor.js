// The demonstrations page's label controls: exclude / include an episode or its whole game, with a quality and a
// reason; each save is one audited PUT (docs/curation.md). Text from players or researchers is set as text only.
import { api, card, el, field, message } from "./common.js";

/** A short badge of an episode's effective label. */
export function labelBadge(label) {
  if (!label) return "-";
  const bits = [label.excluded ? "excluded" : "included"];
  if (label.quality) bits.push(label.quality);
  return el("span", { class: `label-state ${label.excluded ? "excluded" : "included"}`,
    title: label.reason || "", dataset: { excluded: String(label.excluded) } }, bits.join(" · "));
}

/** The editor card; ``saved`` runs after each successful change. */
export function labelEditor(saved) {
  const target = el("code", { id: "label-target" }, "pick an episode's Label… button");
  const scope = el("select", { id: "label-scope" }, el("option", { value: "episode" }, "this episode"),
    el("option", { value: "game" }, "its whole game"));
  const state = el("select", { id: "label-excluded" }, el("option", { value: "" }, "not set (inherit)"),
    el("option", { value: "false" }, "include"), el("option", { value: "true" }, "exclude"));
  const quality = el("select", { id: "label-quality" }, el("option", { value: "" }, "not set"),
    ...["good", "ok", "poor"].map((q) => el("option", { value: q }, q)));
  const reason = el("input", { id: "label-reason", type: "text", maxlength: "500", placeholder: "why (kept in the audit log)" });
  const actor = el("input", { id: "label-actor", type: "text", maxlength: "63", placeholder: "optional: your name",
    value: sessionStorage.getItem("demoshape.actor") || "" });
  const note = el("div", { id: "label-note" });
  const save = el("button", { type: "submit", id: "label-save", disabled: true }, "Save label");
  let current = null;
  const form = el("form", { class: "form-grid", id: "label-form", onsubmit: async (ev) => {
    ev.preventDefault();
    if (!current) return;
    const path = scope.value === "game" ? `/api/games/${encodeURIComponent(current.game_id)}/label`
      : `/api/episodes/${encodeURIComponent(current.episode_id)}/label`;
    const body = { excluded: state.value === "" ? null : state.value === "true", quality: quality.value || null,
      reason: reason.value };
    const who = actor.value.trim();
    sessionStorage.setItem("demoshape.actor", who);
    try {
      const out = await api(path, { method: "PUT", body, headers: who ? { "X-Demoshape-Actor": who } : {} });
      message(note, `Saved (audit entry ${out.audit_id}).`, "ok");
      saved();
    } catch (err) {
      message(note, err.message);
    }
  } }, field("Episode", target), field("Applies to", scope), field("State", state, "excluded: left out of new analyses"),
  field("Quality", quality), field("Reason", reason), field("Actor", actor, "sent as X-Demoshape-Actor"),
  el("div", { class: "actions wide" }, save));
  return {
    root: card("Label", form, note),
    edit(d) {
      current = d;
      target.textContent = d.episode_id;
      const l = d.label;
      state.value = l && l.source === "episode" ? String(l.excluded) : "";
      quality.value = (l && l.quality) || "";
      reason.value = (l && l.reason) || "";
      save.disabled = false;
      message(note, "");
      form.scrollIntoView({ block: "nearest" });
    },
  };
}
