// The photo and its overlays: canvases at image resolution in a zoomed / panned "world", plus a
// screen-sized "live" canvas on top for what is being drawn (crisp at any zoom).
// Coordinates: image x = column, y = row, pixel centres at integers (pixel i spans [i-0.5, i+0.5]),
// as in the annotation format; the world's CSS pixel u maps to x = u - 0.5.

import { NONE } from "./api.js";

export const COLOURS = {
  canny: [255, 236, 64, 170],
  er: [255, 40, 40, 255],
  es: [40, 220, 255, 255],
};

// A distinct colour per region id (golden-angle hues), stable across photos and reloads.
export function regionColour(id) {
  const h = ((id * 137.508) % 360 + 360) % 360;
  const f = (n) => {
    const k = (n + h / 30) % 12;
    return Math.round(255 * (0.55 - 0.45 * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}

export class View {
  constructor(stage, world, live, layers) {
    this.stage = stage; this.world = world; this.live = live; this.layers = layers;
    this.w = 1; this.h = 1; this.scale = 1; this.tx = 0; this.ty = 0;
    this.onChange = () => {};
    new ResizeObserver(() => { this.resizeLive(); this.onChange(); }).observe(stage);
  }

  setSize(w, h) {
    this.w = w; this.h = h;
    for (const c of Object.values(this.layers)) { c.width = w; c.height = h; }
    this.world.style.width = `${w}px`; this.world.style.height = `${h}px`;
    this.fit();
  }

  fit() {
    const sw = this.stage.clientWidth, sh = this.stage.clientHeight;
    this.scale = Math.max(0.05, Math.min(sw / this.w, sh / this.h) * 0.98);
    this.tx = (sw - this.w * this.scale) / 2; this.ty = (sh - this.h * this.scale) / 2;
    this.apply();
  }

  apply() {
    this.world.style.transform = `translate(${this.tx}px, ${this.ty}px) scale(${this.scale})`;
    this.world.classList.toggle("pixelated", this.scale >= 2);
    this.onChange();
  }

  // Zoom by `factor` keeping the image point under stage position (sx, sy) in place.
  zoomAt(sx, sy, factor) {
    const s = Math.max(0.05, Math.min(64, this.scale * factor));
    this.tx = sx - (sx - this.tx) * (s / this.scale); this.ty = sy - (sy - this.ty) * (s / this.scale);
    this.scale = s; this.apply();
  }

  zoomCentre(factor) { this.zoomAt(this.stage.clientWidth / 2, this.stage.clientHeight / 2, factor); }

  panBy(dx, dy) { this.tx += dx; this.ty += dy; this.apply(); }

  stagePoint(ev) {
    const r = this.stage.getBoundingClientRect();
    return [ev.clientX - r.left, ev.clientY - r.top];
  }

  // Client (mouse) coordinates -> image coordinates, clamped to the image like the validator wants.
  toImage(ev, clamp = true) {
    const [sx, sy] = this.stagePoint(ev);
    let x = (sx - this.tx) / this.scale - 0.5, y = (sy - this.ty) / this.scale - 0.5;
    if (clamp) {
      x = Math.min(this.w - 0.5, Math.max(-0.5, x)); y = Math.min(this.h - 0.5, Math.max(-0.5, y));
    }
    return [x, y];
  }

  toScreen(x, y) { return [(x + 0.5) * this.scale + this.tx, (y + 0.5) * this.scale + this.ty]; }

  resizeLive() {
    const dpr = window.devicePixelRatio || 1;
    this.live.width = Math.round(this.stage.clientWidth * dpr);
    this.live.height = Math.round(this.stage.clientHeight * dpr);
  }

  liveContext() {
    const ctx = this.live.getContext("2d");
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, this.live.width, this.live.height);
    return ctx;
  }

  drawPhoto(img) {
    const ctx = this.layers.photo.getContext("2d");
    ctx.clearRect(0, 0, this.w, this.h);
    ctx.drawImage(img, 0, 0);
  }

  // A 0/1 mask into a layer, in one colour.
  drawMask(name, mask, rgba) {
    const ctx = this.layers[name].getContext("2d");
    const im = ctx.createImageData(this.w, this.h);
    const d = im.data;
    for (let i = 0; i < mask.length; i++) {
      if (mask[i]) { const o = 4 * i; d[o] = rgba[0]; d[o + 1] = rgba[1]; d[o + 2] = rgba[2]; d[o + 3] = rgba[3]; }
    }
    ctx.putImageData(im, 0, 0);
  }

  // The label map into the regions layer: each id its colour, translucent, outline opaque.
  drawLabels(labels, alpha) {
    const ctx = this.layers.regions.getContext("2d");
    const w = this.w, h = this.h;
    const im = ctx.createImageData(w, h);
    const d = im.data;
    const cache = new Map();
    for (let i = 0; i < labels.length; i++) {
      const v = labels[i];
      if (v === NONE) continue;
      let c = cache.get(v);
      if (!c) { c = regionColour(v); cache.set(v, c); }
      const x = i % w;
      const edge = (x > 0 && labels[i - 1] !== v) || (x < w - 1 && labels[i + 1] !== v)
        || (i >= w && labels[i - w] !== v) || (i + w < labels.length && labels[i + w] !== v);
      const o = 4 * i;
      d[o] = c[0]; d[o + 1] = c[1]; d[o + 2] = c[2]; d[o + 3] = edge ? 255 : alpha;
    }
    ctx.putImageData(im, 0, 0);
  }

  show(name, on) { this.layers[name].classList.toggle("hidden", !on); }
}
