// Study mode of the game page (/study/<slug>?PROLIFIC_PID=...; docs/studies.md): consent, then the ordinary game
// with a progress bar from the server's count, then the completion code (or the screen-out code).
//
// Nothing is sent before the participant agrees: the study's text is read with GET .../public, which records
// nothing. The participant token is kept in localStorage under the study and the panel id, so a reload, a lost
// socket or a closed tab comes back as the same participant (a new play session, the same player); without it
// the server recognises the panel id. The page never decides completion: it asks, and the server counts.
// Test hooks: window.demoshapeStudy (stage, me, token).

import { playWithSession } from "./game.js";

const POLL_MS = 3000;
const PANEL_RE = /^[A-Za-z0-9_-]{1,64}$/;
const IN_GAME = new Set(["starting", "playing", "paused", "resuming"]);

const $ = (id) => document.getElementById(id);
const slug = decodeURIComponent(location.pathname.split("/").filter(Boolean)[1] || "");
const query = new URLSearchParams(location.search);
const state = { stage: "loading", study: null, me: null, token: null, key: null, panel: {}, lastKey: performance.now(),
  completing: false, pollTimer: null, refreshing: false };

const CARDS = ["study-loading", "study-consent", "study-done", "study-screened", "study-blocked"];

function show(card) {
  $("study-layer").hidden = card === null;
  for (const id of CARDS) $(id).hidden = id !== card;
}

const BLOCKED = {
  no_study: ["No study here", "This link does not name a study. Please open the study from the panel again."],
  not_found: ["No study here", "There is no study at this link. Please check the link you were given."],
  missing_panel_id: ["Your id is missing", "This link is missing your participant id ({param}). Please open the study from the panel again."],
  invalid_panel_id: ["Your id does not look right", "The participant id in this link ({param}) is malformed. Please open the study from the panel again."],
  study_closed: ["This study is closed", "The study is not taking new participants. Thank you for your interest."],
  study_full: ["This study is full", "The study has all the participants it needs. Thank you for your interest."],
  already_completed: ["You have already taken part", "This participant id has already completed the study. You cannot take part twice."],
  screened_out: ["You can no longer take part", "This participant id was screened out of the study earlier."],
  withdrawn: ["You withdrew from this study", "Your data was removed at your request; you cannot take part again."],
  unreachable: ["The server cannot be reached", "Please check your connection and reload the page."],
};

function blocked(code, message) {
  state.stage = "blocked";
  stopPolling();
  const param = state.study ? state.study.panel_params.participant : "PROLIFIC_PID";
  const [title, text] = BLOCKED[code] || ["You cannot take part", message || code];
  $("study-blocked-title").textContent = title;
  $("study-blocked-text").textContent = text.replace("{param}", param);
  $("study-blocked").dataset.code = code;
  show("study-blocked");
}

async function call(method, path, { token, body } = {}) {
  const headers = {};
  if (token) headers.Authorization = `Bearer ${token}`;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  let res;
  try {
    res = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  } catch {
    return { status: 0, body: { error: { code: "unreachable", message: "the server did not answer" } } };
  }
  let doc = null;
  try { doc = await res.json(); } catch { doc = null; }
  return { status: res.status, body: doc };
}

const api = (rest) => `/api/studies/${encodeURIComponent(slug)}${rest}`;
const errorCode = (r) => (r.body && r.body.error ? r.body.error.code : `http_${r.status}`);

// --- the journey -----------------------------------------------------------------------------------------------

async function main() {
  if (!slug) return blocked("no_study");
  const pub = await call("GET", api("/public"));
  if (pub.status !== 200) return blocked(pub.status === 404 ? "not_found" : errorCode(pub));
  const study = (state.study = pub.body);
  const names = study.panel_params;
  state.panel = { participant: query.get(names.participant), study: query.get(names.study), session: query.get(names.session) };
  const pid = state.panel.participant;
  if (!pid && study.panel_required) return blocked("missing_panel_id");
  for (const value of Object.values(state.panel)) if (value && !PANEL_RE.test(value)) return blocked("invalid_panel_id");
  state.key = `demoshape.study.${slug}.${pid || "anon"}`;
  const saved = localStorage.getItem(state.key);
  if (saved) {
    const r = await call("GET", api("/participants/me"), { token: saved });
    if (r.status === 200) {
      state.token = saved;
      return resume(r.body);
    }
    if (r.status === 0) return blocked("unreachable");
    localStorage.removeItem(state.key); // a token the server no longer knows: consent again (the panel id resumes)
  }
  if (!study.open) return blocked("study_closed");
  if (study.full) return blocked("study_full");
  showConsent(study);
}

