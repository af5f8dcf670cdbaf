// Layout and the frame loop: the canvas fitted to the stage at devicePixelRatio, and on every display frame
// the scene of the phase (the idle bird before a game; the game's tubes and its predicted bird at the page's
// clock, during one) handed to the renderer. Frame times and the drawn bird are kept for the tests.

import { app, ui } from "./page.js";
import { clockTick, sendStats } from "./phases.js";
import { MAX_ASPECT, MIN_ASPECT, Renderer } from "./render.js";

const FRAME_SAMPLES = 3000;

const renderer = new Renderer(ui.canvas);

export function resize() {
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
  const frozen = app.phase === "paused" || app.phase === "resuming" || app.phase === "disconnected";
  const pred = g.pred;
  let bird = pred.lastDrawn || g.state;
  if (!frozen && !g.over && !g.ending) {
    // The display runs one tick ahead of the clock: a flap stamped at tick n changes the bird's height from
    // state n + 2 on (y moves with the old v first), so drawing between states n + 1 and n + 2 shows it rise
    // in the very next frame.
    bird = pred.drawn(clockTick(now), now);
  }
  if (bird.dead && !g.deadAt) {
    g.deadAt = now; // the predicted crash: shown now, final once the server's `over` comes
    app.flashUntil = now + 160;
    sendStats(g);
  }
  return {
    bird,
    tubes: [...g.tubes.values()],
    score: pred.tube,
    next: pred.tube,
    overlay: app.overlay,
    dead: Boolean(bird.dead) || (g.over && now >= g.overAt),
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
    const playing = app.phase === "playing" && !sc.dead; // a dead bird waits for the server's over
    f.x.push(playing ? sc.bird.x : null);
    f.y.push(playing ? sc.bird.y : null);
    f.t.push(playing ? now : null);
    f.blend.push(playing ? sc.bird.blend || 0 : null);
    if (f.deltas.length > FRAME_SAMPLES) {
      f.deltas.shift();
      f.draw.shift();
      f.x.shift();
      f.y.shift();
      f.t.shift();
      f.blend.shift();
    }
  }
  lastFrame = now;
  requestAnimationFrame(frame);
}

export function resetFrames() {
  app.frames = { deltas: [], draw: [], x: [], y: [], t: [], blend: [] };
  lastFrame = null;
}

/** Follows the stage's size and draws on every display frame from now on. */
export function startDrawing() {
  new ResizeObserver(resize).observe(ui.stage);
  window.addEventListener("resize", resize);
  resize();
  requestAnimationFrame(frame);
}
