// The polygon region tool. Click corners; Enter, a double-click or a click on the first corner
// closes the polygon. It becomes a region at once (the server rasterises it, so the region shown is
// what is saved) but its corners stay editable until it is committed: drag a corner, drag from an
// edge to insert one, Delete / Backspace removes the corner under the cursor, Ctrl+Z undoes the
// last corner change. Enter, Esc, another tool or a click away from it commits it.
// After a polygon the region id moves on to a new one, unless Shift is held as it closes.
// Corners may lie off the photo (the edit is the polygon cut at the border); a polygon with fewer
// than 3 corners or no area in the photo is refused with a message and stays open.

import { area, clipPolygon, dedupe, nearestOnSegment } from "./geometry.js";

const HANDLE_PX = 7;        // screen px: a press this near a corner takes it
const EDGE_PX = 6;          // screen px: a press this near an edge of a closed polygon inserts a corner

const copy = (pts) => pts.map((p) => p.slice());

export class PolygonTool {
  constructor(tools) {
    this.t = tools;
    this.pts = [];            // corners (image px), as placed: not cut to the photo
    this.closed = false;      // closed: a region in the edit log (this.step), still editable
    this.step = null; this.id = null; this.versions = []; this.drag = null;
  }

  drawing() { return this.pts.length > 0 && !this.closed; }

  editing() { return this.closed; }

  screen(p) { return this.t.view.toScreen(...p); }

  hitCorner(s) {
    let best = -1, bestD = HANDLE_PX;
    this.pts.forEach((p, i) => {
      const [x, y] = this.screen(p), d = Math.hypot(x - s[0], y - s[1]);
      if (d <= bestD) { best = i; bestD = d; }
    });
    return best;
  }

  hitEdge(s) {
    for (let i = 0; i < this.pts.length; i++) {
      const a = this.pts[i], b = this.pts[(i + 1) % this.pts.length];
      const near = nearestOnSegment(s, this.screen(a), this.screen(b));
      if (near.d <= EDGE_PX) return { i, p: this.imageOf(near.p) };
    }
    return null;
  }

  imageOf([sx, sy]) { const v = this.t.view; return [(sx - v.tx) / v.scale - 0.5, (sy - v.ty) / v.scale - 0.5]; }   // stage px -> image

  down(e, p, s) {
    const i = this.hitCorner(s);
    if (i >= 0) { this.drag = { i, moved: false, before: copy(this.pts) }; return; }
    if (this.closed) {
      const edge = this.hitEdge(s);
      if (edge) {
        const before = copy(this.pts);
        this.pts.splice(edge.i + 1, 0, edge.p);
        this.drag = { i: edge.i + 1, moved: true, before };
        return;
      }
      this.commit();               // a press away from it: the region is done, this starts the next
    }
    this.pts.push(p);
  }

  move(p) {
    if (!this.drag) return false;
    this.pts[this.drag.i] = p; this.drag.moved = true;
    return true;
  }

  up(e) {
    const d = this.drag;
    if (!d) return;
    this.drag = null;
    if (!d.moved) { if (!this.closed && d.i === 0 && this.pts.length >= 3) this.close(e.shiftKey); return; }
    if (this.closed) this.edited(d.before);
  }

  // The edit for these corners, or null (and a message) if it would be no region.
  op(pts, id) {
    const v = this.t.view, cut = clipPolygon(pts, v.w, v.h);
    if (cut.length < 3 || area(cut) < 0.5) {
      this.t.say("This polygon has no area in the photo (its corners are on one line, or it lies off the photo): "
        + "move a corner, or Esc to cancel.", true);
      return null;
    }
    return { op: "polygon", id, points: cut };
  }

  close(keepId = false) {
    if (!this.drawing()) return;
    const pts = dedupe(this.pts);
    if (pts.length < 3) {
      this.t.say(`A polygon needs at least 3 corners (this one has ${pts.length}): click more, or Esc to cancel.`, true);
      return;
    }
    const st = this.t.settings, id = st.erase ? null : st.regionId, op = this.op(pts, id);
    if (!op) return;
    this.pts = pts; this.closed = true; this.id = id; this.versions = [];
    this.step = this.t.commitStep([op]);
    if (id !== null && !keepId) this.t.onNewId();
    this.t.draw();
  }

  // The corners changed (from `before`): replace the polygon's edit, or put them back.
  edited(before) {
    const op = this.op(this.pts, this.id);
    const step = op && this.t.replaceStep(this.step, [op]);
    if (!step) { if (op) this.commit(); else this.pts = before; this.t.draw(); return; }
    this.step = step; this.versions.push(before);
    this.t.draw();
  }

  // Delete / Backspace: the corner under the cursor, else (while drawing) the last one.
  remove(s) {
    const i = s ? this.hitCorner(s) : -1;
    if (this.closed) {
      if (i < 0) return;
      if (this.pts.length <= 3) { this.t.say("A polygon keeps at least 3 corners (Ctrl+Z removes the whole region).", true); return; }
      const before = copy(this.pts);
      this.pts.splice(i, 1);
      this.edited(before);
      return;
    }
    this.pts.splice(i >= 0 ? i : this.pts.length - 1, 1);
    this.t.draw();
  }

  // Ctrl+Z: the last corner change of the polygon being edited or drawn; false if there is none.
  undo() {
    if (this.drawing()) { this.pts.pop(); this.t.draw(); return true; }
    if (!this.closed || !this.versions.length) { this.commit(); return false; }
    const pts = this.versions.pop(), op = this.op(pts, this.id), step = op && this.t.replaceStep(this.step, [op]);
    if (!step) { this.commit(); return false; }
    this.pts = pts; this.step = step; this.t.draw();
    return true;
  }

  // Enter.
  enter(shift) { if (this.drawing()) this.close(shift); else if (this.closed) { this.commit(); this.t.draw(); } }

  commit() { this.pts = []; this.closed = false; this.step = null; this.versions = []; this.drag = null; }

  // Esc or a change of tool: an open polygon is dropped, a closed one stays as the region it is.
  cancel() { this.commit(); }

  draw(ctx, colour, cursor, hover) {
    if (!this.pts.length) return;
    const sp = this.pts.map((p) => this.screen(p));
    ctx.strokeStyle = colour; ctx.lineWidth = 2;
    ctx.beginPath();
    sp.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    if (this.closed) ctx.closePath(); else if (cursor && !this.drag) ctx.lineTo(...this.screen(cursor));
    ctx.stroke();
    const under = hover ? this.hitCorner(hover) : -1;
    sp.forEach(([x, y], i) => {
      const r = i === under ? 5 : 3.5;
      ctx.fillStyle = i === under ? "#fff" : colour; ctx.fillRect(x - r, y - r, 2 * r, 2 * r);
      ctx.strokeStyle = "#000"; ctx.lineWidth = 1; ctx.strokeRect(x - r, y - r, 2 * r, 2 * r);
    });
    if (this.closed) {           // edge midpoints: where a drag inserts a corner
      ctx.fillStyle = "rgba(255,255,255,0.8)";
      sp.forEach(([x, y], i) => {
        const [x2, y2] = sp[(i + 1) % sp.length];
        ctx.beginPath(); ctx.arc((x + x2) / 2, (y + y2) / 2, 2.5, 0, 2 * Math.PI); ctx.fill();
      });
    }
  }
}
