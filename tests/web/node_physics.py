"""web/physics.js under Node, one long-lived process answering one JSON line per request.

A request is a game (physics, window middles, flap ticks, n_ticks); the answer is what physics.js computes:
``replay``'s episodes with every float64 array as the hex of its little-endian bytes (the storage layer's own
encoding, so they compare with the stored blobs byte for byte, -0.0 included), and the ``Sim.tick`` fields per
tick (k, m, f, ep, over) as the server's ``state`` frame carries them.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

PHYSICS_JS = Path(__file__).resolve().parents[2] / "web" / "physics.js"

NODE_MAIN = r"""
import { createInterface } from "node:readline";
const physics = await import(process.argv[1]);
const hex = (xs) => {
  const buf = new DataView(new ArrayBuffer(8 * xs.length));
  xs.forEach((x, i) => buf.setFloat64(8 * i, x, true));
  return Buffer.from(buf.buffer).toString("hex");
};
const FLOATS = ["x", "y", "v", "dx", "dy"];
for await (const line of createInterface({ input: process.stdin })) {
  let out;
  try {
    const g = JSON.parse(line);
    const r = physics.replay(g.physics, g.middles, g.flap_ticks, g.n_ticks);
    const episodes = r.episodes.map((e) => {
      const o = { index: e.index, success: e.success, complete: e.complete, window_middle: hex([e.window_middle]),
                  t: e.t, flap: e.flap };
      for (const name of FLOATS) o[name] = hex(e[name]);
      return o;
    });
    const sim = new physics.Sim(g.physics, g.middles.map((m, k) => [k, physics.rightEdge(k, g.physics), m]));
    const flaps = new Set(g.flap_ticks);
    const ticks = [];
    while (!sim.over && sim.t < g.n_ticks) {
      const s = sim.tick(flaps.has(sim.t));
      ticks.push([s.t, s.k, hex([s.x, s.y, s.v, s.m]), s.f, s.ep, s.over]);
    }
    out = { episodes, ticks };
  } catch (err) {
    out = { error: String(err && err.stack || err) };
  }
  process.stdout.write(JSON.stringify(out) + "\n");
}
"""


class NodePhysics:
    """The Node process; ``run(game)`` sends one request and returns the parsed answer."""

    def __init__(self) -> None:
        node = shutil.which("node")
        if node is None:
            pytest.fail("Node.js is not installed: run scripts/test, which installs Debian's nodejs")
        self._proc = subprocess.Popen(
            [node, "--input-type=module", "-e", NODE_MAIN, PHYSICS_JS.as_uri()],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            bufsize=1,
        )

    def run(self, physics: dict[str, Any], middles: list[float], flap_ticks: list[int], n_ticks: int) -> Any:
        assert self._proc.stdin is not None and self._proc.stdout is not None
        request = {"physics": physics, "middles": middles, "flap_ticks": flap_ticks, "n_ticks": n_ticks}
        self._proc.stdin.write(json.dumps(request) + "\n")
        answer = json.loads(self._proc.stdout.readline())
        assert "error" not in answer, answer["error"]
        return answer

    def close(self) -> None:
        assert self._proc.stdin is not None and self._proc.stdout is not None
        self._proc.stdin.close()
        self._proc.wait(timeout=30)
        self._proc.stdout.close()
