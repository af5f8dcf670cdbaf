// The game's physics in the page, bit for bit what demoshape/core/flappy.py computes: the same float64
// operations in the same order (step, collides, Game.tick's episode cutting, the counting state). The server
// stays the authority; this module lets the page predict its own flaps and lets the episode player replay a
// stored game from seed + inputs. Tubes are GIVEN (the server sends them; stored episodes carry window_middle):
// numpy's PCG64 draw is not reproduced here. No dependencies: runs in the page and under Node >= 18.
//
// Python ints in the physics (first_tube, tube_spacing, tube_width) are exact in a double up to 2^53, so int
// and float arithmetic agree with Python's for every game a person can play.

// The x of tube k's right edge, where episode k ends.
export function rightEdge(k, p) {
  return p.first_tube + k * p.tube_spacing;
}

// Eq. 12, the pure transition: a flap replaces gravity's change of v on this tick.
export function step(s, flap, p) {
  const v = flap ? p.flap_velocity : s.v + p.gravity;
  return { t: s.t + 1, x: s.x + 1.0, y: s.y + s.v, v };
}

// The bird at tick 0: at start_y, not moving.
export function startState(p) {
  return { t: 0, x: 0.0, y: p.start_y, v: 0.0 };
}

// Whether the bird touches the floor, the ceiling or the tube with this right edge and window middle.
export function collides(s, right, middle, p) {
  const r = p.bird_radius;
  if (s.y - r <= 0.0 || s.y + r >= p.height) return true;
  if (right - p.tube_width - r <= s.x && s.x <= right) {
    return Math.abs(s.y - middle) > p.window / 2 - r;
  }
  return false;
}

// One game in progress, fed one flap bit per tick, cutting episodes exactly as flappy.Game does.
export class Sim {
  // tubes: iterable of [k, right_edge, window_middle] (the `game` frame's `tubes`, or stored episodes').
  constructor(physics, tubes = [], state = startState(physics), tube = 0) {
    this.physics = physics;
    this.middles = new Map();
    for (const t of tubes) this.knowTube(t);
    this.state = { t: state.t, x: state.x, y: state.y, v: state.v };
    this.tube = tube;
    this.over = false;
  }

  get t() {
    return this.state.t;
  }

  // Add a tube (idempotent); the right edge is derived from the physics, as in Python.
  knowTube([k, , middle]) {
    if (!this.middles.has(k)) this.middles.set(k, middle);
  }

  hasTube(k) {
    return this.middles.has(k);
  }

  // Window middle of tube k; an unknown tube is an error (the caller must have been sent it).
  middle(k) {
    const m = this.middles.get(k);
    if (m === undefined) throw new Error(`tube ${k} is not known`);
    return m;
  }

  // (dx, dy) of s relative to tube k (default: the current tube), as Game.counting_state.
  counting(s = this.state, k = this.tube) {
    return [rightEdge(k, this.physics) - s.x, s.y - this.middle(k)];
  }

  // Advance one tick; the fields mirror the server's `state` frame (f: 0/1, ep: [index, success] | null,
  // over: "crashed" | null). `prev` (additive): the tube the tick started in, whose episode `ep` finished.
  tick(flap) {
    if (this.over) throw new Error("the game is over");
    const p = this.physics;
    const prev = this.tube;
    const s = step(this.state, flap, p);
    this.state = s;
    const right = rightEdge(prev, p);
    let ep = null;
    let over = null;
    if (collides(s, right, this.middle(prev), p)) {
      ep = [prev, false];
      over = "crashed";
      this.over = true;
    } else if (s.x >= right) {
      ep = [prev, true];
      this.tube = prev + 1;
    }
    const k = this.tube;
    return { t: s.t, x: s.x, y: s.y, v: s.v, k, m: this.middle(k), f: flap ? 1 : 0, ep, over, prev };
  }

  // An independent copy (for prediction / re-simulation); tubes are shared by value.
  clone() {
    const c = new Sim(this.physics, [], this.state, this.tube);
    c.middles = new Map(this.middles);
    c.over = this.over;
    return c;
  }
}

// Rebuild a game from its inputs, as flappy.replay does: episodes with the per-tick arrays t, x, y, v, flap,
// dx, dy, and index, success, complete, window_middle. `middles[k]` is tube k's window middle; nTicks cuts
// the game (a disconnect, a tick cap) and leaves its last episode incomplete.
export function replay(physics, middles, flapTicks, nTicks = null) {
  const flaps = new Set(flapTicks);
  const sim = new Sim(
    physics,
    middles.map((m, k) => [k, rightEdge(k, physics), m]),
  );
  const episodes = [];
  const newEpisode = (k) => ({
    index: k, success: false, complete: true, window_middle: sim.middle(k),
    t: [], x: [], y: [], v: [], flap: [], dx: [], dy: [],
  });
  const record = (e, s, k) => {
    const [dx, dy] = sim.counting(s, k);
    e.t.push(s.t); e.x.push(s.x); e.y.push(s.y); e.v.push(s.v); e.flap.push(0); e.dx.push(dx); e.dy.push(dy);
  };
  let cur = newEpisode(0);
  record(cur, sim.state, 0);
  let limit = nTicks;
  if (limit === null) limit = flapTicks.reduce((a, b) => Math.max(a, b), 0) + 100000;
  while (!sim.over && sim.t < limit) {
    const flap = flaps.has(sim.t);
    if (flap) cur.flap[cur.flap.length - 1] = 1;
    const r = sim.tick(flap);
    record(cur, sim.state, r.prev);
    if (r.ep !== null) {
      cur.success = r.ep[1];
      episodes.push(cur);
      if (r.over === null) {
        cur = newEpisode(r.k);
        record(cur, sim.state, r.k);
      }
    }
  }
  if (!sim.over) {
    cur.complete = false;
    episodes.push(cur);
  }
  return { episodes, state: sim.state, over: sim.over };
}
