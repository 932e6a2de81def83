// The photo and its overlays: frames composed by the render worker (render-worker.js) and shown
// on one screen-sized canvas (#view) as they come, and a screen-sized canvas on top (#live) for
// what is being drawn. A plain mouse move redraws only #live. When the view pans or zooms, the
// frame on screen is moved by a CSS transform at once and a new frame is asked for (one at a
// time, the latest view wins), so the page's thread never draws the photo's pixels itself.
// #world is an empty box kept exactly over the image (CSS transform), for the page's layout and
// for tests that locate image pixels through #photo.
// Coordinates: image x = column, y = row, pixel centres at integers (pixel i spans [i-0.5, i+0.5]),
// as in the annotation format; the world's CSS pixel u maps to x = u - 0.5.

export { COLOURS, regionColour } from "./colours.js";

const FRAME_MS = 80;

export class View {
  // frames(view) -> Promise of {bitmap} for view {cw, ch, dpr, scale, tx, ty, on} (null: none yet)
  constructor(stage, world, canvas, live, frames) {
    this.stage = stage; this.world = world; this.canvas = canvas; this.live = live; this.frames = frames;
    this.w = 1; this.h = 1; this.scale = 1; this.tx = 0; this.ty = 0;
    this.on = { photo: true, regions: true, canny: false, es: true, er: true };
    this.shown = null;            // the view of the frame on screen
    this.asking = false; this.again = false; this.onChange = () => {};
    this.screen = canvas.getContext("bitmaprenderer");
    this.rect = stage.getBoundingClientRect();     // cached: reading it on every move forces a layout
    new ResizeObserver(() => { this.resize(); this.onChange(); }).observe(stage);
    window.addEventListener("resize", () => { this.rect = stage.getBoundingClientRect(); });
  }

  setSize(w, h) {
    this.screen.transferFromImageBitmap(null);          // blank until the new photo's first frame
    this.shown = null; this.w = w; this.h = h;
    this.world.style.width = `${w}px`; this.world.style.height = `${h}px`;
    this.fit();
  }

  show(name, on) { if (this.on[name] !== on) { this.on[name] = on; this.refresh(); } }

  fit() {
    const sw = this.stage.clientWidth, sh = this.stage.clientHeight;
    this.scale = Math.max(0.01, Math.min(sw / this.w, sh / this.h) * 0.98);
    this.tx = (sw - this.w * this.scale) / 2; this.ty = (sh - this.h * this.scale) / 2;
    this.apply();
  }

  // The view moved: shift the frame on screen at once (CSS), and ask for a new one.
  apply() {
    this.world.style.transform = `translate(${this.tx}px, ${this.ty}px) scale(${this.scale})`;
    this.place();
    this.refresh();
    this.onChange();
  }

  // The CSS transform taking the frame on screen (drawn for this.shown) to the current view.
  place() {
    const d = this.shown;
    if (!d) { this.canvas.style.transform = ""; return; }
    const k = this.scale / d.scale;
    this.canvas.style.transform = `translate(${this.tx - d.tx * k}px, ${this.ty - d.ty * k}px) scale(${k})`;
  }

  params() {
    const dpr = window.devicePixelRatio || 1;
    return { cw: Math.max(1, Math.round(this.stage.clientWidth * dpr)), ch: Math.max(1, Math.round(this.stage.clientHeight * dpr)),
      dpr, scale: this.scale, tx: this.tx, ty: this.ty, on: { ...this.on } };
  }

  // Ask for a frame of the current view (something to draw changed, or the view moved). While
  // the view keeps moving, a new frame at most every FRAME_MS (the CSS transform follows the mouse
  // meanwhile): each frame shown is a full-stage change for the compositor.
  async refresh() {
    if (this.asking) { this.again = true; return; }
    this.asking = true;
    do {
      this.again = false;
      this.canvas.dataset.state = "pending";
      const want = this.params(), asked = performance.now();
      try {
        const r = await this.frames(want);
        if (r) { this.screen.transferFromImageBitmap(r.bitmap); this.shown = want; this.place(); }
      } catch (e) { /* the page reports worker failures; the next change asks again */ }
      if (this.again) await new Promise((ok) => setTimeout(ok, Math.max(0, FRAME_MS - (performance.now() - asked))));
    } while (this.again);
    this.asking = false;
    this.canvas.dataset.state = "ready";      // (tests wait for it)
  }

  // Zoom by `factor` keeping the image point under stage position (sx, sy) in place.
  zoomAt(sx, sy, factor) {
    const s = Math.max(0.01, Math.min(64, this.scale * factor));
    this.tx = sx - (sx - this.tx) * (s / this.scale); this.ty = sy - (sy - this.ty) * (s / this.scale);
    this.scale = s; this.apply();
  }

  zoomCentre(factor) { this.zoomAt(this.stage.clientWidth / 2, this.stage.clientHeight / 2, factor); }

  panBy(dx, dy) { this.tx += dx; this.ty += dy; this.apply(); }

  stagePoint(ev) { return [ev.clientX - this.rect.left, ev.clientY - this.rect.top]; }

  // Client (mouse) coordinates -> image coordinates (not clamped: a point may lie off the photo).
  toImage(ev) {
    const [sx, sy] = this.stagePoint(ev);
    return [(sx - this.tx) / this.scale - 0.5, (sy - this.ty) / this.scale - 0.5];
  }

  toScreen(x, y) { return [(x + 0.5) * this.scale + this.tx, (y + 0.5) * this.scale + this.ty]; }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    this.rect = this.stage.getBoundingClientRect();
    for (const c of [this.canvas, this.live]) {
      c.width = Math.round(this.stage.clientWidth * dpr); c.height = Math.round(this.stage.clientHeight * dpr);
    }
    this.shown = null; this.place();
    this.refresh();
  }

  liveContext() {
    const ctx = this.live.getContext("2d", { willReadFrequently: true });
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, this.live.width, this.live.height);
    return ctx;
  }
}
