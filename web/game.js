// The demoshape game page: sends key presses over the play socket (server/play.py, docs/protocol.md) and draws
// what the server says. The server simulates the game; this page never decides what happened.
//
// Phases: name -> connecting -> ready -(Space: start + flap)-> starting -> playing -> over -(Space)-> starting
//   playing -(tab hidden: `pause`)-> paused -(Space: 3-2-1, then `resume`)-> resuming -> playing; the server
//   ends a game paused longer than its pause timeout (its episode in flight is stored incomplete, unsuccessful).
//   Any phase -(socket closed)-> disconnected -(backoff 0.5 s, 1 s, 2 s ... 10 s)-> ready (a new game).
// Counts: "recorded"/"succeeded" come from the server's `stored` acknowledgements; after a drop, the episodes
//   of the cut game (stored by the server, never acknowledged) are read from GET /api/demonstrations?game_id=.
// Drawing: states arrive at the tick rate; the bird is drawn a little behind the newest tick, interpolated
//   between ticks (StateBuffer), at the display's rate, at devicePixelRatio.
// Test hooks: window.demoshape (phase, state, tubes, counts, lastOver, frames(), resetFrames(), send(), ...).

import { MAX_ASPECT, MIN_ASPECT, Renderer, setBeacons } from "./render.js";

const DEFAULT_PHYSICS = {
  gravity: -0.1356, flap_velocity: 2.5, height: 200, start_y: 100, bird_radius: 2, tube_spacing: 80,
  tube_width: 20, first_tube: 80, window: 60, window_middle_min: 50, window_middle_max: 150, tick_rate: 30,
};
const PING_EVERY_MS = 2000;
const BACKOFF_FIRST_MS = 500;
const BACKOFF_MAX_MS = 10000;
const RESTART_LOCK_MS = 600; // after a crash, keys mashed in panic do not start the next game at once
const FRAME_SAMPLES = 3000;

const $ = (id) => document.getElementById(id);

// --- the clock between server ticks and this page -------------------------------------------------------

/**
 * Recent states by tick, and a mapping from tick to local time that follows the earliest arrivals (a
 * min-filter that drifts up slowly), so that drawing a little behind the newest tick interpolates smoothly
 * whatever the network's jitter.
 */
class StateBuffer {
  constructor(period) {
    this.period = period;
    this.states = [];
    this.offset = null;
    this.jitter = 0;
  }

  reset(state, nowMs) {
    this.states = [state];
    this.offset = nowMs - state.t * this.period;
    this.jitter = 0;
  }

  push(state, nowMs) {
    const sample = nowMs - state.t * this.period;
    if (this.offset === null || sample - this.offset > 4 * this.period) {
      this.offset = sample; // first state, or a pause/stall: re-synchronise
    } else if (sample < this.offset) {
      this.offset = sample;
    } else {
      const late = sample - this.offset;
      this.jitter += (late - this.jitter) * 0.05;
      this.offset += late * 0.01;
    }
    this.states.push(state);
    if (this.states.length > 64) this.states.splice(0, this.states.length - 64);
  }

  delayTicks() {
    return Math.min(3, Math.max(0.5, 0.5 + (1.5 * this.jitter) / this.period));
  }

  /** The bird at the local time `nowMs`: interpolated between ticks, or briefly extrapolated. */
  sample(nowMs, final) {
    const st = this.states;
    if (st.length === 0) return null;
    const last = st[st.length - 1];
    if (this.offset === null) return last;
    const tick = (nowMs - this.offset) / this.period - this.delayTicks();
    if (tick >= last.t) {
      if (final) return last;
      const dt = Math.min(1.5, tick - last.t);
      return { t: last.t + dt, x: last.x + dt, y: last.y + last.v * dt, v: last.v };
    }
    let i = st.length - 1;
    while (i > 0 && st[i - 1].t > tick) i--;
    if (i === 0) return st[0];
    const a = st[i - 1];
    const b = st[i];
    const f = (tick - a.t) / (b.t - a.t);
    return { t: tick, x: a.x + (b.x - a.x) * f, y: a.y + (b.y - a.y) * f, v: a.v + (b.v - a.v) * f };
  }
}

// --- the page --------------------------------------------------------------------------------------------

