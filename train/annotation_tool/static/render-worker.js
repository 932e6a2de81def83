// The render worker: everything with many pixels happens here, off the page's thread. It fetches
// the photo's pixels and the server's masks, colours them into tile pyramids (raster.js), keeps
// them, and composes the view the page asks for into one screen-sized bitmap; the page only shows
// finished frames. The label map stays here too (Alt+click asks for one pixel); Canny goes to the
// page as bits, for snapping.
// Messages (each answered {seq, ok, ...} or {seq, ok: false, error, status}):
//   {type: "open", id, w, h}                        forget the last photo, load this one's pixels
//   {type: "derive", id, baseId, base?, ops, canny}  -> {counts, changed, canny?}
//   {type: "frame", id, cw, ch, dpr, scale, tx, ty, on}  -> {bitmap}
//   {type: "label", id, index}                      -> {value}

import { NONE, api, decodeLabels, decodeMask } from "./api.js";
import { COLOURS } from "./colours.js";
import { labelsRGBA, maskPyramid, packBits, photoPyramid, pyramid, runsKey } from "./raster.js";

const ORDER = ["photo", "regions", "canny", "es", "er"];
const bases = new Map();          // baseId -> annotation dict (sent once, not with every edit)
let photo = { id: null, w: 0, h: 0, layers: {}, keys: {}, labels: null, cannyMask: null, ready: true };
let canvas = null;
const tick = () => new Promise((r) => setTimeout(r, 0));    // let frame requests in between

function setLayer(p, name, levels) {
  for (const l of p.layers[name] || []) for (const t of l.tiles) t.bitmap.close();
  p.layers[name] = levels;
}

async function open({ id, w, h }) {
  for (const name of ORDER) setLayer(photo, name, null);
  const p = photo = { id, w, h, layers: {}, keys: {}, labels: null, cannyMask: null, ready: false };
  try {
    const buf = await api.pixels(id);
    if (buf.byteLength !== w * h * 3) {
      throw new Error(`photo ${id}: the server sent ${buf.byteLength} bytes of pixels for a ${w}x${h} photo`);
    }
    await tick();
    if (p === photo) setLayer(p, "photo", await photoPyramid(new Uint8Array(buf), w, h));
  } finally { p.ready = true; }      // (a failed photo does not hold up the overlays)
  return [{}, []];
}

async function derive({ id, baseId, base, ops, canny }) {
  if (base !== undefined) { bases.clear(); bases.set(baseId, base); }
  if (!bases.has(baseId)) throw new Error("render worker: the starting annotation was not sent");
  const p = photo;
  if (p.id !== id) throw new Error(`render worker: photo ${id} is not open`);
  const r = await api.derive(id, bases.get(baseId), ops, canny);
  const n = p.w * p.h, out = { counts: r.counts, changed: false }, transfer = [];
  while (!p.ready && p === photo) await new Promise((ok) => setTimeout(ok, 20));    // the photo first
  const layers = [["regions", [r.labels.values, r.labels.lengths]], ["er", [r.e_r]], ["es", [r.e_s]]];
  if (r.e_canny) layers.push(["canny", [r.e_canny]]);
  for (const [name, runs] of layers) {
    const key = runsKey(id, name, ...runs);
    if (p.keys[name] === key) continue;           // drawn already
    await tick();
    if (p !== photo) return [out, transfer];
    if (name === "regions" && r.labels.values.every((v) => v === null)) {
      p.labels = null; setLayer(p, name, null);          // no region yet
    } else if (name === "regions") {
      p.labels = decodeLabels(r.labels, n);
      const rgba = labelsRGBA(p.labels, p.w, 90);
      await tick();
      if (p !== photo) return [out, transfer];
      setLayer(p, name, pyramid(rgba, p.w, p.h));
    } else {
      const mask = decodeMask(runs[0], n);
      if (name === "canny") {              // hidden at first: its tiles are made when it is shown
        out.canny = packBits(mask); transfer.push(out.canny.buffer);
        p.cannyMask = mask; setLayer(p, name, null);
      } else setLayer(p, name, maskPyramid(mask, p.w, p.h, COLOURS[name]));
    }
    p.keys[name] = key; out.changed = true;
  }
  return [out, transfer];
}

// The coarsest level still at least as fine as the screen's device pixels.
function level(levels, w, px) {
  let k = 0;
  while (k + 1 < levels.length && (w / levels[k + 1].w) * px <= 1) k++;
  return levels[k];
}

function frame({ id, cw, ch, dpr, scale, tx, ty, on }) {
  if (!canvas || canvas.width !== cw || canvas.height !== ch) canvas = new OffscreenCanvas(cw, ch);
  const ctx = canvas.getContext("2d", { willReadFrequently: true }), p = photo;
  if (p.id === id && on.canny && !p.layers.canny && p.cannyMask) setLayer(p, "canny", maskPyramid(p.cannyMask, p.w, p.h, COLOURS.canny));
  ctx.clearRect(0, 0, cw, ch);
  ctx.imageSmoothingEnabled = scale * dpr < 2;        // zoomed in: crisp pixels
  ctx.imageSmoothingQuality = "low";
  for (const name of ORDER) {
    if (p.id !== id || !on[name] || !p.layers[name]) continue;
    const lv = level(p.layers[name], p.w, scale * dpr);
    const fx = (p.w / lv.w) * scale * dpr, fy = (p.h / lv.h) * scale * dpr, ox = tx * dpr, oy = ty * dpr;
    for (const t of lv.tiles) {
      // Whole device pixels, so neighbouring tiles meet without a seam.
      const x0 = Math.round(ox + t.x * fx), x1 = Math.round(ox + (t.x + t.w) * fx);
      const y0 = Math.round(oy + t.y * fy), y1 = Math.round(oy + (t.y + t.h) * fy);
      if (x1 <= 0 || y1 <= 0 || x0 >= cw || y0 >= ch || x1 === x0 || y1 === y0) continue;
      // Only the part in sight (at a high zoom a tile is far larger than the canvas).
      const a = Math.max(0, x0), b = Math.min(cw, x1), c = Math.max(0, y0), d = Math.min(ch, y1);
      const sx = t.w / (x1 - x0), sy = t.h / (y1 - y0);
      ctx.drawImage(t.bitmap, (a - x0) * sx, (c - y0) * sy, (b - a) * sx, (d - c) * sy, a, c, b - a, d - c);
    }
  }
  const bitmap = canvas.transferToImageBitmap();
  return [{ bitmap }, [bitmap]];
}

// The region id at a pixel of the label map last derived (null: no region, or another photo).
function label({ id, index }) {
  const v = photo.id === id && photo.labels ? photo.labels[index] : undefined;
  return [{ value: v === undefined || v === NONE ? null : v }, []];
}

const HANDLERS = { open, derive, frame, label };

self.onmessage = async (e) => {
  const m = e.data;
  try {
    const [out, transfer] = await HANDLERS[m.type](m);
    self.postMessage({ seq: m.seq, ok: true, ...out }, transfer);
  } catch (err) {
    self.postMessage({ seq: m.seq, ok: false, error: err.message, status: err.status || 0 });
  }
};
