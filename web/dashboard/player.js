// The episode player: any stored game or episode, replayed from seed + inputs with the page's own physics
// (../physics.js, through player_model.js) and drawn with the game page's renderer (../render.js). Play, pause,
// scrub, step by tick, 0.25x-8x; flap markers and episode boundaries on a timeline; the counting state and the
// five agent-space readings at the shown tick; every stored state that disagrees with the replay is flagged.
// Links address a tick: #game=ID&t=123 or #episode=ID:K&t=123. Browse: a filter and previous / next.
// Test hooks: window.player (loaded, gameId, episodeId, tick, stored, replayed, mismatches, playing, speed).
import { Renderer, setBeacons } from "../render.js";
import { api, card, el, field, fmt, message, onToken, page, qs } from "./common.js";
import { birdAt, buildGame, episodeAt, readings } from "./player_model.js";

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
const main = page("Episode player", "Any stored game, replayed from its seed and key presses; disagreements flagged.");

// --- controls -------------------------------------------------------------------------------------------------
const gameInput = el("input", { id: "game-id", placeholder: "game id or game:episode", size: 40 });
const outcome = el("select", { id: "pick-success" }, el("option", { value: "" }, "all episodes"),
  el("option", { value: "true" }, "successful"), el("option", { value: "false" }, "failed"));
const player = el("select", { id: "pick-player" }, el("option", { value: "" }, "all players"));
const source = el("select", { id: "pick-source" }, el("option", { value: "" }, "all sources"),
  el("option", { value: "human" }, "human"), el("option", { value: "bot" }, "bot"));
const prevBtn = el("button", { type: "button", id: "prev-episode", class: "secondary", onclick: () => browse(-1) }, "◀ previous");
const nextBtn = el("button", { type: "button", id: "next-episode", class: "secondary", onclick: () => browse(1) }, "next ▶");
const where = el("span", { class: "muted", id: "browse-where" });
const pick = el("form", { class: "form-grid", id: "pick", onsubmit: (ev) => { ev.preventDefault(); openTyped(); } },
  field("Game or episode", gameInput), field("Outcome", outcome), field("Player", player), field("Source", source),
  el("div", { class: "actions wide" }, el("button", { type: "submit" }, "Open"), prevBtn, nextBtn, where));
for (const s of [outcome, player, source]) s.addEventListener("change", () => { list = null; browse(0); });

const canvas = el("canvas", { id: "player-canvas" });
const strip = el("canvas", { id: "player-timeline", title: "flaps (ticks), episode ends (green: passed, red: failed), disagreements (red)" });
const scrub = el("input", { type: "range", id: "scrub", min: "0", max: "0", step: "1", value: "0", "aria-label": "tick" });
const playBtn = el("button", { type: "button", id: "play", onclick: () => setPlaying(!playing) }, "▶ play");
const back = el("button", { type: "button", id: "step-back", class: "secondary", onclick: () => step(-1) }, "◀ tick");
const fwd = el("button", { type: "button", id: "step-forward", class: "secondary", onclick: () => step(1) }, "tick ▶");
const speedSel = el("select", { id: "speed", "aria-label": "speed" },
  SPEEDS.map((s) => el("option", { value: String(s), selected: s === 1 }, `${s}x`)));
const wholeBtn = el("button", { type: "button", id: "whole-game", class: "small", hidden: true, onclick: () => widen() }, "whole game");
const tickOut = el("b", { id: "tick" }, "-");
const title = el("span", { id: "player-title", class: "muted" });
const warning = el("div", { class: "banner", id: "mismatch", role: "alert", hidden: true });
const note = el("div", { id: "player-note" });
const readout = el("table", { class: "kv", id: "readout" });

main.append(card("Pick a game or an episode", pick), warning,
  card(null, el("div", { class: "card-head" }, el("h2", {}, "Replay"), title, wholeBtn), note,
    el("div", { class: "player-stage" }, canvas), strip, scrub,
    el("div", { class: "actions transport" }, back, playBtn, fwd, field("Speed", speedSel),
      el("span", {}, "tick ", tickOut))),
  card("State at the shown tick (replayed | stored)", readout));