const ui = {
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

const app = {
  phase: "name", // name -> connecting -> ready -> playing <-> paused -> over -> playing ...; disconnected
  session: null, // {session_id, token, player}
  ws: null,
  wsOpen: false,
  physics: DEFAULT_PHYSICS,
  tickRate: 30,
  buffer: new StateBuffer(1000 / 30),
  game: null, // {game_id, seed, tubes: Map k -> [k, right, middle], state, over, overAt}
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
  frames: { deltas: [], draw: [], x: [] },
  flashUntil: 0,
  messages: 0,
};

const renderer = new Renderer(ui.canvas);

function setPhase(phase) {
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

function showBanner(text, kind = "error", ms = 0) {
  clearTimeout(app.bannerTimer);
  ui.bannerText.textContent = text;
  ui.banner.dataset.kind = kind;
  ui.banner.hidden = false;
  if (ms > 0) app.bannerTimer = setTimeout(hideBanner, ms);
}

function hideBanner() {
  clearTimeout(app.bannerTimer);
  ui.banner.hidden = true;
}

function setConn(state, text) {
  ui.conn.dataset.state = state;
  ui.connText.textContent = text;
}

function updateCounts() {
  ui.recorded.textContent = String(app.counts.recorded);
  ui.succeeded.textContent = String(app.counts.succeeded);
}

function countEpisode(episodeId, success) {
  if (app.episodesSeen.has(episodeId)) return;
  app.episodesSeen.add(episodeId);
  app.counts.recorded += 1;
  if (success) app.counts.succeeded += 1;
  updateCounts();
}

// --- the session and the socket ----------------------------------------------------------------------------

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

function words(code, message) {
  return ERROR_WORDS[code] || `The server says: ${message || code}`;
}

async function createSession(player) {
  const res = await fetch("/api/sessions", {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ player, source: "human" }),
  });
  let body = null;
  try {
    body = await res.json();
  } catch {
    body = null;
  }
  if (res.status !== 201) {
    const err = body && body.error ? body.error : { code: `http_${res.status}`, message: res.statusText };
    throw Object.assign(new Error(err.message), { code: err.code });
  }
  return body;
}

function socketUrl() {
  const proto = location.protocol === "https:" ? "wss:" : "ws:";
  const s = app.session;
  const q = `session=${encodeURIComponent(s.session_id)}&token=${encodeURIComponent(s.token)}`;
  return `${proto}//${location.host}/api/play?${q}`;
}

function send(msg) {
  if (!app.ws || !app.wsOpen) return false;
  app.ws.send(JSON.stringify(msg));
  app.messages += 1;
  return true;
}

function connect() {
  clearTimeout(app.reconnectTimer);
  if (app.phase !== "disconnected") setPhase("connecting");
  setConn("connecting", "connecting");
  const ws = new WebSocket(socketUrl());
  app.ws = ws;
  ws.onopen = () => {
    app.wsOpen = true;
  };
  ws.onmessage = (ev) => {
    if (app.ws !== ws) return;
    let msg;
    try {
      msg = JSON.parse(ev.data);
    } catch {
      return;
    }
    onMessage(msg, performance.now());
  };
  ws.onclose = (ev) => {
    if (app.ws !== ws) return;
    onClose(ev);
  };
}

function onClose(ev) {
  app.ws = null;
  app.wsOpen = false;
  clearInterval(app.pingTimer);
  app.pings.clear();
  const reason = ev.reason || "";
  if (ev.code === 4401 || ev.code === 4403) {
    app.session = null;
    app.game = null;
    setConn("offline", "offline");
    setPhase("name");
    ui.submit.disabled = false;
    ui.nameError.textContent = words(reason || "invalid_token");
    return;
  }
  if (app.game && !app.game.over) app.game.lost = true;
  setPhase("disconnected");
  setConn("offline", "offline");
  scheduleReconnect(reason === "flood" ? words("flood") : null);
}

function scheduleReconnect(prefix) {
  const base = Math.min(BACKOFF_MAX_MS, BACKOFF_FIRST_MS * 2 ** app.reconnectAttempt);
  const delay = Math.round(base * (0.8 + 0.4 * Math.random()));
  app.reconnectAttempt += 1;
  const secs = (delay / 1000).toFixed(1);
  const text = `Reconnecting in ${secs} s (attempt ${app.reconnectAttempt})…`;
  ui.disconnectedText.textContent = text;
  if (prefix) showBanner(prefix);
  else hideBanner(); // the "Connection lost" card says it
  app.reconnectTimer = setTimeout(connect, delay);
}

