// Installed into the game page by `demoshape bench latency` (page.add_init_script); the page's modules are not
// changed. It wraps Renderer.prototype.draw (the same module instance the page draws with) to see exactly what
// each animation frame drew, records the Space keydown events' timestamps, and runs a reactive controller that
// looks ONLY at the drawn scene (the bird as drawn, the tubes as drawn, the drawn score) and presses Space by
// dispatching a KeyboardEvent on window, the path a real key takes through input.js.
//
// window.__probe.start({games, tubes, minPlayMs, offset, seed}) starts it; window.__probe.done tells when it has played.
(() => {
  if (location.pathname !== "/" && location.pathname !== "/index.html") return;
  const probe = {
    frames: [], // [performance.now() after the draw, game id, drawn t, x, y, v]
    presses: [], // {at: keydown timeStamp, game, falling, response: ms to the first drawn rise, or null}
    games: [],
    mispredictions: {}, // game id -> the page's count (window.demoshape.mispredictions, per game), if it has one
    playMs: 0, // time spent in play (the controller stops once it has `games` games and `minPlayMs` of play)
    done: false,
    config: null,
    drawHooked: false,
  };
  window.__probe = probe;
  let prev = null; // the previous drawn frame while playing: {game, y, v}
  let lastDrawn = null;
  let pending = null; // the press whose drawn response is awaited
  let scheduled = false;
  let ended = null; // game id for which `end` was sent
  let phaseSince = 0;
  let lastPhase = null;
  let startTriedAt = -1e9;
  let lastControl = null;
  let rng = 1;
  const random = () => {
    rng = (rng * 1103515245 + 12345) % 2147483648;
    return rng / 2147483648;
  };

  window.addEventListener("keydown", (ev) => {
    if (ev.code !== "Space") return;
    const h = window.demoshape;
    const playing = h && h.phase === "playing" && lastDrawn && lastDrawn.game === h.gameId;
    const falling = Boolean(playing && prev && lastDrawn.v < 0 && lastDrawn.y < prev.yBefore);
    const p = { at: ev.timeStamp, game: h ? h.gameId : null, falling, response: null };
    probe.presses.push(p);
    if (playing) pending = p;
  }, true);

  function press() {
    window.dispatchEvent(new KeyboardEvent("keydown", { code: "Space", key: " ", bubbles: true, cancelable: true }));
    window.dispatchEvent(new KeyboardEvent("keyup", { code: "Space", key: " ", bubbles: true, cancelable: true }));
  }

  // At a random moment within the next display frame, as a person's key press falls anywhere between frames.
  function pressSoon() {
    if (scheduled) return;
    scheduled = true;
    setTimeout(() => {
      scheduled = false;
      press();
    }, random() * 16);
  }

  function nextTube(sc) {
    let best = null;
    for (const t of sc.tubes) if (t[1] >= sc.bird.x && (best === null || t[1] < best[1])) best = t;
    return best;
  }

  function control(sc, now, h) {
    const c = probe.config;
    if (h.phase !== "playing") lastControl = null;
    if (h.phase !== lastPhase) {
      lastPhase = h.phase;
      phaseSince = now;
    }
    if (h.phase === "ready" || h.phase === "over") {
      if (probe.games.length >= c.games && probe.playMs >= c.minPlayMs) {
        if (h.phase === "over") probe.done = true;
        return;
      }
      if (now - phaseSince > 900 && now - startTriedAt > 700) {
        startTriedAt = now;
        press();
      }
      return;
    }
    if (h.phase !== "playing" || !h.gameId) return;
    if (lastControl !== null) probe.playMs += now - lastControl;
    lastControl = now;
    if (!probe.games.includes(h.gameId)) probe.games.push(h.gameId);
    if (sc.score >= c.tubes) {
      if (ended !== h.gameId) {
        ended = h.gameId;
        h.send({ type: "end" });
      }
      return;
    }
    if (sc.dead) return;
    const tube = nextTube(sc);
    if (!tube) return;
    if (pending && pending.response === null && now - pending.at < c.refractoryMs) return;
    const below = tube[2] + c.offset - sc.bird.y;
    if (below > 0 && sc.bird.v <= Math.min(1.5, below / 15)) pressSoon();
  }

  function onFrame(sc, now) {
    const h = window.demoshape;
    if (!h) return;
    const game = h.gameId;
    if (game && typeof h.mispredictions === "number") probe.mispredictions[game] = h.mispredictions;
    if (h.phase === "playing" && game && !sc.dead) {
      const b = sc.bird;
      probe.frames.push([now, game, b.t ?? null, b.x, b.y, b.v]);
      if (pending && pending.game === game && pending.response === null && prev && prev.game === game
          && b.y > prev.y && now > pending.at) {
        pending.response = now - pending.at;
      }
      prev = { game, y: b.y, yBefore: prev && prev.game === game ? prev.y : b.y };
      lastDrawn = { game, y: b.y, v: b.v };
    } else {
      prev = null;
      lastDrawn = null;
    }
    if (probe.config && !probe.done) control(sc, now, h);
  }

  probe.start = (config) => {
    probe.config = { games: 2, tubes: 6, minPlayMs: 0, offset: -6, refractoryMs: 600, seed: 1, ...config };
    rng = probe.config.seed;
  };

  // The page's own renderer module (the same instance: one module per URL); retried if the import fails.
  function hook(attempt) {
    import("/render.js").then((m) => {
      const draw = m.Renderer.prototype.draw;
      m.Renderer.prototype.draw = function drawAndWatch(sc) {
        const out = draw.call(this, sc);
        onFrame(sc, performance.now());
        return out;
      };
      probe.drawHooked = true;
    }).catch((err) => {
      probe.hookError = String(err);
      if (attempt < 20) setTimeout(() => hook(attempt + 1), 500);
    });
  }
  hook(0);
})();
