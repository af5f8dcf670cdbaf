// The game's phases and what moves the page between them: the server's messages (hello, game, state, over...),
// a closed socket, and the player's one key (press). The server decides what happened; this module only
// follows it, and guards the key: the restart lock after a crash, the countdown before a resume.
//
// name -> connecting -> ready -(Space: start + flap)-> starting -> playing -> over -(Space)-> starting
//   playing -(tab hidden: `pause`)-> paused -(Space: 3-2-1, then `resume`)-> resuming -> playing; the server
//   ends a game paused longer than its pause timeout (its episode in flight is stored incomplete, unsuccessful).
//   Any phase -(socket closed)-> disconnected -(backoff 0.5 s, 1 s, 2 s ... 10 s)-> ready (a new game).

import { StateBuffer } from "./clock.js";
import { resize } from "./draw.js";
import { app, countEpisode, DEFAULT_PHYSICS, hideBanner, setConn, setPhase, showBanner, ui, words } from "./page.js";
import { setBeacons } from "./render.js";
import { scheduleReconnect, send, startPings } from "./socket.js";

const RESTART_LOCK_MS = 600; // after a crash, keys mashed in panic do not start the next game at once
// The lock runs from the later of the crash and the Game over card: on a slow machine or network the card can
// come more than the lock after the crash, and a key pressed as it appears would otherwise start a game.
const RESUME_COUNTDOWN = 3;
const RESUME_STEP_MS = 450;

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
  app.restartAfter = Math.max(g && g.game_id === msg.game_id ? g.overAt : 0, now) + RESTART_LOCK_MS;
  app.gamesInFlight.delete(msg.game_id);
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
  send({ type: "flap" }); // the key that starts the game is also its first flap
  app.lastFlapSent = performance.now();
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