const renderer = new Renderer(canvas);

// --- state ------------------------------------------------------------------------------------------------------
let game = null; // buildGame(...)
let episodeId = null;
let range = [0, 0];
let pos = 0; // fractional tick shown
let playing = false;
let speed = 1;
let list = null; // {filter, total, offset, items}
let listIndex = -1;

speedSel.addEventListener("change", () => { speed = Number(speedSel.value); });
scrub.addEventListener("input", () => { setPlaying(false); show(Number(scrub.value)); });

function parseHash() {
  const h = new URLSearchParams(location.hash.slice(1));
  return { game: h.get("game"), episode: h.get("episode"), t: h.get("t") };
}

function writeHash() {
  if (!game) return;
  const t = Math.floor(pos);
  const head = episodeId ? `episode=${encodeURIComponent(episodeId)}` : `game=${encodeURIComponent(game.doc.game_id)}`;
  history.replaceState(null, "", `#${head}&t=${t}`);
}

async function openFromHash() {
  const h = parseHash();
  const t = h.t !== null && /^\d+$/.test(h.t) ? Number(h.t) : null;
  if (h.episode) await open(h.episode.slice(0, h.episode.lastIndexOf(":")), h.episode, t);
  else if (h.game) await open(h.game, null, t);
}

function openTyped() {
  const v = gameInput.value.trim();
  if (!v) return;
  const ep = /:\d+$/.test(v) ? v : null;
  location.hash = ep ? `episode=${encodeURIComponent(ep)}` : `game=${encodeURIComponent(v)}`;
}

async function open(gameId, epId, t) {
  setPlaying(false);
  let doc;
  try {
    doc = game && game.doc.game_id === gameId ? game.doc : await api(`/api/dashboard/games/${encodeURIComponent(gameId)}/replay`);
  } catch (err) {
    message(note, err.message);
    return;
  }
  if (!game || game.doc !== doc) game = buildGame(doc);
  setBeacons(doc.beacons);
  episodeId = epId;
  const e = epId ? game.episodes.find((x) => `${doc.game_id}:${x.index}` === epId) : null;
  range = e ? [e.trajectory.t[0], e.trajectory.t[e.length - 1]] : [0, game.lastTick];
  wholeBtn.hidden = !e;
  gameInput.value = epId || doc.game_id;
  title.textContent = `${doc.player} · ${doc.source} · game ${doc.game_id}` + (e ? ` · episode ${e.index}` +
    (e.success ? " (passed)" : e.complete ? " (failed)" : " (incomplete)") : ` · ${doc.episodes.length} episodes, ${doc.status}`);
  message(note, game.note, "info");
  showMismatches();
  scrub.min = String(range[0]);
  scrub.max = String(range[1]);
  resize();
  show(t === null ? range[0] : t);
}

function widen() {
  if (!game) return;
  episodeId = null;
  open(game.doc.game_id, null, Math.floor(pos));
}

function showMismatches() {
  const m = game.mismatches;
  warning.hidden = m.length === 0;
  if (!m.length) return;
  const first = m[0];
  warning.replaceChildren(
    `${m.length} stored value${m.length === 1 ? "" : "s"} disagree${m.length === 1 ? "s" : ""} with the replay; `
    + `the first at tick ${first.tick} (episode ${first.episode}, ${first.field}: stored ${first.stored}, replayed `
    + `${first.replayed}). `,
    el("button", { type: "button", class: "small", id: "goto-mismatch", onclick: () => { setPlaying(false); show(first.tick); } },
      `go to tick ${first.tick}`));
  warning.dataset.tick = String(first.tick);
}

// --- playback -------------------------------------------------------------------------------------------------
function setPlaying(on) {
  playing = on && game !== null;
  playBtn.textContent = playing ? "⏸ pause" : "▶ play";
  if (playing && pos >= range[1]) pos = range[0];
  last = null;
}

function step(d) {
  setPlaying(false);
  show(Math.floor(pos) + d);
}

