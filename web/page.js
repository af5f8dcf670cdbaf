// The page's shared state (`app`), its elements (`ui`) and the small views every part updates: which screen
// shows (the phase), the banner, the connection dot, the episode counts. No socket, no input, no drawing here.

import { StateBuffer } from "./clock.js";

export const DEFAULT_PHYSICS = {
  gravity: -0.1356, flap_velocity: 2.5, height: 200, start_y: 100, bird_radius: 2, tube_spacing: 80,
  tube_width: 20, first_tube: 80, window: 60, window_middle_min: 50, window_middle_max: 150, tick_rate: 30,
};

const $ = (id) => document.getElementById(id);

export const ui = {
  frame: $("frame"),
  stage: $("stage"),
  canvas: $("game"),
  name: $("screen-name"),
  ready: $("screen-ready"),
  readyNote: $("ready-note"),
  paused: $("screen-paused"),
  pausedHint: $("paused-hint"),
  disconnected: $("screen-disconnected"),
  disconnectedText: $("disconnected-text"),
  over: $("screen-over"),
  overScore: $("over-score"),
  overBest: $("over-best"),
  overReason: $("over-reason"),
  banner: $("banner"),
  bannerText: $("banner-text"),
  form: $("name-form"),
  nameInput: $("name-input"),
  consent: $("consent-input"),
  submit: $("name-submit"),
  nameError: $("name-error"),
  player: $("hud-player"),
  recorded: $("count-recorded"),
  succeeded: $("count-succeeded"),
  conn: $("conn"),
  connText: $("conn-text"),
  overlayToggle: $("overlay-toggle"),
};

export const app = {
  phase: "name", // name -> connecting -> ready -> playing <-> paused -> over -> playing ...; disconnected
  session: null, // {session_id, token, player}
  ws: null,
  wsOpen: false,
  physics: DEFAULT_PHYSICS,
  tickRate: 30,
  buffer: new StateBuffer(1000 / 30),
  game: null, // {game_id, seed, tubes: Map k -> [k, right, middle], state, over, overAt}
  restartAfter: 0, // performance.now() before which a key does not start the next game (the restart lock)
  lastOver: null,
  best: 0,
  overlay: false,
  lastFlapAt: -1e9,
  lastFlapSent: -1e9,
  counts: { recorded: 0, succeeded: 0 },
  episodesSeen: new Set(),
  gamesInFlight: new Set(), // games started but not yet over: reconciled over REST after a drop
  reconnectAttempt: 0,
  reconnectTimer: null,
  reconnects: 0,
  pingId: 0,
  pings: new Map(),
  latencyMs: null,
  lastPongAt: 0,
  pingTimer: null,
  errors: [],
  bannerTimer: null,
  hiddenPauses: 0,
  frames: { deltas: [], draw: [], x: [], y: [], t: [], blend: [] },
  ahead: 2, // how far ahead of the server's clock a stamp may be (hello)
  startFlap: false, // the key that started the game flapped at tick 0 (the prediction starts with it)
  quietErrors: 0, // harmless races (flap_ignored...): no banner
  flashUntil: 0,
  messages: 0,
};

/** Shows the screen of a phase (the transitions themselves are phases.js'). */
export function setPhase(phase) {
  if (phase === "paused") ui.pausedHint.replaceChildren(kbd("Space"), " or tap to carry on");
  app.phase = phase;
  document.body.dataset.phase = phase;
  ui.name.hidden = phase !== "name";
  ui.ready.hidden = phase !== "ready";
  ui.paused.hidden = phase !== "paused" && phase !== "resuming";
  ui.disconnected.hidden = phase !== "disconnected";
  ui.over.hidden = phase !== "over";
}

function kbd(text) {
  const k = document.createElement("kbd");
  k.textContent = text;
  return k;
}

export function showBanner(text, kind = "error", ms = 0) {
  clearTimeout(app.bannerTimer);
  ui.bannerText.textContent = text;
  ui.banner.dataset.kind = kind;
  ui.banner.hidden = false;
  if (ms > 0) app.bannerTimer = setTimeout(hideBanner, ms);
}

export function hideBanner() {
  clearTimeout(app.bannerTimer);
  ui.banner.hidden = true;
}

export function setConn(state, text) {
  ui.conn.dataset.state = state;
  ui.connText.textContent = text;
}

export function updateCounts() {
  ui.recorded.textContent = String(app.counts.recorded);
  ui.succeeded.textContent = String(app.counts.succeeded);
}

export function countEpisode(episodeId, success) {
  if (app.episodesSeen.has(episodeId)) return;
  app.episodesSeen.add(episodeId);
  app.counts.recorded += 1;
  if (success) app.counts.succeeded += 1;
  updateCounts();
}

const ERROR_WORDS = {
  rate_limited: "Too many new players from this address right now. Wait a minute and try again.",
  invalid_request: "That name does not work: use 1 to 64 characters.",
  invalid_token: "The server no longer knows this session. Enter your name to start a new one.",
  missing_token: "The page lost its session. Enter your name to start a new one.",
  wrong_session: "This session belongs to someone else. Enter your name to start a new one.",
  flood: "Too many key presses at once: the server closed the connection. Reconnecting…",
  message_too_big: "The page sent a message the server refused. Reconnecting…",
  no_game: "There is no game running: press Space to start one.",
  paused: "The game is paused: press Space to carry on.",
  game_in_progress: "A game is already running.",
};

/** What an error code means to a player. */
export function words(code, message) {
  return ERROR_WORDS[code] || `The server says: ${message || code}`;
}
