// The game's phases and what moves the page between them: the server's messages (hello, game, state, over...),
// a closed socket, and the player's one key (press). The server decides what happened; the page predicts it
// (predict.js: its flaps show at once, the server's states confirm or correct them) and guards the key: the
// restart lock after a crash, the countdown before a resume.
//
// name -> connecting -> ready -(Space: start + flap)-> starting -> playing -> over -(Space)-> starting
//   playing -(tab hidden: `pause`)-> paused -(Space: 3-2-1, then `resume`)-> resuming -> playing; the server
//   ends a game paused longer than its pause timeout (its episode in flight is stored incomplete, unsuccessful).
//   Any phase -(socket closed)-> disconnected -(backoff 0.5 s, 1 s, 2 s ... 10 s)-> ready (a new game).

import { StateBuffer } from "./clock.js";
import { resize } from "./draw.js";
import { app, countEpisode, DEFAULT_PHYSICS, hideBanner, setConn, setPhase, showBanner, ui, words } from "./page.js";
import { Prediction } from "./predict.js";
import { setBeacons } from "./render.js";
import { scheduleReconnect, send, startPings } from "./socket.js";

const RESTART_LOCK_MS = 600; // after a crash, keys mashed in panic do not start the next game at once
// The lock runs from the later of the crash and the Game over card: on a slow machine or network the card can
// come more than the lock after the crash, and a key pressed as it appears would otherwise start a game.
const RESUME_COUNTDOWN = 3;
const RESUME_STEP_MS = 450;
// Races of a predicting page with the server, harmless and expected: no banner (docs/protocol.md).
const QUIET = new Set(["flap_ignored", "flap_in_future", "flap_out_of_order", "wrong_game"]);
// How a key press maps to a tick (see press): 0 = at once (the default), 1 = exactly as drawn (?stamp=seen).
export const STAMP_LEAD = new URLSearchParams(location.search).get("stamp") === "seen" ? 1 : 0;

// --- the server's messages ----------------------------------------------------------------------------------

export function onMessage(msg, now) {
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
    case "error": {
      const err = msg.error || {};
      app.errors.push(err);
      if (QUIET.has(err.code)) app.quietErrors += 1;
      else showBanner(words(err.code, err.message), "error", 5000);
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
  app.ahead = msg.ahead ?? 2;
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
        // the player's own session only: its session token, and the session named (docs/server.md)
        const s = app.session;
        const q = `game_id=${encodeURIComponent(gameId)}&session=${encodeURIComponent(s.session_id)}&limit=500`;
        const res = await fetch(`/api/demonstrations?${q}`, { headers: { Authorization: `Bearer ${s.token}` } });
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
  const state = { ...msg.state, k: 0, m: tubes.get(0)[2], f: 0, a: -1 };
  const pred = new Prediction(app.physics, msg, app.startFlap);
  app.startFlap = false;
  app.game = { game_id: msg.game_id, seed: msg.seed, tubes, state, over: false, overAt: 0, score: 0, pred,
    deadAt: 0, statsSent: "" };
  app.gamesInFlight.add(msg.game_id);
  app.buffer = new StateBuffer(1000 / app.tickRate);
  app.buffer.reset(state, now);
  if (app.phase !== "paused") setPhase("playing");
}

function onState(msg, now) {
  const g = app.game;
  if (!g || g.over) return;
  if (msg.tube) {
    g.tubes.set(msg.tube[0], msg.tube);
    g.pred.knowTube(msg.tube);
  }
  for (const k of g.tubes.keys()) if (k < Math.min(msg.k, g.pred.tube) - 2) g.tubes.delete(k);
  g.state = msg;
  app.buffer.push(msg, now);
  if (g.pred.onServerState(msg, now) === "corrected") sendStats(g);
}

/** The page's prediction counts for this game: the server keeps the last ones in the game's metadata. */
export function sendStats(g) {
  const c = g.pred.counts();
  const key = `${c.mispredictions}/${c.corrections}/${c.flaps}`;
  if (key === g.statsSent) return;
  if (send({ type: "stats", game_id: g.game_id, mispredictions: c.mispredictions, corrections: c.corrections,
    flaps: c.flaps })) g.statsSent = key;
}

/** `end`, stamped with the tick drawn last: the server runs the game on to it, so that all that was drawn
 * is stored. The drawing stops here. */
export function endMessage() {
  const g = app.game;
  if (!g || g.over) return { type: "end" };
  g.ending = true;
  sendStats(g);
  const d = g.pred.lastDrawn;
  return d ? { type: "end", t: Math.ceil(d.t) } : { type: "end" };
}

/** The page's clock in ticks (null before the first state): the tick a key press is stamped with. */
export function clockTick(now) {
  const g = app.game;
  const c = app.buffer.clock(now);
  return c === null ? (g ? g.state.t : 0) : c;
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
    g.overAt = g.deadAt || g.overAt || now;
  }
  app.restartAfter = Math.max(g && g.game_id === msg.game_id ? g.overAt : 0, now) + RESTART_LOCK_MS;
  // a server going away sends the over, then closes before its last acknowledgements: counted over REST
  if (msg.reason !== "server_stopped") app.gamesInFlight.delete(msg.game_id);
  app.lastOver = msg;
  const score = msg.successes;
  app.best = Math.max(app.best, score);
  ui.overScore.textContent = String(score);
  ui.overBest.textContent = String(app.best);
  ui.overReason.textContent = REASONS[msg.reason] ?? msg.reason;
  setPhase("over");
}