function showConsent(study, note = "") {
  state.stage = "consent";
  $("study-name").textContent = study.name;
  $("study-consent-version").textContent = `(version ${study.consent.version})`;
  $("study-consent-text").textContent = study.consent.text;
  $("study-rule").textContent = ruleText(study.rule);
  $("study-consent-error").textContent = note;
  $("study-consent-box").checked = false;
  show("study-consent");
}

function ruleText(rule) {
  const parts = [];
  if (rule.min_successes) parts.push(`pass ${rule.min_successes} tube${rule.min_successes === 1 ? "" : "s"}`);
  if (rule.min_play_minutes) parts.push(`play for ${minutes(rule.min_play_minutes * 60)}`);
  return `To complete the study: ${parts.join(rule.combine === "all" ? " and " : " or ")}.`;
}

const minutes = (s) => `${Math.floor(s / 60)}:${String(Math.floor(s % 60)).padStart(2, "0")}`;

async function onConsent(ev) {
  ev.preventDefault();
  if (!$("study-consent-box").checked) {
    $("study-consent-error").textContent = "Please tick the box to agree, or close this page to leave.";
    return;
  }
  const button = $("study-consent-submit");
  button.disabled = true;
  const body = { panel: clean(state.panel), consent_version: state.study.consent.version };
  const r = await call("POST", api("/participants"), { body });
  button.disabled = false;
  if (r.status === 200 || r.status === 201) {
    state.token = r.body.token;
    localStorage.setItem(state.key, state.token);
    state.me = r.body;
    return startPlay(r.body.session);
  }
  const code = errorCode(r);
  if (code === "consent_not_current") {
    const pub = await call("GET", api("/public"));
    if (pub.status === 200) {
      state.study = pub.body;
      return showConsent(pub.body, "The consent text has changed: please read the new version.");
    }
  }
  if (code === "rate_limited") {
    $("study-consent-error").textContent = "Too many people are starting from your network. Wait a minute and try again.";
    return;
  }
  blocked(code, r.body && r.body.error ? r.body.error.message : "");
}

const clean = (panel) => Object.fromEntries(Object.entries(panel).filter(([, v]) => v));

async function resume(me) {
  state.me = me;
  if (settled(me)) return;
  const r = await call("POST", api("/participants/me/session"), { token: state.token });
  if (r.status !== 201) return blocked(errorCode(r), r.body && r.body.error ? r.body.error.message : "");
  startPlay(r.body);
}

function startPlay(session) {
  state.stage = "playing";
  state.lastKey = performance.now();
  show(null);
  $("study-progress").hidden = false;
  drawProgress(state.me);
  playWithSession(session);
  stopPolling();
  state.pollTimer = setInterval(tick, 1000);
}

function stopPolling() {
  clearInterval(state.pollTimer);
  state.pollTimer = null;
}

let sinceRefresh = 0;

/** Once a second: the inactivity rule inside a game, a lost session, and every POLL_MS the server's count. */
async function tick() {
  const phase = window.demoshape ? window.demoshape.phase : null;
  const idleMs = state.study.idle_seconds * 1000;
  if (IN_GAME.has(phase) && performance.now() - state.lastKey > idleMs) {
    window.demoshape.send({ type: "end" }); // no key for idle_seconds in a game: that game ends
    state.lastKey = performance.now();
  }
  if (phase === "name" && state.stage === "playing") {  // the socket refused the session: get a new one
    const r = await call("POST", api("/participants/me/session"), { token: state.token });
    if (r.status === 201) playWithSession(r.body);
  }
  sinceRefresh += 1000;
  if (sinceRefresh >= POLL_MS) refresh();
}