function startPings() {
  clearInterval(app.pingTimer);
  const ping = () => {
    const id = ++app.pingId;
    app.pings.set(id, performance.now());
    if (app.pings.size > 5) app.pings.delete(app.pings.keys().next().value);
    send({ type: "ping", id });
    if (app.lastPongAt && performance.now() - app.lastPongAt > 3 * PING_EVERY_MS) {
      setConn("fair", "no answer");
    }
  };
  ping();
  app.pingTimer = setInterval(ping, PING_EVERY_MS);
}

function onMessage(msg, now) {
  switch (msg.type) {
    case "hello":
      onHello(msg);
      break;
    case "game":
      onGame(msg, now);
      break;
    case "state":
      onState(msg, now);
      break;
    case "stored":
      countEpisode(msg.episode_id, msg.success);
      break;
    case "over":
      onOver(msg, now);
      break;
    case "paused":
      break;
    case "resumed":
      if (app.game) app.buffer.offset = null;
      break;
    case "pong": {
      const sent = app.pings.get(msg.id);
      if (sent !== undefined) {
        app.pings.delete(msg.id);
        app.latencyMs = now - sent;
        app.lastPongAt = now;
        const ms = Math.round(app.latencyMs);
        setConn(ms < 120 ? "good" : "fair", `${ms} ms`);
      }
      break;
    }
    case "error": {
      const err = msg.error || {};
      app.errors.push(err);
      showBanner(words(err.code, err.message), "error", 5000);
      break;
    }
    default:
      break;
  }
}

function onHello(msg) {
  const wasDisconnected = app.phase === "disconnected";
  app.tickRate = msg.tick_rate;
  app.physics = msg.physics || DEFAULT_PHYSICS;
  setBeacons(msg.beacons);
  app.buffer = new StateBuffer(1000 / app.tickRate);
  resize();
  app.reconnectAttempt = 0;
  startPings();
  if (wasDisconnected) {
    app.reconnects += 1;
    showBanner("Back online. Your last game was saved up to the moment the connection broke.", "ok", 4000);
    reconcileLostGames();
  } else {
    hideBanner();
  }
  ui.readyNote.textContent = wasDisconnected ? "A new game starts with your first flap." : "";
  setPhase("ready");
}

/** Episodes of games cut off by a drop were stored by the server, but their acknowledgements never came. */
async function reconcileLostGames() {
  const ids = [...app.gamesInFlight];
  for (const delay of [300, 2000]) {
    await new Promise((r) => setTimeout(r, delay));
    for (const gameId of ids) {
      try {
        const res = await fetch(`/api/demonstrations?game_id=${encodeURIComponent(gameId)}&limit=500`);
        if (!res.ok) continue;
        const body = await res.json();
        for (const item of body.items) countEpisode(item.episode_id, item.success);
      } catch {
        // offline again: the next reconnect tries again
        return;
      }
    }
  }
  for (const gameId of ids) app.gamesInFlight.delete(gameId);
}

function onGame(msg, now) {
  const tubes = new Map();
  for (const t of msg.tubes) tubes.set(t[0], t);
  const state = { ...msg.state, k: 0, m: tubes.get(0)[2], f: 0 };
  app.game = { game_id: msg.game_id, seed: msg.seed, tubes, state, over: false, overAt: 0, score: 0 };
  app.gamesInFlight.add(msg.game_id);
  app.buffer = new StateBuffer(1000 / app.tickRate);
  app.buffer.reset(state, now);
  if (app.phase !== "paused") setPhase("playing");
}

function onState(msg, now) {
  const g = app.game;
  if (!g || g.over) return;
  if (msg.tube) g.tubes.set(msg.tube[0], msg.tube);
  for (const k of g.tubes.keys()) if (k < msg.k - 2) g.tubes.delete(k);
  g.state = msg;
  g.score = msg.k;
  app.buffer.push(msg, now);
  if (msg.f) app.lastFlapAt = now;
  if (msg.over) {
    g.over = true;
    g.overAt = now;
    app.flashUntil = now + 160;
  }
}

const REASONS = {
  crashed: "",
  ended: "You ended the game.",
  disconnected: "The connection broke during the game.",
  pause_timeout: "The game ended because the tab stayed hidden too long.",
  tick_limit: "You reached the longest game we record. Impressive!",
  server_stopped: "The server restarted during the game.",
};

function onOver(msg, now) {
  const g = app.game;
  if (g && g.game_id === msg.game_id) {
    g.over = true;
    g.overAt = g.overAt || now;
  }
  app.gamesInFlight.delete(msg.game_id);
  app.lastOver = msg;
  const score = msg.successes;
  app.best = Math.max(app.best, score);
  ui.overScore.textContent = String(score);
  ui.overBest.textContent = String(app.best);
  ui.overReason.textContent = REASONS[msg.reason] ?? msg.reason;
  setPhase("over");
}