/** The socket closed: back to the name form if the session is refused, else reconnect. */
export function onClose(ev) {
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

// --- the player's key ----------------------------------------------------------------------------------------

function startGame() {
  if (!send({ type: "start" })) return;
  send({ type: "flap", t: 0 }); // the key that starts the game is also its first flap, at tick 0
  app.startFlap = true;
  app.lastFlapSent = performance.now();
  app.lastFlapAt = app.lastFlapSent;
  setPhase("starting");
}

/** Space, ArrowUp, a click or a tap: what it does depends on the phase. */
export function press() {
  const now = performance.now();
  switch (app.phase) {
    case "ready":
      startGame();
      break;
    case "over":
      if (now < app.restartAfter) return;
      startGame();
      break;
    case "playing": {
      const g = app.game;
      if (!g || g.over || g.pred.crashAt !== null) return;
      // The bird is drawn between states c + 1 and c + 2 (c: the page's clock). Stamping c (the default) makes
      // it rise in the very next frame, but the flap is recorded a tick before the drawn position, and the
      // frames drawn since that tick began were heading for the old path (off the stored one by at most a
      // tick's worth of the change). Stamping c + 1 (?stamp=seen) records the flap at the state drawn and the
      // drawn path is exactly the stored one, but the height follows only from the next tick (the wings and the
      // tilt at once): y moves with the old v during the flap's tick. Never further ahead of the newest server
      // state than the server accepts.
      const n = Math.max(0, Math.min(Math.floor(clockTick(now)) + STAMP_LEAD, g.state.t + app.ahead));
      const stamp = g.pred.flap(n); // drawn from the next frame on; null: this tick flapped already
      if (stamp === null) return;
      app.lastFlapAt = now;
      if (send({ type: "flap", t: stamp, game_id: g.game_id })) app.lastFlapSent = now;
      break;
    }
    case "paused":
      if (document.visibilityState === "visible") resumeAfterCountdown();
      break;
    default:
      break;
  }
}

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

/** The tab was hidden: a game in play is paused (the protocol's `pause`); a countdown is cut short. */
export function onHidden() {
  if (app.phase === "resuming") {
    setPhase("paused"); // still paused on the server: the countdown had not finished
  } else if ((app.phase === "playing" || app.phase === "starting") && app.game && !app.game.over) {
    if (send({ type: "pause" })) {
      app.hiddenPauses += 1;
      setPhase("paused");
    }
  }
}
