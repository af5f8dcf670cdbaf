// The session and the play socket (docs/protocol.md): creating the session, connecting, sending, the pings
// that measure the latency, and reconnecting with backoff after a drop. Every other message, and every close,
// goes to the handlers that game.js installs (phases.js'), so this module knows no phase.

import { app, hideBanner, setConn, setPhase, showBanner, ui } from "./page.js";

const PROTOCOL = 2; // docs/protocol.md: flaps carry the tick they were pressed at
const PING_EVERY_MS = 2000;
const BACKOFF_FIRST_MS = 500;
const BACKOFF_MAX_MS = 10000;

let handlers = { message: () => {}, close: () => {} };

/** Where messages (but `pong`, handled here) and closes go: `{message(msg, now), close(ev)}`. */
export function onSocket(h) {
  handlers = h;
}

export async function createSession(player) {
  const res = await fetch("/api/sessions", {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ player, source: "human" }),
  });
  let body = null;
  try {
    body = await res.json();
  } catch {
    body = null;
  }
  if (res.status !== 201) {
    const err = body && body.error ? body.error : { code: `http_${res.status}`, message: res.statusText };
    throw Object.assign(new Error(err.message), { code: err.code });
  }
  return body;
}

function socketUrl() {
  const proto = location.protocol === "https:" ? "wss:" : "ws:";
  const s = app.session;
  const q = `v=${PROTOCOL}&session=${encodeURIComponent(s.session_id)}&token=${encodeURIComponent(s.token)}`;
  return `${proto}//${location.host}/api/play?${q}`;
}

/** Sends one protocol message; false when no socket is open. */
export function send(msg) {
  if (!app.ws || !app.wsOpen) return false;
  app.ws.send(JSON.stringify(msg));
  app.messages += 1;
  return true;
}

export function connect() {
  clearTimeout(app.reconnectTimer);
  if (app.phase !== "disconnected") setPhase("connecting");
  setConn("connecting", "connecting");
  const ws = new WebSocket(socketUrl());
  app.ws = ws;
  ws.onopen = () => {
    app.wsOpen = true;
  };
  ws.onmessage = (ev) => {
    if (app.ws !== ws) return;
    let msg;
    try {
      msg = JSON.parse(ev.data);
    } catch {
      return;
    }
    const now = performance.now();
    if (msg.type === "pong") onPong(msg, now);
    else handlers.message(msg, now);
  };
  ws.onclose = (ev) => {
    if (app.ws !== ws) return;
    app.ws = null;
    app.wsOpen = false;
    clearInterval(app.pingTimer);
    app.pings.clear();
    handlers.close(ev);
  };
}

export function scheduleReconnect(prefix) {
  const base = Math.min(BACKOFF_MAX_MS, BACKOFF_FIRST_MS * 2 ** app.reconnectAttempt);
  const delay = Math.round(base * (0.8 + 0.4 * Math.random()));
  app.reconnectAttempt += 1;
  const secs = (delay / 1000).toFixed(1);
  const text = `Reconnecting in ${secs} s (attempt ${app.reconnectAttempt})…`;
  ui.disconnectedText.textContent = text;
  if (prefix) showBanner(prefix);
  else hideBanner(); // the "Connection lost" card says it
  app.reconnectTimer = setTimeout(connect, delay);
}

export function startPings() {
  clearInterval(app.pingTimer);
  const ping = () => {
    const id = ++app.pingId;
    app.pings.set(id, performance.now());
    if (app.pings.size > 5) app.pings.delete(app.pings.keys().next().value);
    send({ type: "ping", id });
    if (app.lastPongAt && performance.now() - app.lastPongAt > 3 * PING_EVERY_MS) {
      setConn("fair", "no answer");
    }
  };
  ping();
  app.pingTimer = setInterval(ping, PING_EVERY_MS);
}

function onPong(msg, now) {
  const sent = app.pings.get(msg.id);
  if (sent !== undefined) {
    app.pings.delete(msg.id);
    app.latencyMs = now - sent;
    app.lastPongAt = now;
    const ms = Math.round(app.latencyMs);
    setConn(ms < 120 ? "good" : "fair", `${ms} ms`);
  }
}