function show(t) {
  if (!game) return;
  pos = Math.max(range[0], Math.min(range[1], t));
  scrub.value = String(Math.floor(pos));
  const tick = Math.floor(pos);
  tickOut.textContent = String(tick);
  fillReadout(tick);
  writeHash();
  draw();
}

let last = null;
function frame(now) {
  if (playing && game) {
    if (last !== null) {
      const rate = game.doc.physics.tick_rate || 30;
      pos = Math.min(range[1], pos + ((now - last) / 1000) * rate * speed);
      const tick = Math.floor(pos);
      if (String(tick) !== tickOut.textContent) {
        scrub.value = String(tick);
        tickOut.textContent = String(tick);
        fillReadout(tick);
      }
      if (pos >= range[1]) {
        setPlaying(false);
        writeHash();
      }
    }
    last = now;
    draw();
  }
  requestAnimationFrame(frame);
}

function resize() {
  const w = Math.max(320, canvas.parentElement.clientWidth);
  const h = Math.round(Math.min(420, w * 0.45));
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  renderer.resize(w, h, window.devicePixelRatio || 1, game ? game.doc.physics : null);
  strip.style.width = `${w}px`;
  strip.style.height = "26px";
  strip.width = Math.round(w * (window.devicePixelRatio || 1));
  strip.height = Math.round(26 * (window.devicePixelRatio || 1));
}

function draw() {
  if (!game || !renderer.physics) return;
  const bird = birdAt(game, pos);
  if (!bird) return;
  const tick = Math.floor(pos);
  const { episode, score } = episodeAt(game, tick);
  let lastFlap = -1e9;
  for (const f of game.doc.flap_ticks) if (f <= tick && f > lastFlap) lastFlap = f;
  renderer.draw({
    bird, tubes: game.tubes, score, next: episode ? episode.index : null, overlay: true,
    dead: game.crashed && tick >= game.lastTick, flash: 0, timeMs: performance.now(), showScore: true,
    flapAge: ((pos - lastFlap) * 1000) / (game.doc.physics.tick_rate || 30), dim: 0,
  });
  drawStrip();
}

function drawStrip() {
  const ctx = strip.getContext("2d");
  const W = strip.width;
  const H = strip.height;
  const [a, b] = range;
  const X = (t) => ((t - a) / Math.max(1, b - a)) * (W - 2) + 1;
  ctx.fillStyle = "#f3f5f9";
  ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = "#2f6fde";
  for (const f of game.doc.flap_ticks) if (f >= a && f <= b) ctx.fillRect(Math.round(X(f)), H * 0.45, 1.5, H * 0.5);
  for (const e of game.episodes) {
    const end = e.trajectory.t[e.length - 1];
    if (end < a || end > b) continue;
    ctx.fillStyle = e.success ? "#2b9a5a" : "#d1453b";
    ctx.fillRect(Math.round(X(end)) - 1, 0, 3, H * 0.4);
  }
  ctx.fillStyle = "#d1453b";
  for (const m of game.mismatches) if (m.tick >= a && m.tick <= b) ctx.fillRect(Math.round(X(m.tick)) - 2, H * 0.4, 5, H * 0.6);
  ctx.fillStyle = "#1d2433";
  ctx.fillRect(Math.round(X(pos)) - 1, 0, 2, H);
}

const num = (v, d = 4) => (typeof v === "number" ? v.toFixed(d) : v === undefined ? "-" : String(v));

