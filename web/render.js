// Drawing the game on a canvas, in world units scaled to device pixels. Knows nothing of sockets or phases
// beyond what `draw` is given. World: y is height, 0 the floor, 200 the ceiling; the bird moves +1 x per tick.

import { GROUND_H, VIEW_H, WORLD_H } from "./world.js";

export { GROUND_H, MAX_ASPECT, MIN_ASPECT, VIEW_H, WORLD_H } from "./world.js";

import { Sprites, roundRect } from "./sprites.js";

const BIRD_SCALE = 1.15; // drawn body half-width ~5 units; the hitbox (radius 2) is shown in the overlay

// The agent space of the source task (paper sec. 3.3, Fig. 2): beacon positions in counting coordinates
// (dx = distance to the next tube's right edge, dy = height above its window's middle), as the server's
// `hello` sends them (demoshape.analysis.source_agent_space): four seeded, the 5th next to the goal.
let BEACONS = [];

export function setBeacons(beacons) {
  BEACONS = Array.isArray(beacons) ? beacons.filter((b) => Array.isArray(b) && b.length === 2) : [];
}
const BEACON_COLORS = ["#ff5d8f", "#7b61ff", "#00c2ff", "#ff9f1c", "#fff04d"];

function tile(ctx, img, offsetPx, y, width) {
  const w = img.width;
  let x = -(((offsetPx % w) + w) % w);
  for (; x < width; x += w) ctx.drawImage(img, Math.floor(x), Math.floor(y));
}

function star(ctx, x, y, r, color) {
  ctx.beginPath();
  for (let i = 0; i < 10; i++) {
    const a = -Math.PI / 2 + (i * Math.PI) / 5;
    const rr = i % 2 === 0 ? r : r * 0.45;
    ctx.lineTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
  }
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
  ctx.lineWidth = Math.max(1, r * 0.14);
  ctx.strokeStyle = "#1d2433";
  ctx.stroke();
}