async function refresh() {
  if (state.refreshing || state.stage !== "playing") return;
  state.refreshing = true;
  sinceRefresh = 0;
  try {
    const r = await call("GET", api("/participants/me"), { token: state.token });
    if (r.status === 200) {
      state.me = r.body;
      drawProgress(r.body);
      if (!settled(r.body) && r.body.rule_met) await maybeComplete();
    } else if (r.status === 403) {
      localStorage.removeItem(state.key);
      blocked("invalid_participant_token", "This page's participant token is no longer valid. Please reload the page.");
    }
  } finally {
    state.refreshing = false;
  }
}

/** The rule is met on the server's count: the game in play is finished first, then the code is asked for. */
async function maybeComplete() {
  const phase = window.demoshape.phase;
  if (IN_GAME.has(phase) || state.completing) {
    window.demoshape && showNote();
    return;
  }
  state.completing = true;
  const r = await call("POST", api("/participants/me/complete"), { token: state.token });
  state.completing = false;
  if (r.status === 200) {
    state.me = r.body;
    settled(r.body);
  }
}

function showNote() {
  $("study-progress-text").textContent = "done! finish this game";
}

/** Completed or screened out: the matching card (and no more play); false otherwise. */
function settled(me) {
  if (me.status === "completed") {
    finish("done", me.completion);
    return true;
  }
  if (me.status === "screened_out") {
    const why = me.screen_out_reason === "time_limit"
      ? "The time for this study has run out."
      : "The study ended because there was no play for a while.";
    $("study-screened-text").textContent = why;
    finish("screened", me.screen_out);
    return true;
  }
  if (me.status === "withdrawn") {
    blocked("withdrawn");
    return true;
  }
  return false;
}

function finish(kind, outcome) {
  state.stage = kind;
  stopPolling();
  if (window.demoshape && IN_GAME.has(window.demoshape.phase)) window.demoshape.send({ type: "end" });
  const code = outcome && outcome.code;
  $(`study-${kind}-code`).textContent = code || "";
  $(`study-${kind}-code-box`).hidden = !code;
  const link = $(`study-${kind}-link`);
  if (outcome && outcome.url) {
    link.href = outcome.url;
    link.hidden = false;
    if (!code) setTimeout(() => location.assign(outcome.url), 4000); // nothing to copy: go on by ourselves
  } else {
    link.hidden = true;
  }
  show(`study-${kind}`);
}

function drawProgress(me) {
  if (!me) return;
  const p = me.progress;
  const rule = me.rule;
  const parts = [];
  if (rule.min_successes) parts.push(`${Math.min(p.successes, rule.min_successes)}/${rule.min_successes} tubes`);
  if (rule.min_play_minutes) parts.push(`${minutes(Math.min(p.play_seconds, rule.min_play_minutes * 60))}/${minutes(rule.min_play_minutes * 60)}`);
  $("study-progress-fill").style.width = `${Math.round(100 * p.fraction)}%`;
  $("study-progress-text").textContent = me.rule_met ? "done!" : parts.join(" · ");
}

// --- input: the study's layer keeps the game's key, and every key counts as activity -------------------------

function onAnyKey(ev) {
  state.lastKey = performance.now();
  if (!$("study-layer").hidden && ev.type === "keydown" && ev.target === document.body) {
    ev.stopImmediatePropagation(); // Space on a study card must not start a game underneath
  }
}

window.addEventListener("keydown", onAnyKey, true);
window.addEventListener("pointerdown", onAnyKey, true);
window.addEventListener("demoshape:stored", () => refresh());
window.addEventListener("demoshape:over", () => refresh());
$("study-consent-form").addEventListener("submit", onConsent);

window.demoshapeStudy = {
  get stage() { return state.stage; },
  get me() { return state.me; },
  get token() { return state.token; },
  get blockedCode() { return $("study-blocked").hidden ? null : $("study-blocked").dataset.code; },
  refresh,
};

main();
