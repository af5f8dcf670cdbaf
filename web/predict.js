// Client-side prediction with reconciliation (docs/protocol.md, "Stamped flaps"): the page runs the game's own
// physics (physics.js, bit for bit flappy.py) ahead of the server's states, applies the player's flap at once at
// the tick it stamps, and checks every server state that already includes all its flaps against its own
// simulation at the same tick. A difference is a misprediction: the simulation restarts from the server's state
// (the authority) with the flaps still in flight, and the drawn bird glides to the corrected path over a few
// frames instead of jumping. Knows nothing of sockets, phases or drawing.

import { Sim } from "./physics.js";

const BLEND_MS = 120; // a correction fades over ~7 frames at 60 Hz
const KEEP_TICKS = 256; // predicted states kept behind the newest (the window is 12 ticks)

export class Prediction {
  /** `game`: the server's `game` frame; `startFlap`: the key that started the game also flapped at tick 0. */
  constructor(physics, game, startFlap) {
    this.physics = physics;
    this.tubes = new Map();
    for (const t of game.tubes) this.tubes.set(t[0], t);
    const s = game.state;
    this.sim = new Sim(physics, game.tubes, s, 0);
    this.hist = new Map([[s.t, { t: s.t, x: s.x, y: s.y, v: s.v, k: 0, over: null }]]);
    this.stamps = startFlap ? [0] : []; // the ticks this page flapped at, increasing
    this.flaps = new Set(this.stamps);
    this.acked = 0; // how many of the stamps the server has acknowledged (a state's `a`)
    this.crashAt = null; // the predicted crash's tick
    this.mispredictions = 0;
    this.corrections = 0;
    this.confirmed = 0;
    this.blend = null; // {dy, start}
    this.lastCorrection = null; // {t: the server state's tick, dy: the drawn height's correction}
    this.lastDrawn = null;
    this.lastDrawnAt = 0;
  }

  knowTube(tube) {
    this.tubes.set(tube[0], tube);
    this.sim.knowTube(tube);
  }

  /** Predicts up to tick `target` (or the crash, or the edge of the known tubes). */
  advance(target) {
    const sim = this.sim;
    while (sim.t < target && !sim.over && sim.hasTube(sim.tube)) {
      const r = sim.tick(this.flaps.has(sim.t));
      this.hist.set(r.t, r);
      if (r.over) this.crashAt = r.t;
    }
    const old = sim.t - KEEP_TICKS;
    if (this.hist.size > KEEP_TICKS + 64) for (const t of this.hist.keys()) if (t < old) this.hist.delete(t);
  }

  /** The simulation restarts from `state` (a predicted or a server state) at its tick. */
  rebase(state) {
    this.sim = new Sim(this.physics, [...this.tubes.values()], state, state.k);
    if (state.over) this.sim.over = true;
    for (const t of this.hist.keys()) if (t > state.t) this.hist.delete(t);
    this.hist.set(state.t, { t: state.t, x: state.x, y: state.y, v: state.v, k: state.k, over: state.over || null });
    this.crashAt = state.over ? state.t : null;
  }

  /** The player pressed at tick `n` (the page's clock): applies the flap there; the stamp to send, or null. */
  flap(n) {
    const last = this.stamps.length ? this.stamps[this.stamps.length - 1] : -1;
    if (n <= last || (this.crashAt !== null && n >= this.crashAt)) return null; // one flap per tick; dead
    if (this.sim.t < n) this.advance(n);
    const at = this.hist.get(n);
    if (!at || at.over) return null;
    const target = Math.max(this.sim.t, n + 2);
    this.stamps.push(n);
    this.flaps.add(n);
    this.rebase(at);
    this.advance(target);
    return n;
  }

  /**
   * A server state: "stale" (sent before the server had all our flaps before it), "confirmed" (equal, bit for
   * bit, to our prediction at its tick) or "corrected" (a misprediction: we follow the server from there).
   */
  onServerState(msg, nowMs) {
    while (this.acked < this.stamps.length && this.stamps[this.acked] <= msg.a) this.acked += 1;
    const pendingStamp = this.stamps[this.acked]; // our oldest flap the server has not seen yet
    if (pendingStamp !== undefined && pendingStamp < msg.t) return "stale";
    const target = Math.max(this.sim.t, msg.t);
    if (this.sim.t < msg.t) this.advance(msg.t);
    const mine = this.hist.get(msg.t);
    if (mine && mine.x === msg.x && mine.y === msg.y && mine.v === msg.v && !mine.over === !msg.over) {
      this.confirmed += 1;
      return "confirmed";
    }
    this.mispredictions += 1;
    const before = this.lastDrawn;
    this.rebase({ t: msg.t, x: msg.x, y: msg.y, v: msg.v, k: msg.k, over: msg.over || null });
    this.advance(target);
    if (before) {
      const after = this.drawnAt(before.t, nowMs, false);
      const dy = before.y - after.y;
      if (Math.abs(dy) > 1e-9) {
        this.corrections += 1;
        this.blend = { dy, start: nowMs };
        this.lastCorrection = { t: msg.t, dy };
      }
    }
    return "corrected";
  }

  /** The bird at the (fractional) tick `d`: interpolated between predicted states; frozen at the crash. */
  drawnAt(d, nowMs, blend = true) {
    let i = Math.floor(d);
    this.advance(i + 1);
    if (this.crashAt !== null && i >= this.crashAt) {
      const c = this.hist.get(this.crashAt);
      return { t: c.t, x: c.x, y: c.y, v: c.v, dead: true };
    }
    let a = this.hist.get(i);
    while (!a && i > this.sim.t) a = this.hist.get(--i); // beyond the known tubes: wait at the edge
    if (!a) a = this.sim.state;
    const b = this.hist.get(i + 1);
    const f = b ? Math.min(1, Math.max(0, d - i)) : 0;
    const out = b
      ? { t: i + f, x: a.x + (b.x - a.x) * f, y: a.y + (b.y - a.y) * f, v: a.v + (b.v - a.v) * f, dead: false }
      : { t: a.t, x: a.x, y: a.y, v: a.v, dead: false };
    out.blend = 0; // how far the drawn bird still is from the corrected path (fading to 0)
    if (blend && this.blend) {
      const left = Math.min(1, 1 - (nowMs - this.blend.start) / BLEND_MS); // a frame's time may precede it
      if (left > 0) {
        out.blend = this.blend.dy * left;
        out.y += out.blend;
      } else this.blend = null;
    }
    return out;
  }

  /** What the page draws now, given its clock's tick `c` (the display runs one tick ahead: see phases.js). */
  drawn(c, nowMs) {
    const out = this.drawnAt(c + 1, nowMs);
    this.lastDrawn = out;
    this.lastDrawnAt = nowMs;
    return out;
  }

  /** The next tube's index as predicted (the score). */
  get tube() {
    return this.sim.tube;
  }

  counts() {
    return {
      mispredictions: this.mispredictions,
      corrections: this.corrections,
      confirmed: this.confirmed,
      flaps: this.stamps.length,
    };
  }
}
