// The demoshape game page: sends key presses over the play socket (server/play/, docs/protocol.md) and draws
// what the server says. The server simulates the game; this page never decides what happened.
//
// The page's modules, by concern: clock.js (tick timing, interpolation between ticks), socket.js (the session,
// the connection, pings, reconnecting), phases.js (the game's phases and what the server's messages and the
// player's key do to them), input.js (keys, touch, the name form, visibility), draw.js (layout and the frame
// loop; render.js draws), page.js (the shared state, the elements, the banner and counts). This one wires them.
// Counts: "recorded"/"succeeded" come from the server's `stored` acknowledgements; after a drop, the episodes
//   of the cut game (stored by the server, never acknowledged) are read from GET /api/demonstrations?game_id=.
// Test hooks: window.demoshape (phase, state, tubes, counts, lastOver, frames(), resetFrames(), send(), ...).

import { resetFrames, startDrawing } from "./draw.js";
import { installInput, setOverlay } from "./input.js";
import { app, setPhase, ui, updateCounts } from "./page.js";
import { onClose, onMessage } from "./phases.js";
import { connect, onSocket, send } from "./socket.js";

onSocket({ message: (msg, now) => { onMessage(msg, now); emitEvent(msg); }, close: onClose });
installInput();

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
  resetFrames,
  /** Sends a raw protocol message, as a player could from the console (the tests use it for errors). */
  send(msg) { return send(msg); },
  setOverlay,
};

setPhase("name");
updateCounts();
startDrawing();
if (!document.body.dataset.study) ui.nameInput.focus();

// --- study mode (web/study.js) ---------------------------------------------------------------------------------

/** `demoshape:stored` / `demoshape:over` window events carry the server's frame: the study page refreshes its
 * progress (counted by the server) when an episode is stored or a game ends. */
function emitEvent(msg) {
  if (msg.type === "stored" || msg.type === "over") {
    window.dispatchEvent(new CustomEvent(`demoshape:${msg.type}`, { detail: msg }));
  }
}

/** Plays with a session made elsewhere (a study participant's), instead of the typed-name form. */
export function playWithSession(session) {
  app.session = session;
  app.counts = { recorded: 0, succeeded: 0 };
  app.episodesSeen.clear();
  app.best = 0;
  updateCounts();
  ui.player.textContent = session.player; // text, never markup
  connect();
}