// --- input -------------------------------------------------------------------------------------------------

function startGame() {
  if (!send({ type: "start" })) return;
  send({ type: "flap" }); // the key that starts the game is also its first flap
  app.lastFlapSent = performance.now();
  setPhase("starting");
}

function press() {
  const now = performance.now();
  switch (app.phase) {
    case "ready":
      startGame();
      break;
    case "over":
      if (app.game && now - app.game.overAt < RESTART_LOCK_MS) return;
      startGame();
      break;
    case "playing":
      if (!app.game || app.game.over) return;
      if (now - app.lastFlapSent < 20) return; // at most one flap per tick reaches the game anyway
      if (send({ type: "flap" })) app.lastFlapSent = now;
      break;
    case "paused":
      if (document.visibilityState === "visible") resumeAfterCountdown();
      break;
    default:
      break;
  }
}

const RESUME_COUNTDOWN = 3;
const RESUME_STEP_MS = 450;

/** Resuming in mid-flight needs a moment to find the bird again: 3, 2, 1, then the protocol's resume. */
function resumeAfterCountdown() {
  setPhase("resuming");
  let n = RESUME_COUNTDOWN;
  const step = () => {
    if (app.phase !== "resuming") return; // hidden again, dropped or ended meanwhile
    if (n === 0) {
      ui.pausedHint.textContent = "";
      if (send({ type: "resume" })) setPhase("playing");
      return;
    }
    ui.pausedHint.textContent = `Carrying on in ${n}…`;
    n -= 1;
    setTimeout(step, RESUME_STEP_MS);
  };
  step();
}

function setOverlay(on) {
  app.overlay = on;
  ui.overlayToggle.checked = on;
}

window.addEventListener("keydown", (ev) => {
  if (app.phase === "name") return;
  if (ev.target instanceof HTMLInputElement && ev.target.type !== "checkbox") return;
  if (ev.code === "Space" || ev.code === "ArrowUp" || ev.key === " ") {
    ev.preventDefault();
    if (!ev.repeat) press();
  } else if (ev.code === "KeyB") {
    setOverlay(!app.overlay);
  }
});

ui.frame.addEventListener("pointerdown", (ev) => {
  if (app.phase === "name" || ev.target.closest("form")) return;
  ev.preventDefault();
  press();
});

ui.overlayToggle.addEventListener("change", () => setOverlay(ui.overlayToggle.checked));
ui.overlayToggle.addEventListener("keydown", (ev) => {
  if (ev.code === "Space") ev.preventDefault(); // Space flaps; it must not also toggle the box
});

ui.form.addEventListener("submit", async (ev) => {
  ev.preventDefault();
  const player = ui.nameInput.value.trim();
  if (!player) {
    ui.nameError.textContent = "Please enter a name (1 to 64 characters).";
    return;
  }
  if (!ui.consent.checked) {
    ui.nameError.textContent = "Please agree to the recording to play.";
    return;
  }
  ui.nameError.textContent = "";
  ui.submit.disabled = true;
  try {
    const session = await createSession(player);
    app.session = session;
    app.counts = { recorded: 0, succeeded: 0 };
    app.episodesSeen.clear();
    app.best = 0;
    updateCounts();
    ui.player.textContent = session.player; // text, never markup
    ui.nameInput.blur();
    connect();
  } catch (err) {
    ui.nameError.textContent = err.code ? words(err.code, err.message) : "The server cannot be reached.";
  } finally {
    ui.submit.disabled = false;
  }
});

// A hidden tab cannot be played: pause the game (the protocol's `pause`); the server ends it, with its
// episode in flight stored as incomplete, if the tab stays hidden longer than its pause timeout.
document.addEventListener("visibilitychange", () => {
  if (document.visibilityState === "hidden") {
    if (app.phase === "resuming") {
      setPhase("paused"); // still paused on the server: the countdown had not finished
    } else if ((app.phase === "playing" || app.phase === "starting") && app.game && !app.game.over) {
      if (send({ type: "pause" })) {
        app.hiddenPauses += 1;
        setPhase("paused");
      }
    }
  }
});

window.addEventListener("pagehide", () => {
  if (app.game && !app.game.over) send({ type: "end" });
});

// --- layout and the frame loop -----------------------------------------------------------------------------

