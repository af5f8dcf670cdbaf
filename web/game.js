// The demoshape game page: sends key presses over the play socket (server/play/, docs/protocol.md), each
// stamped with the tick it was pressed at, and draws its own prediction of the game (physics.js, bit for bit
// the server's), which the server's states confirm or correct. The server decides what happened.
//
// The page's modules, by concern: clock.js (the page's clock against the server's ticks), predict.js (the
// prediction and its reconciliation, on physics.js), socket.js (the session,
// the connection, pings, reconnecting), phases.js (the game's phases and what the server's messages and the
// player's key do to them), input.js (keys, touch, the name form, visibility), draw.js (layout and the frame
// loop; render.js draws), page.js (the shared state, the elements, the banner and counts). This one wires them.
// Counts: "recorded"/"succeeded" come from the server's `stored` acknowledgements; after a drop, the episodes
//   of the cut game (stored by the server, never acknowledged) are read from GET /api/demonstrations?game_id=.
// Test hooks: window.demoshape (phase, state, tubes, counts, lastOver, frames(), resetFrames(), send(), ...;
//   the prediction: mispredictions, corrections, confirmed, predicted, drawn, stamps, clock).

import { resetFrames, startDrawing } from "./draw.js";
import { installInput, setOverlay } from "./input.js";
import { app, setPhase, ui, updateCounts } from "./page.js";
import { endMessage, onClose, onMessage, STAMP_LEAD } from "./phases.js";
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
  /** Server states that differed from the page's prediction at their tick (each one corrected). */
  get mispredictions() { return app.game ? app.game.pred.mispredictions : 0; },
  /** Corrections that moved the drawn bird (blended over a few frames). */
  get corrections() { return app.game ? app.game.pred.corrections : 0; },
  /** Server states equal, bit for bit, to the prediction at their tick. */
  get confirmed() { return app.game ? app.game.pred.confirmed : 0; },
  /** The newest predicted state, the bird drawn in the last frame, the ticks this page flapped at. */
  get predicted() { return app.game ? { ...app.game.pred.sim.state, k: app.game.pred.tube } : null; },
  get drawn() { return app.game && app.game.pred.lastDrawn ? { ...app.game.pred.lastDrawn } : null; },
  get stamps() { return app.game ? app.game.pred.stamps.slice() : []; },
  get lastCorrection() { return app.game ? app.game.pred.lastCorrection : null; },
  get predictedCrash() { return app.game ? app.game.pred.crashAt : null; },
  /** The page's clock (fractional ticks) now. */
  get clock() { return app.buffer.clock(performance.now()); },
  get quietErrors() { return app.quietErrors; },
  /** How a press maps to a tick: "now" (rises in the next frame) or "seen" (?stamp=seen: stored == drawn). */
  get stampMode() { return STAMP_LEAD ? "seen" : "now"; },
  get canvas() { return { css: [ui.canvas.clientWidth, ui.canvas.clientHeight], px: [ui.canvas.width, ui.canvas.height] }; },
  /** rAF deltas (ms), draw times (ms), the bird's drawn x and y (world units; null when not playing), the
   *  frame's time (ms) and the correction still blended into its y. */
  frames() {
    const f = app.frames;
    return { deltas: f.deltas.slice(), draw: f.draw.slice(), x: f.x.slice(), y: f.y.slice(), t: f.t.slice(),
      blend: f.blend.slice(), tickRate: app.tickRate };
  },
  resetFrames,
  /** Sends a raw protocol message, as a player could from the console (the tests use it for errors); an
   *  unstamped `end` is stamped with the tick drawn last, as the page's own end is (phases.js' endMessage). */
  send(msg) { return send(msg && msg.type === "end" && msg.t === undefined ? endMessage() : msg); },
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
