// The game's sprites (bird, tubes, clouds, ground), painted once into offscreen canvases that render.js copies
// each frame. World units as in render.js: y is height, 0 the floor, 200 the ceiling.

import { GROUND_H, WORLD_H } from "./world.js";

export function roundRect(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.roundRect(x, y, w, h, r);
}

/** Pre-rendered pieces that do not change from frame to frame; rebuilt when the canvas size changes. */
export class Sprites {
  constructor(s, widthPx, heightPx, physics) {
    this.s = s;
    const tw = physics.tube_width;
    this.tubeBody = this._tubeBody(Math.ceil(tw * s), Math.ceil(WORLD_H * s));
    this.capW = tw + 3;
    this.capH = 7;
    this.tubeCap = this._tubeCap(Math.ceil(this.capW * s), Math.ceil(this.capH * s));
    this.sky = this._sky(widthPx, heightPx);
    this.cloudTile = this._clouds(Math.ceil(260 * s), Math.ceil(90 * s));
    this.cityTile = this._city(Math.ceil(180 * s), Math.ceil(46 * s));
    this.groundTile = this._ground(Math.ceil(24 * s), Math.ceil(GROUND_H * s));
  }

  _canvas(w, h) {
    const c = document.createElement("canvas");
    c.width = Math.max(1, w);
    c.height = Math.max(1, h);
    return [c, c.getContext("2d")];
  }

  _tubeGradient(ctx, w) {
    const g = ctx.createLinearGradient(0, 0, w, 0);
    g.addColorStop(0, "#3f8f2a");
    g.addColorStop(0.18, "#9be36a");
    g.addColorStop(0.42, "#73c94a");
    g.addColorStop(0.85, "#4b9e31");
    g.addColorStop(1, "#2f6e1f");
    return g;
  }

  _tubeBody(w, h) {
    const [c, ctx] = this._canvas(w, h);
    ctx.fillStyle = this._tubeGradient(ctx, w);
    ctx.fillRect(0, 0, w, h);
    ctx.fillStyle = "rgba(255,255,255,0.18)";
    ctx.fillRect(w * 0.22, 0, w * 0.07, h);
    ctx.strokeStyle = "#1f4a14";
    ctx.lineWidth = Math.max(1, this.s * 0.6);
    ctx.beginPath();
    ctx.moveTo(ctx.lineWidth / 2, 0);
    ctx.lineTo(ctx.lineWidth / 2, h);
    ctx.moveTo(w - ctx.lineWidth / 2, 0);
    ctx.lineTo(w - ctx.lineWidth / 2, h);
    ctx.stroke();
    return c;
  }

  _tubeCap(w, h) {
    const [c, ctx] = this._canvas(w, h);
    const lw = Math.max(1, this.s * 0.6);
    ctx.fillStyle = this._tubeGradient(ctx, w);
    roundRect(ctx, lw / 2, lw / 2, w - lw, h - lw, this.s * 1.2);
    ctx.fill();
    ctx.strokeStyle = "#1f4a14";
    ctx.lineWidth = lw;
    ctx.stroke();
    ctx.fillStyle = "rgba(255,255,255,0.22)";
    ctx.fillRect(w * 0.2, h * 0.2, w * 0.06, h * 0.6);
    return c;
  }

  _sky(w, h) {
    const [c, ctx] = this._canvas(w, h);
    const g = ctx.createLinearGradient(0, 0, 0, h);
    g.addColorStop(0, "#3fa9d8");
    g.addColorStop(0.55, "#7fd3ea");
    g.addColorStop(0.85, "#d4f3f1");
    g.addColorStop(1, "#f4f9e6");
    ctx.fillStyle = g;
    ctx.fillRect(0, 0, w, h);
    // a soft sun
    const sx = w * 0.78;
    const sy = h * 0.16;
    const r = Math.min(w, h) * 0.09;
    const sun = ctx.createRadialGradient(sx, sy, r * 0.2, sx, sy, r * 2.4);
    sun.addColorStop(0, "rgba(255,250,210,0.95)");
    sun.addColorStop(0.35, "rgba(255,240,170,0.45)");
    sun.addColorStop(1, "rgba(255,240,170,0)");
    ctx.fillStyle = sun;
    ctx.fillRect(0, 0, w, h);
    return c;
  }

  _clouds(w, h) {
    const [c, ctx] = this._canvas(w, h);
    const s = this.s;
    const puffs = [
      [20, 30, 11], [34, 24, 14], [50, 31, 10], [28, 36, 9],
      [120, 55, 9], [133, 48, 12], [147, 56, 8],
      [200, 22, 10], [214, 16, 13], [229, 23, 9], [207, 28, 8],
    ];
    ctx.fillStyle = "rgba(255,255,255,0.85)";
    for (const [x, y, r] of puffs) {
      ctx.beginPath();
      ctx.arc(x * s, y * s, r * s, 0, Math.PI * 2);
      ctx.fill();
    }
    return c;
  }

  _city(w, h) {
    const [c, ctx] = this._canvas(w, h);
    const s = this.s;
    // far buildings
    ctx.fillStyle = "#a7dcc9";
    const blocks = [[0, 20, 14], [14, 30, 10], [24, 16, 16], [40, 26, 12], [52, 34, 9], [61, 22, 15],
      [76, 28, 11], [87, 18, 17], [104, 32, 10], [114, 24, 14], [128, 36, 9], [137, 20, 16],
      [153, 28, 12], [165, 22, 15]];
    for (const [x, top, bw] of blocks) ctx.fillRect(x * s, h - top * s, bw * s + 1, top * s);
    ctx.fillStyle = "rgba(255,255,255,0.35)";
    for (const [x, top, bw] of blocks) {
      for (let yy = top - 4; yy > 3; yy -= 5) {
        for (let xx = 2; xx < bw - 2; xx += 4) ctx.fillRect((x + xx) * s, h - yy * s, 1.4 * s, 1.8 * s);
      }
    }
    // bushes in front
    ctx.fillStyle = "#6fcf55";
    for (let x = 0; x <= 180; x += 12) {
      ctx.beginPath();
      ctx.arc(x * s, h - 2 * s, (8 + ((x * 7) % 5)) * s, Math.PI, 0);
      ctx.fill();
    }
    ctx.fillRect(0, h - 3 * s, w, 3 * s);
    return c;
  }

  _ground(w, h) {
    const [c, ctx] = this._canvas(w, h);
    const s = this.s;
    ctx.fillStyle = "#ded895";
    ctx.fillRect(0, 0, w, h);
    ctx.fillStyle = "#cfc47a";
    for (let y = 9; y < GROUND_H; y += 6) ctx.fillRect(0, y * s, w, 1.2 * s);
    // grass band with diagonal stripes
    ctx.fillStyle = "#73bf2e";
    ctx.fillRect(0, 0, w, 6 * s);
    ctx.fillStyle = "#9be15d";
    for (let x = -12; x < 24; x += 12) {
      ctx.beginPath();
      ctx.moveTo((x + 0) * s, 6 * s);
      ctx.lineTo((x + 6) * s, 6 * s);
      ctx.lineTo((x + 12) * s, 0);
      ctx.lineTo((x + 6) * s, 0);
      ctx.closePath();
      ctx.fill();
    }
    ctx.fillStyle = "#558a22";
    ctx.fillRect(0, 6 * s, w, 1.2 * s);
    ctx.fillStyle = "#4f7f1e";
    ctx.fillRect(0, 0, w, 0.8 * s);
    return c;
  }
}

/** Tiles an image horizontally across [0, width) starting at a (possibly negative) pixel offset. */