function resize() {
  const rect = ui.stage.getBoundingClientRect();
  const cs = getComputedStyle(ui.stage);
  let w = rect.width - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
  let h = rect.height - parseFloat(cs.paddingTop) - parseFloat(cs.paddingBottom);
  if (w / h > MAX_ASPECT) w = h * MAX_ASPECT;
  if (w / h < MIN_ASPECT) h = w / MIN_ASPECT;
  w = Math.floor(w);
  h = Math.floor(h);
  ui.frame.style.width = `${w}px`;
  ui.frame.style.height = `${h}px`;
  renderer.resize(w, h, window.devicePixelRatio || 1, app.physics);
}

new ResizeObserver(resize).observe(ui.stage);
window.addEventListener("resize", resize);

function idleBird(now) {
  return { x: (now / 1000) * app.tickRate, y: app.physics.start_y + Math.sin(now / 260) * 4, v: Math.cos(now / 260) * 0.6 };
}

function scene(now) {
  const g = app.game;
  const live = g && (app.phase === "playing" || app.phase === "paused" || app.phase === "resuming"
    || app.phase === "over"
    || app.phase === "starting" || app.phase === "disconnected");
  if (!live) {
    return { bird: idleBird(now), tubes: [], score: 0, next: null, overlay: false, dead: false, flash: 0,
      timeMs: now, showScore: false, flapAge: 1e9 };
  }
  const frozen = app.phase === "paused" || app.phase === "resuming";
  const bird = frozen ? g.state : (app.buffer.sample(now, g.over) || g.state);
  return {
    bird,
    tubes: [...g.tubes.values()],
    score: g.score,
    next: g.state.k,
    overlay: app.overlay,
    dead: g.over && now >= g.overAt,
    flash: Math.max(0, (app.flashUntil - now) / 160),
    timeMs: now,
    showScore: app.phase !== "over",
    flapAge: now - app.lastFlapAt,
    dim: frozen || app.phase === "over" || app.phase === "disconnected" ? 0.28 : 0,
  };
}

let lastFrame = null;
function frame(now) {
  const t0 = performance.now();
  const sc = scene(now);
  renderer.draw(sc);
  const t1 = performance.now();
  const f = app.frames;
  if (lastFrame !== null) {
    f.deltas.push(now - lastFrame);
    f.draw.push(t1 - t0);
    f.x.push(app.phase === "playing" ? sc.bird.x : null);
    if (f.deltas.length > FRAME_SAMPLES) {
      f.deltas.shift();
      f.draw.shift();
      f.x.shift();
    }
  }
  lastFrame = now;
  requestAnimationFrame(frame);
}

// --- hooks for tests and the curious -----------------------------------------------------------------------

window.demoshape = {
  get phase() { return app.phase; },
  get player() { return app.session ? app.session.player : null; },
  get sessionId() { return app.session ? app.session.session_id : null; },
  get gameId() { return app.game ? app.game.game_id : null; },
  get state() { return app.game ? { ...app.game.state } : null; },
  get over() { return app.game ? app.game.over : null; },
  /** The tube windows known to the page: [k, right edge, window middle], by k. */
  get tubes() { return app.game ? [...app.game.tubes.values()].sort((a, b) => a[0] - b[0]) : []; },
  get lastOver() { return app.lastOver; },
  get counts() { return { ...app.counts }; },
  get connected() { return app.wsOpen; },
  get latencyMs() { return app.latencyMs; },
  get reconnects() { return app.reconnects; },
  get hiddenPauses() { return app.hiddenPauses; },
  get errors() { return app.errors.slice(); },
  get overlay() { return app.overlay; },
  get physics() { return { ...app.physics }; },
  get canvas() { return { css: [ui.canvas.clientWidth, ui.canvas.clientHeight], px: [ui.canvas.width, ui.canvas.height] }; },
  /** rAF deltas (ms), draw times (ms) and the bird's drawn x (world units; null when not playing). */
  frames() {
    const f = app.frames;
    return { deltas: f.deltas.slice(), draw: f.draw.slice(), x: f.x.slice(), tickRate: app.tickRate };
  },
  resetFrames() { app.frames = { deltas: [], draw: [], x: [] }; lastFrame = null; },
  /** Sends a raw protocol message, as a player could from the console (the tests use it for errors). */
  send(msg) { return send(msg); },
  setOverlay,
};

setPhase("name");
updateCounts();
resize();
requestAnimationFrame(frame);
ui.nameInput.focus();