export class Renderer {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d", { alpha: false });
    this.sprites = null;
    this.physics = null;
    this.widthPx = 0;
    this.heightPx = 0;
    this.s = 1;
  }

  /** Sizes the backing store to CSS size x devicePixelRatio; returns true when it changed. */
  resize(cssW, cssH, dpr, physics) {
    const w = Math.max(1, Math.round(cssW * dpr));
    const h = Math.max(1, Math.round(cssH * dpr));
    if (w === this.widthPx && h === this.heightPx && physics === this.physics) return false;
    this.canvas.width = w;
    this.canvas.height = h;
    this.widthPx = w;
    this.heightPx = h;
    this.dpr = dpr;
    this.physics = physics;
    this.s = h / VIEW_H;
    this.sprites = new Sprites(this.s, w, h, physics);
    return true;
  }

  /** World-units visible across the canvas, and where the bird sits from the left edge. */
  layout() {
    const viewW = this.widthPx / this.s;
    return { viewW, birdLeft: Math.min(60, viewW * 0.3) };
  }

  /**
   * scene: { bird: {x, y, v}, tubes: [[k, right, middle], ...], score, next: k of the next tube or null,
   *          overlay: bool, dead: bool, flash: 0..1, timeMs, showScore: bool, flapAge: ms since last flap }
   */
  draw(scene) {
    const { ctx, s, sprites } = this;
    if (!sprites) return;
    const W = this.widthPx;
    const H = this.heightPx;
    const p = this.physics;
    const { birdLeft } = this.layout();
    const camX = scene.bird.x - birdLeft;
    const X = (wx) => (wx - camX) * s;
    const Y = (wy) => (WORLD_H - wy) * s;

    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(sprites.sky, 0, 0);
    tile(ctx, sprites.cloudTile, camX * 0.15 * s, 8 * s, W);
    tile(ctx, sprites.cityTile, camX * 0.45 * s, Y(0) - sprites.cityTile.height, W);

    // tubes
    const half = p.window / 2;
    const tw = p.tube_width;
    for (const [, right, middle] of scene.tubes) {
      const left = right - tw;
      const x0 = X(left);
      if (x0 > W || X(right) < 0) continue;
      const bw = sprites.tubeBody.width;
      const topEnd = Y(middle + half); // pixel y of the upper tube's lower end
      ctx.drawImage(sprites.tubeBody, 0, 0, bw, Math.max(1, topEnd), Math.round(x0), 0, bw, Math.max(1, topEnd));
      const botStart = Y(middle - half);
      const botH = Y(0) - botStart;
      if (botH > 0) ctx.drawImage(sprites.tubeBody, 0, 0, bw, botH, Math.round(x0), botStart, bw, botH);
      const cx = Math.round(X(left - (sprites.capW - tw) / 2));
      ctx.drawImage(sprites.tubeCap, cx, Math.round(topEnd - sprites.capH * s));
      ctx.drawImage(sprites.tubeCap, cx, Math.round(botStart));
    }

    // ground
    tile(ctx, sprites.groundTile, camX * s, Y(0), W);

    if (scene.overlay) this._overlay(scene, X, Y);

    this._bird(scene, X(scene.bird.x), Y(scene.bird.y));

    if (scene.dim > 0) {
      ctx.fillStyle = `rgba(18,26,48,${scene.dim})`;
      ctx.fillRect(0, 0, W, H);
    }

    if (scene.showScore) this._score(String(scene.score), W / 2, H * 0.13, H * 0.11);

    if (scene.flash > 0) {
      ctx.fillStyle = `rgba(255,255,255,${0.85 * scene.flash})`;
      ctx.fillRect(0, 0, W, H);
    }
  }

  _bird(scene, sx, sy) {
    const { ctx } = this;
    const s = this.s * BIRD_SCALE;
    const v = scene.bird.v;
    const tilt = scene.dead ? 1.25 : Math.max(-0.45, Math.min(1.2, -v * 0.28));
    const flapping = !scene.dead && (v > 0 || scene.flapAge < 180);
    const wing = scene.dead ? 0 : Math.sin(scene.timeMs / (flapping ? 45 : 110));
    ctx.save();
    ctx.translate(sx, sy);
    ctx.rotate(tilt);
    ctx.scale(s, s);
    ctx.lineWidth = 0.7;
    ctx.strokeStyle = "#3a2a10";
    // tail
    ctx.fillStyle = "#e8a317";
    ctx.beginPath();
    ctx.moveTo(-4.6, -0.6);
    ctx.lineTo(-7.2, -2.2);
    ctx.lineTo(-6.8, 1.6);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    // body
    ctx.fillStyle = "#f8d23a";
    ctx.beginPath();
    ctx.ellipse(0, 0, 5.4, 4.4, 0, 0, Math.PI * 2);
    ctx.fill();
    ctx.stroke();
    // belly
    ctx.fillStyle = "#fdf0a6";
    ctx.beginPath();
    ctx.ellipse(0.6, 2.0, 3.4, 1.9, 0, 0, Math.PI * 2);
    ctx.fill();
    // wing
    ctx.fillStyle = "#fbe77c";
    ctx.beginPath();
    ctx.ellipse(-1.8, 0.4 - wing * 1.4, 2.8, 1.7 + Math.abs(wing) * 0.4, -0.25 - wing * 0.45, 0, Math.PI * 2);
    ctx.fill();
    ctx.stroke();
    // eye
    ctx.fillStyle = "#fff";
    ctx.beginPath();
    ctx.arc(2.4, -1.7, 1.9, 0, Math.PI * 2);
    ctx.fill();
    ctx.stroke();
    if (scene.dead) {
      ctx.beginPath();
      ctx.moveTo(1.7, -2.4);
      ctx.lineTo(3.1, -1.0);
      ctx.moveTo(3.1, -2.4);
      ctx.lineTo(1.7, -1.0);
      ctx.stroke();
    } else {
      ctx.fillStyle = "#1d2433";
      ctx.beginPath();
      ctx.arc(3.0, -1.6, 0.85, 0, Math.PI * 2);
      ctx.fill();
      ctx.fillStyle = "#fff";
      ctx.beginPath();
      ctx.arc(3.3, -1.95, 0.3, 0, Math.PI * 2);
      ctx.fill();
    }
    // beak
    ctx.fillStyle = "#f26b2a";
    ctx.beginPath();
    ctx.moveTo(4.2, 0.0);
    ctx.quadraticCurveTo(7.6, 0.3, 7.8, 1.1);
    ctx.quadraticCurveTo(6.0, 2.5, 4.0, 1.9);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(4.3, 1.15);
    ctx.lineTo(7.4, 1.15);
    ctx.stroke();
    ctx.restore();
  }

  _score(text, x, y, size) {
    const { ctx } = this;
    ctx.font = `900 ${Math.round(size)}px "Trebuchet MS", "Arial Black", system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.lineJoin = "round";
    ctx.lineWidth = size * 0.16;
    ctx.strokeStyle = "#1d2433";
    ctx.strokeText(text, x, y);
    ctx.fillStyle = "#fff";
    ctx.fillText(text, x, y);
  }

  _overlay(scene, X, Y) {
    const { ctx, s } = this;
    const next = scene.tubes.find((t) => t[0] === scene.next);
    if (!next) return;
    const [, right, middle] = next;
    const p = this.physics;
    // the counting frame: the window's middle line over the episode's stretch, the goal at (dx, dy) = (0, 0)
    ctx.save();
    ctx.setLineDash([3 * s, 2 * s]);
    ctx.lineWidth = Math.max(1, 0.6 * s);
    ctx.strokeStyle = "rgba(255,255,255,0.9)";
    ctx.beginPath();
    ctx.moveTo(X(right - p.tube_spacing), Y(middle));
    ctx.lineTo(X(right), Y(middle));
    ctx.stroke();
    ctx.strokeStyle = "rgba(29,36,51,0.75)";
    ctx.beginPath();
    ctx.moveTo(X(scene.bird.x), Y(scene.bird.y));
    ctx.lineTo(X(right), Y(middle));
    ctx.stroke();
    ctx.restore();
    ctx.fillStyle = "#fff";
    ctx.beginPath();
    ctx.arc(X(right), Y(middle), 1.6 * s, 0, Math.PI * 2);
    ctx.fill();
    // beacons
    ctx.font = `700 ${Math.round(4 * s)}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    BEACONS.forEach(([dx, dy], i) => {
      const bx = X(right - dx);
      const by = Y(middle + dy);
      star(ctx, bx, by, (i === 4 ? 5 : 4) * s, BEACON_COLORS[i]);
      ctx.fillStyle = "#1d2433";
      ctx.fillText(String(i + 1), bx, by + 0.3 * s);
    });
    // the true hitbox
    ctx.strokeStyle = "#e0483e";
    ctx.lineWidth = Math.max(1, 0.5 * s);
    ctx.beginPath();
    ctx.arc(X(scene.bird.x), Y(scene.bird.y), p.bird_radius * s, 0, Math.PI * 2);
    ctx.stroke();
    // the counting state, as the learner sees it
    const dx = right - scene.bird.x;
    const dy = scene.bird.y - middle;
    const label = `dx ${dx.toFixed(0)}   dy ${dy >= 0 ? "+" : "−"}${Math.abs(dy).toFixed(1)}`;
    ctx.font = `700 ${Math.round(5 * s)}px ui-monospace, monospace`;
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    const tx = 4 * s;
    const ty = Y(-GROUND_H / 2 - 3);
    const w = ctx.measureText(label).width + 4 * s;
    ctx.fillStyle = "rgba(29,36,51,0.8)";
    roundRect(ctx, tx - 2 * s, ty - 4 * s, w, 8 * s, 2 * s);
    ctx.fill();
    ctx.fillStyle = "#fff";
    ctx.fillText(label, tx, ty);
  }
}
