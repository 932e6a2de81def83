// Drawing tools: polygon region (polygon.js), brush region, E_R scribble (each also as an eraser),
// pan. They only collect points (image pixels) and hand edits to the page; the server rasterises
// them with the metric's own functions (edits.py), so nothing drawn here is what gets saved.
// A stroke that leaves the photo is cut at its border (the parts off the photo are no edit, and a
// stroke wholly off it is none); nothing is moved onto the border.
// The live layer shows the shape being drawn and, for E_R scribbles, the snap-to-Canny preview:
// the cursor snaps to the nearest Canny pixel, and the Canny pixels the stroke will pick up light up.

import { regionColour, COLOURS } from "./colours.js";
import { clipPolyline, inside } from "./geometry.js";
import { PolygonTool } from "./polygon.js";

const MIN_STEP = 0.75;      // image px between recorded stroke points

export class Tools {
  // page: {commit(ops) -> step, replace(step, ops) -> step | null, say(text, isError), newId(),
  //        pick(id), labelAt(index) -> Promise of the region id there (null: none)}
  constructor(view, settings, page) {
    this.view = view; this.settings = settings; this.page = page;
    this.canny = null;            // E_Canny as bits (raster.packBits), for snapping and preview
    this.polygon = new PolygonTool(this);
    this.stroke = null;           // {points, preview: Set of pixel indices} while dragging
    this.drag = null;             // pan drag
    this.cursor = null;           // last pointer position (image coords, snapped)
    this.cursorStage = null;      // and in stage px
    this.spaceDown = false; this.frame = 0;
    const s = view.stage;
    s.addEventListener("pointerdown", (e) => this.down(e));
    s.addEventListener("pointermove", (e) => this.move(e));
    s.addEventListener("pointerup", (e) => this.up(e));
    s.addEventListener("pointerleave", () => { this.cursor = null; this.draw(); });
    s.addEventListener("dblclick", (e) => { e.preventDefault(); if (this.settings.tool === "polygon") this.polygon.close(e.shiftKey); });
    s.addEventListener("contextmenu", (e) => e.preventDefault());
    s.addEventListener("wheel", (e) => {
      e.preventDefault();
      const [sx, sy] = view.stagePoint(e);
      view.zoomAt(sx, sy, Math.pow(1.0015, -e.deltaY));
    }, { passive: false });
    view.onChange = () => this.draw();
  }

  // What the polygon tool needs of the page.
  say(text, isError) { this.page.say(text, isError); }
  commitStep(ops) { return this.page.commit(ops); }
  replaceStep(step, ops) { return this.page.replace(step, ops); }
  onNewId() { this.page.newId(); }

  edge(i) { return (this.canny[i >> 3] >> (i & 7)) & 1; }

  busy() { return this.polygon.drawing() || this.stroke !== null; }

  width() { return this.settings.tool === "scribble" ? this.settings.scribbleWidth : this.settings.brushWidth; }

  // Nearest E_Canny pixel centre within the snap radius, or the point itself (off the photo: itself).
  snapped(x, y) {
    const st = this.settings, w = this.view.w, h = this.view.h;
    if (!(st.snap && st.tool === "scribble" && !st.erase && this.canny && inside([x, y], w, h))) return [x, y];
    const r = st.snapRadius;
    let best = null, bestD = r * r + 1e-9;
    for (let yy = Math.max(0, Math.round(y - r)); yy <= Math.min(h - 1, Math.round(y + r)); yy++) {
      for (let xx = Math.max(0, Math.round(x - r)); xx <= Math.min(w - 1, Math.round(x + r)); xx++) {
        const d = (xx - x) ** 2 + (yy - y) ** 2;
        if (d <= bestD && this.edge(yy * w + xx)) { bestD = d; best = [xx, yy]; }
      }
    }
    return best || [x, y];
  }