function fillReadout(tick) {
  const r = game.replayed[tick];
  const s = game.stored[tick];
  const bad = new Set(game.mismatches.filter((m) => m.tick === tick).map((m) => m.field));
  const { episode } = episodeAt(game, tick);
  const row = (label, key, d) => el("tr", { class: bad.has(key) ? "disagree" : "", dataset: { field: key } },
    el("td", {}, label), el("td", { class: "num replayed" }, r ? num(r[key], d) : "-"),
    el("td", { class: "num stored" }, s ? num(s[key], d) : "-"));
  const rows = [el("tr", {}, el("th", {}, ""), el("th", { class: "num" }, "replayed (physics.js)"),
    el("th", { class: "num" }, "stored")), row("tick t", "t", 0), row("x", "x", 1), row("height y", "y"), row("speed v", "v"),
    row("flap (leaving this tick)", "flap", 0), row("dx (to the tube's right edge)", "dx", 1),
    row("dy (above the window's middle)", "dy")];
  const st = r || s;
  const sig = st ? readings(st.dx, st.dy, game.doc.beacons, game.doc.distance_unit) : [];
  sig.forEach((v, i) => rows.push(el("tr", { dataset: { field: `beacon${i + 1}` } },
    el("td", {}, `beacon ${i + 1} reading`), el("td", { class: "num" }, v.toPrecision(4)), el("td", {}, ""))));
  rows.push(el("tr", {}, el("td", {}, "episode"), el("td", { id: "readout-episode" },
    episode ? `${episode.index} (${episode.success ? "passed" : episode.complete ? "failed" : "incomplete"})` : "-"),
  el("td", {}, "")));
  readout.replaceChildren(...rows);
}

// --- browsing -----------------------------------------------------------------------------------------------
function filter() {
  return { success: outcome.value, player: player.value, source: source.value };
}

async function fetchPage(offset) {
  const f = filter();
  const doc = await api(`/api/demonstrations${qs({ ...f, limit: 50, offset })}`);
  return { filter: JSON.stringify(f), total: doc.total, offset, items: doc.items };
}

let browsing = 0;  // the newest browse: an older one whose answer comes later (two filters changed in a row) is dropped

async function browse(d) {
  const mine = ++browsing;
  try {
    if (!list || list.filter !== JSON.stringify(filter())) {
      const fresh = await fetchPage(0);
      if (mine !== browsing) return;
      list = fresh;
      listIndex = d < 0 ? 0 : -1;
    }
    let i = (list.offset + listIndex) + (d === 0 ? 1 : d);
    if (list.total === 0) {
      where.textContent = "no episode matches";
      return;
    }
    i = Math.max(0, Math.min(list.total - 1, i));
    if (i < list.offset || i >= list.offset + list.items.length) {
      const page = await fetchPage(Math.floor(i / 50) * 50);
      if (mine !== browsing) return;
      list = page;
    }
    listIndex = i - list.offset;
    const item = list.items[listIndex];
    where.textContent = `${fmt(i + 1)} of ${fmt(list.total)} matching episodes`;
    location.hash = `episode=${encodeURIComponent(item.episode_id)}`;
  } catch (err) {
    where.textContent = err.message;
  }
}

async function loadPlayers() {
  try {
    const doc = await api("/api/dashboard/players");
    const names = [...new Set(doc.items.map((p) => p.player))];
    player.replaceChildren(el("option", { value: "" }, "all players"), ...names.map((n) => el("option", { value: n }, n)));
  } catch { /* the banner says why */ }
}

document.addEventListener("keydown", (ev) => {
  if (ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
  if (ev.code === "Space") { ev.preventDefault(); setPlaying(!playing); }
  else if (ev.code === "ArrowRight") step(1);
  else if (ev.code === "ArrowLeft") step(-1);
});
window.addEventListener("hashchange", openFromHash);
window.addEventListener("resize", () => { if (game) { resize(); draw(); } });

window.player = {
  get loaded() { return game !== null; },
  get gameId() { return game ? game.doc.game_id : null; },
  get episodeId() { return episodeId; },
  get tick() { return Math.floor(pos); },
  get range() { return [...range]; },
  get stored() { return game ? game.stored[Math.floor(pos)] || null : null; },
  get replayed() { return game ? game.replayed[Math.floor(pos)] || null : null; },
  get mismatches() { return game ? game.mismatches.slice() : []; },
  get playing() { return playing; },
  get speed() { return speed; },
};

loadPlayers();
openFromHash();
onToken(() => { loadPlayers(); game = null; openFromHash(); });
requestAnimationFrame(frame);
