// The clock between the server's ticks and this page: states arrive at the tick rate, with the network's
// jitter. The page's own clock (tickAt) follows their earliest arrivals, drifting gently, so it neither runs
// away from the server's nor jumps with the jitter; the predicted bird is drawn from it (predict.js). Without
// a prediction the bird is drawn a little behind the newest tick, interpolated between ticks (sample).
// Knows nothing of sockets or phases.

/**
 * Recent states by tick, and a mapping from tick to local time that follows the earliest arrivals (a
 * min-filter that drifts up slowly), so that drawing a little behind the newest tick interpolates smoothly
 * whatever the network's jitter.
 */
export class StateBuffer {
  constructor(period) {
    this.period = period;
    this.states = [];
    this.offset = null;
    this.jitter = 0;
    this.smooth = null; // the page's clock (fractional ticks) at local time smoothAt
    this.smoothAt = 0;
  }

  reset(state, nowMs) {
    this.smooth = null;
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

  /** Where the states' arrivals put the page's clock at local time `nowMs` (fractional ticks); null before
   *  the first state. It moves in small steps as arrivals come earlier or later: see `clock`. */
  tickAt(nowMs) {
    return this.offset === null ? null : (nowMs - this.offset) / this.period;
  }

  /**
   * The page's clock as drawn and as stamped: it runs at the tick rate and is steered toward `tickAt` by at
   * most 10 % of its rate (a few hundredths of a tick per frame), so the bird never stutters when an arrival
   * moves the estimate; a gap of more than 3 ticks (a stall, a resume) is crossed at once.
   */
  clock(nowMs) {
    const target = this.tickAt(nowMs);
    if (target === null) {
      this.smooth = null;
      return null;
    }
    if (this.smooth === null || this.smooth === undefined) return this._snap(target, nowMs);
    const dt = (nowMs - this.smoothAt) / this.period;
    if (dt <= 0) return this.smooth; // the same frame, or a timestamp from before it
    const free = this.smooth + dt;
    if (Math.abs(target - free) > 3) return this._snap(target, nowMs);
    const steer = Math.max(-0.1 * dt, Math.min(0.1 * dt, 0.25 * (target - free)));
    this.smooth = free + steer;
    this.smoothAt = nowMs;
    return this.smooth;
  }

  _snap(target, nowMs) {
    this.smooth = target;
    this.smoothAt = nowMs;
    return target;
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
