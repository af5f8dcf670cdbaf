// The player's input: Space / ArrowUp / a click or a tap is the one key (phases.js' press), B toggles the
// agent-space overlay, the name form opens a session, and the page's visibility pauses the game: a hidden tab
// cannot be played, so the game is paused (the server ends it, its episode in flight stored as incomplete, if
// the tab stays hidden longer than its pause timeout), and a closed tab ends it.

import { app, ui, updateCounts, words } from "./page.js";
import { endMessage, onHidden, press } from "./phases.js";
import { connect, createSession, send } from "./socket.js";

export function setOverlay(on) {
  app.overlay = on;
  ui.overlayToggle.checked = on;
}

async function onNameSubmit(ev) {
  ev.preventDefault();
  const player = ui.nameInput.value.trim();
  if (!player) {
    ui.nameError.textContent = "Please enter a name (1 to 64 characters).";
    return;
  }
  if (!ui.consent.checked) {
    ui.nameError.textContent = "Please agree to the recording to play.";
    return;
  }
  ui.nameError.textContent = "";
  ui.submit.disabled = true;
  try {
    const session = await createSession(player);
    app.session = session;
    app.counts = { recorded: 0, succeeded: 0 };
    app.episodesSeen.clear();
    app.best = 0;
    updateCounts();
    ui.player.textContent = session.player; // text, never markup
    ui.nameInput.blur();
    connect();
  } catch (err) {
    ui.nameError.textContent = err.code ? words(err.code, err.message) : "The server cannot be reached.";
  } finally {
    ui.submit.disabled = false;
  }
}

export function installInput() {
  window.addEventListener("keydown", (ev) => {
    if (app.phase === "name") return;
    if (ev.target instanceof HTMLInputElement && ev.target.type !== "checkbox") return;
    if (ev.code === "Space" || ev.code === "ArrowUp" || ev.key === " ") {
      ev.preventDefault();
      if (!ev.repeat) press();
    } else if (ev.code === "KeyB") {
      setOverlay(!app.overlay);
    }
  });

  ui.frame.addEventListener("pointerdown", (ev) => {
    if (app.phase === "name" || ev.target.closest("form")) return;
    ev.preventDefault();
    press();
  });

  ui.overlayToggle.addEventListener("change", () => setOverlay(ui.overlayToggle.checked));
  ui.overlayToggle.addEventListener("keydown", (ev) => {
    if (ev.code === "Space") ev.preventDefault(); // Space flaps; it must not also toggle the box
  });

  ui.form.addEventListener("submit", onNameSubmit);

  document.addEventListener("visibilitychange", () => {
    if (document.visibilityState === "hidden") onHidden();
  });

  window.addEventListener("pagehide", () => {
    if (app.game && !app.game.over) send(endMessage());
  });
}
