// The episode player's model: a stored game (GET /api/dashboard/games/{id}/replay) replayed from its seed's
// tubes and its flap ticks with the page's own physics (../physics.js), every stored state compared with the
// replayed one bit for bit, and the per-tick view the player shows. No DOM here (it runs under Node too).

import { replay, rightEdge } from "../physics.js";

export const FIELDS = ["t", "x", "y", "v", "flap", "dx", "dy"];
const SIGNAL_BIAS = 0.1; // demoshape.core.agent_space.SIGNAL_BIAS: a reading is 1 / ((dist / unit)^2 + 0.1)

/** The five beacon readings of a counting state (dx, dy), as demoshape.core.agent_space.AgentSpace.readings. */
export function readings(dx, dy, beacons, unit = 1) {
  return beacons.map(([bx, by]) => {
    const ex = (dx - bx) / unit;
    const ey = (dy - by) / unit;
    return 1 / (ex ** 2 + ey ** 2 + SIGNAL_BIAS);
  });
}

const same = (a, b) => Object.is(a, b);

function stateOf(e, i) {
  const s = { episode: e.index };
  for (const f of FIELDS) s[f] = e.trajectory ? e.trajectory[f][i] : e[f][i];
  return s;
}

/** Every stored value that differs from the replay: [{tick, episode, field, stored, replayed}]. */
export function compare(stored, replayed, limit) {
  const out = [];
  const byIndex = new Map(replayed.map((e) => [e.index, e]));
  for (const e of stored) {
    const r = byIndex.get(e.index);
    const t0 = e.trajectory.t[0];
    if (t0 > limit) continue; // beyond what could be replayed (a missing tube): not a disagreement
    if (!r) {
      out.push({ tick: t0, episode: e.index, field: "episode", stored: "stored", replayed: "missing" });
      continue;
    }
    for (const f of ["success", "complete"]) {
      if (e[f] !== r[f] && r.t[r.t.length - 1] < limit) {
        out.push({ tick: t0, episode: e.index, field: f, stored: e[f], replayed: r[f] });
      }
    }
    const n = Math.max(e.length, r.t.length);
    for (let i = 0; i < n; i++) {
      const tick = i < e.length ? e.trajectory.t[i] : r.t[i];
      if (tick > limit) break;
      for (const f of FIELDS) {
        const a = i < e.length ? e.trajectory[f][i] : undefined;
        const b = i < r.t.length ? r[f][i] : undefined;
        if (!same(a, b)) out.push({ tick, episode: e.index, field: f, stored: a, replayed: b });
      }
    }
  }
  out.sort((a, b) => a.tick - b.tick);
  return out;
}

/** The window middles of tubes 0, 1, ... as far as the stored episodes give them without a gap. */
function middles(doc) {
  const byIndex = new Map(doc.episodes.map((e) => [e.index, e.window_middle]));
  const out = [];
  while (byIndex.has(out.length)) out.push(byIndex.get(out.length));
  return out;
}

/** Replays what can be replayed: all of it, or up to the tick before a tube no stored episode gives. */
function replayAll(doc, ms) {
  try {
    return { ...replay(doc.physics, ms, doc.flap_ticks, doc.n_ticks), limit: doc.n_ticks, note: "" };
  } catch (err) {
    const known = doc.episodes.filter((e) => e.index < ms.length);
    const why = `${err.message} (no stored episode gives it)`;
    if (!known.length) return { episodes: [], limit: -1, note: `cannot replay this game: ${why}` };
    const last = known[known.length - 1].trajectory.t;
    const limit = Math.max(0, last[last.length - 1] - 1);
    const r = replay(doc.physics, ms, doc.flap_ticks.filter((t) => t < limit), limit);
    return { ...r, limit, note: `replayed up to tick ${limit} only: ${why}` };
  }
}

/** A stored game ready to play: per tick the replayed and the stored state, the tubes, flaps, mismatches. */
export function buildGame(doc) {
  const ms = middles(doc);
  const r = replayAll(doc, ms);
  const replayedTicks = [];
  for (const e of r.episodes) for (let i = 0; i < e.t.length; i++) replayedTicks[e.t[i]] = stateOf(e, i);
  const storedTicks = [];
  const episodes = [...doc.episodes].sort((a, b) => a.index - b.index);
  for (const e of episodes) for (let i = 0; i < e.length; i++) storedTicks[e.trajectory.t[i]] = stateOf(e, i);
  const lastTick = Math.max(replayedTicks.length, storedTicks.length) - 1;
  const crashed = doc.status === "over" && doc.end_reason === "crashed";
  return {
    doc,
    episodes,
    replayed: replayedTicks,
    stored: storedTicks,
    lastTick,
    limit: r.limit,
    note: r.note,
    crashed,
    flaps: new Set(doc.flap_ticks),
    tubes: ms.map((m, k) => [k, rightEdge(k, doc.physics), m]),
    mismatches: compare(episodes, r.episodes, r.limit),
  };
}

/** The bird between two ticks (the player's playback at fractional positions), from the replayed states. */
export function birdAt(game, pos) {
  const i = Math.max(0, Math.min(game.lastTick, Math.floor(pos)));
  const a = game.replayed[i] || game.stored[i];
  const b = game.replayed[i + 1] || game.stored[i + 1];
  if (!a) return null;
  if (!b || pos <= i) return { x: a.x, y: a.y, v: a.v };
  const f = pos - i;
  return { x: a.x + (b.x - a.x) * f, y: a.y + (b.y - a.y) * f, v: a.v + (b.v - a.v) * f };
}

/** The episode a tick belongs to (the later one on a passing state) and the successes before it. */
export function episodeAt(game, tick) {
  let found = game.episodes[0] || null;
  for (const e of game.episodes) if (e.trajectory.t[0] <= tick) found = e;
  const score = game.episodes.filter((e) => e.success && e.trajectory.t[e.length - 1] <= tick).length;
  return { episode: found, score };
}