  // Canny pixels within the stroke's half-width of segment a-b (what E_R will gain), into `into`.
  previewSegment(a, b, into) {
    if (!this.canny) return;
    const w = this.view.w, h = this.view.h, r = Math.max(this.width() / 2, 0.5);
    const dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    for (let y = Math.max(0, Math.floor(Math.min(a[1], b[1]) - r)); y <= Math.min(h - 1, Math.ceil(Math.max(a[1], b[1]) + r)); y++) {
      for (let x = Math.max(0, Math.floor(Math.min(a[0], b[0]) - r)); x <= Math.min(w - 1, Math.ceil(Math.max(a[0], b[0]) + r)); x++) {
        const t = l2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / l2));
        const ex = x - a[0] - t * dx, ey = y - a[1] - t * dy;
        if (ex * ex + ey * ey <= r * r + 1e-9 && this.edge(y * w + x)) into.add(y * w + x);
      }
    }
  }

  panning(e) { return this.settings.tool === "pan" || this.spaceDown || e.button === 1 || e.button === 2; }

  down(e) {
    if (e.target !== this.view.stage && !this.view.stage.contains(e.target)) return;
    if (document.activeElement && document.activeElement !== document.body) document.activeElement.blur();
    this.view.stage.setPointerCapture(e.pointerId);
    if (this.panning(e)) { this.drag = { x: e.clientX, y: e.clientY }; return; }
    if (e.button !== 0) return;
    const [x, y] = this.snapped(...this.view.toImage(e));
    this.cursorStage = this.view.stagePoint(e);
    if (e.altKey) { this.pick(x, y, e.shiftKey); return; }
    if (this.settings.tool === "polygon") this.polygon.down(e, [x, y], this.cursorStage);
    else {
      this.stroke = { points: [[x, y]], preview: new Set() };
      this.previewSegment([x, y], [x, y], this.stroke.preview);
    }
    this.draw();
  }

  move(e) {
    if (this.drag) {
      this.view.panBy(e.clientX - this.drag.x, e.clientY - this.drag.y);
      this.drag = { x: e.clientX, y: e.clientY };
      return;
    }
    this.cursor = this.snapped(...this.view.toImage(e));
    this.cursorStage = this.view.stagePoint(e);
    if (this.settings.tool === "polygon") this.polygon.move(this.cursor);
    else if (this.stroke) {
      const pts = this.stroke.points, last = pts[pts.length - 1];
      if (Math.hypot(this.cursor[0] - last[0], this.cursor[1] - last[1]) >= MIN_STEP) {
        this.previewSegment(last, this.cursor, this.stroke.preview);
        pts.push(this.cursor);
      }
    }
    this.draw();
  }

  up(e) {
    if (this.drag) { this.drag = null; return; }
    if (this.settings.tool === "polygon") { this.polygon.up(e); this.draw(); return; }
    if (!this.stroke) return;
    const st = this.settings, pts = this.stroke.points, end = this.snapped(...this.view.toImage(e));
    const last = pts[pts.length - 1];
    if (end[0] !== last[0] || end[1] !== last[1]) pts.push(end);
    this.stroke = null;
    const width = this.width(), pieces = clipPolyline(pts, this.view.w, this.view.h);
    if (!pieces.length) this.say("That stroke was outside the photo: nothing was added.", false);
    else if (st.tool === "scribble") this.page.commit(pieces.map((p) => ({ op: st.erase ? "scribble-erase" : "scribble", width, points: p })));
    else this.page.commit(pieces.map((p) => ({ op: "brush", id: st.erase ? null : st.regionId, width, points: p })));
    this.draw();
  }

  // Esc, a change of tool or photo: an open shape is dropped (a closed polygon stays a region).
  cancel() { this.polygon.cancel(); this.stroke = null; this.draw(); }

  // Ctrl+Z while a shape is in hand; false if the page's undo should run.
  undo() {
    if (this.stroke) { this.stroke = null; this.draw(); return true; }
    return this.polygon.undo();
  }

  removeCorner() { this.polygon.remove(this.cursorStage); }

  enter(shift) { if (this.settings.tool === "polygon") this.polygon.enter(shift); }

  // Alt+click: take the id under the cursor; Shift+Alt+click: merge that region into the current id.
  async pick(x, y, merge) {
    if (!inside([x, y], this.view.w, this.view.h)) return;
    const v = await this.page.labelAt(Math.round(y) * this.view.w + Math.round(x));
    if (v === null) return;
    if (merge) { if (v !== this.settings.regionId) this.page.commit([{ op: "merge", id: v, into: this.settings.regionId }]); }
    else this.page.pick(v);
  }

  colour() {
    if (this.settings.erase) return "rgba(255,255,255,0.9)";
    if (this.settings.tool === "scribble") return `rgba(${COLOURS.er.slice(0, 3).join(",")},0.85)`;
    const id = this.polygon.editing() && this.polygon.id !== null ? this.polygon.id : this.settings.regionId;
    return `rgb(${regionColour(id).join(",")})`;
  }

  // The live layer, at most once a frame.
  draw() { if (!this.frame) this.frame = requestAnimationFrame(() => { this.frame = 0; this.paint(); }); }

  paint() {
    const v = this.view, ctx = v.liveContext(), s = v.scale;
    ctx.lineJoin = "round"; ctx.lineCap = "round";
    if (this.settings.erase) ctx.setLineDash([6, 4]);
    if (this.settings.tool === "polygon") this.polygon.draw(ctx, this.colour(), this.cursor, this.cursorStage);
    if (this.stroke) {
      ctx.globalAlpha = 0.45; ctx.strokeStyle = this.colour(); ctx.lineWidth = Math.max(1, this.width() * s);
      ctx.beginPath();
      this.stroke.points.forEach((p, i) => { const [sx, sy] = v.toScreen(...p); i ? ctx.lineTo(sx, sy) : ctx.moveTo(sx, sy); });
      ctx.stroke(); ctx.globalAlpha = 1;
      if (this.settings.tool === "scribble" && !this.settings.erase) {
        ctx.fillStyle = "rgb(255,0,160)";          // snap-to-Canny preview: the E_R pixels to be
        for (const i of this.stroke.preview) {
          const [sx, sy] = v.toScreen((i % v.w) - 0.5, Math.floor(i / v.w) - 0.5);
          ctx.fillRect(sx, sy, Math.max(1, s), Math.max(1, s));
        }
      }
    }
    ctx.setLineDash([]);
    if (this.cursor && this.settings.tool !== "pan" && this.settings.tool !== "polygon") {
      const [sx, sy] = v.toScreen(...this.cursor);
      ctx.strokeStyle = this.colour(); ctx.lineWidth = 1;
      ctx.beginPath(); ctx.arc(sx, sy, Math.max(2, this.width() * s / 2), 0, 2 * Math.PI); ctx.stroke();
    }
  }
}
