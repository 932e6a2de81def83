// Drawing tools: polygon region, brush region, E_R scribble (each also as an eraser), pan.
// They only collect points (image pixels) and hand one edit to `commit`; the server rasterises it
// with the metric's own functions (edits.py), so nothing drawn here is what gets saved.
// The live layer shows the shape being drawn and, for E_R scribbles, the snap-to-Canny preview:
// the cursor snaps to the nearest Canny pixel, and the Canny pixels the stroke will pick up light up.

import { regionColour, COLOURS } from "./view.js";

const MIN_STEP = 0.75;      // image px between recorded stroke points
const CLOSE_PX = 8;         // screen px: a click this near the first vertex closes the polygon

export class Tools {
  constructor(view, settings, commit) {
    this.view = view; this.settings = settings; this.commit = commit;
    this.canny = null;            // Uint8Array of E_Canny (from the server), for snapping and preview
    this.labels = null;           // Int32Array region ids, for picking an id with Alt+click
    this.onPick = () => {};       // Alt+click: the id under the cursor
    this.polygon = [];            // vertices of the polygon being drawn
    this.stroke = null;           // {points, preview: Set of pixel indices} while dragging
    this.drag = null;             // pan drag
    this.cursor = null;           // last pointer position (image coords, snapped)
    this.spaceDown = false;
    const s = view.stage;
    s.addEventListener("pointerdown", (e) => this.down(e));
    s.addEventListener("pointermove", (e) => this.move(e));
    s.addEventListener("pointerup", (e) => this.up(e));
    s.addEventListener("pointerleave", () => { this.cursor = null; this.draw(); });
    s.addEventListener("dblclick", (e) => { e.preventDefault(); this.closePolygon(); });
    s.addEventListener("contextmenu", (e) => e.preventDefault());
    s.addEventListener("wheel", (e) => {
      e.preventDefault();
      const [sx, sy] = view.stagePoint(e);
      view.zoomAt(sx, sy, Math.pow(1.0015, -e.deltaY));
    }, { passive: false });
    view.onChange = () => this.draw();
  }

  busy() { return this.polygon.length > 0 || this.stroke !== null; }

  width() { return this.settings.tool === "scribble" ? this.settings.scribbleWidth : this.settings.brushWidth; }

  // Nearest E_Canny pixel centre within the snap radius, or the point itself.
  snapped(x, y) {
    const st = this.settings;
    if (!(st.snap && st.tool === "scribble" && !st.erase && this.canny)) return [x, y];
    const w = this.view.w, h = this.view.h, r = st.snapRadius;
    let best = null, bestD = r * r + 1e-9;
    for (let yy = Math.max(0, Math.round(y - r)); yy <= Math.min(h - 1, Math.round(y + r)); yy++) {
      for (let xx = Math.max(0, Math.round(x - r)); xx <= Math.min(w - 1, Math.round(x + r)); xx++) {
        const d = (xx - x) ** 2 + (yy - y) ** 2;
        if (d <= bestD && this.canny[yy * w + xx]) { bestD = d; best = [xx, yy]; }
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
        if (ex * ex + ey * ey <= r * r + 1e-9 && this.canny[y * w + x]) into.add(y * w + x);
      }
    }
  }

  panning(e) { return this.settings.tool === "pan" || this.spaceDown || e.button === 1 || e.button === 2; }

  down(e) {
    if (e.target !== this.view.stage && !this.view.stage.contains(e.target)) return;
    this.view.stage.setPointerCapture(e.pointerId);
    if (this.panning(e)) { this.drag = { x: e.clientX, y: e.clientY }; return; }
    if (e.button !== 0) return;
    const [x, y] = this.snapped(...this.view.toImage(e));
    if (e.altKey) { this.pick(x, y, e.shiftKey); return; }
    if (this.settings.tool === "polygon") {
      const first = this.polygon[0];
      if (first && this.polygon.length >= 3) {
        const [fx, fy] = this.view.toScreen(...first), [sx, sy] = this.view.stagePoint(e);
        if (Math.hypot(fx - sx, fy - sy) <= CLOSE_PX) { this.closePolygon(); return; }
      }
      this.polygon.push([x, y]);
    } else {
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
    if (this.stroke) {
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
    if (!this.stroke) return;
    const st = this.settings, pts = this.stroke.points, end = this.snapped(...this.view.toImage(e));
    const last = pts[pts.length - 1];
    if (end[0] !== last[0] || end[1] !== last[1]) pts.push(end);
    this.stroke = null;
    const width = this.width();
    if (st.tool === "scribble") this.commit({ op: st.erase ? "scribble-erase" : "scribble", width, points: pts });
    else this.commit({ op: "brush", id: st.erase ? null : st.regionId, width, points: pts });
    this.draw();
  }

  closePolygon() {
    // Double-clicks add the same vertex twice: drop repeats before closing.
    const pts = this.polygon.filter((p, i, a) => i === 0 || Math.hypot(p[0] - a[i - 1][0], p[1] - a[i - 1][1]) > 0.5);
    this.polygon = [];
    if (pts.length >= 3) this.commit({ op: "polygon", id: this.settings.erase ? null : this.settings.regionId, points: pts });
    this.draw();
  }

  cancel() { this.polygon = []; this.stroke = null; this.draw(); }

  undoVertex() { this.polygon.pop(); this.draw(); }

  // Alt+click: take the id under the cursor; Shift+Alt+click: merge that region into the current id.
  pick(x, y, merge) {
    if (!this.labels) return;
    const v = this.labels[Math.round(y) * this.view.w + Math.round(x)];
    if (v === undefined || v === -2147483648) return;
    if (merge) { if (v !== this.settings.regionId) this.commit({ op: "merge", id: v, into: this.settings.regionId }); }
    else this.onPick(v);
  }

  colour() {
    if (this.settings.erase) return "rgba(255,255,255,0.9)";
    if (this.settings.tool === "scribble") return `rgba(${COLOURS.er.slice(0, 3).join(",")},0.85)`;
    return `rgb(${regionColour(this.settings.regionId).join(",")})`;
  }

  draw() {
    const v = this.view, ctx = v.liveContext(), s = v.scale;
    ctx.lineJoin = "round"; ctx.lineCap = "round";
    if (this.settings.erase) ctx.setLineDash([6, 4]);
    if (this.polygon.length) {
      ctx.strokeStyle = this.colour(); ctx.lineWidth = 2;
      ctx.beginPath();
      this.polygon.forEach((p, i) => { const [sx, sy] = v.toScreen(...p); i ? ctx.lineTo(sx, sy) : ctx.moveTo(sx, sy); });
      if (this.cursor) ctx.lineTo(...v.toScreen(...this.cursor));
      ctx.stroke();
      for (const p of this.polygon) { const [sx, sy] = v.toScreen(...p); ctx.fillStyle = this.colour(); ctx.fillRect(sx - 3, sy - 3, 6, 6); }
    }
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
