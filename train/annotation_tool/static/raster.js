// What the view shows, made in the render worker (no DOM): the photo's pixels and the server's
// run-length masks coloured into RGBA, then for each a pyramid of halved levels cut into tiles
// (ImageBitmaps). A frame draws the level nearest the screen's resolution and only the tiles in
// sight, so it costs about a screen's worth of pixels whatever the photo's size.

import { NONE } from "./api.js";
import { regionColour } from "./colours.js";

export const TILE = 512;
const CPU = { willReadFrequently: true };     // canvases in memory: the tiles are drawn on the CPU
const pack = (r, g, b, a) => ((a << 24) | (b << 16) | (g << 8) | r) >>> 0;      // little-endian RGBA

// The photo from its RGB bytes (the server's /pixels): full size exact, the smaller levels
// averaged by the browser's own (native) scaling.
export async function photoPyramid(rgb, w, h) {
  const n = w * h, px = new Uint32Array(n);
  for (let i = 0, o = 0; i < n; i++, o += 3) px[i] = pack(rgb[o], rgb[o + 1], rgb[o + 2], 255);
  let c = new OffscreenCanvas(w, h);
  c.getContext("2d", CPU).putImageData(new ImageData(new Uint8ClampedArray(px.buffer), w, h), 0, 0);
  const levels = [];
  for (;;) {
    const out = [];
    for (let y = 0; y < c.height; y += TILE) {
      for (let x = 0; x < c.width; x += TILE) {
        const tw = Math.min(TILE, c.width - x), th = Math.min(TILE, c.height - y);
        out.push({ x, y, w: tw, h: th, bitmap: await createImageBitmap(c, x, y, tw, th) });
      }
    }
    levels.push({ w: c.width, h: c.height, tiles: out });
    if (Math.max(c.width, c.height) <= TILE) return levels;
    const half = new OffscreenCanvas(Math.ceil(c.width / 2), Math.ceil(c.height / 2)), ctx = half.getContext("2d", CPU);
    ctx.imageSmoothingQuality = "medium";
    ctx.drawImage(c, 0, 0, half.width, half.height);
    c = half;
  }
}

// The label map: each id its colour at `alpha`, its outline opaque.
export function labelsRGBA(labels, w, alpha) {
  const n = labels.length, out = new Uint32Array(n), fill = new Map(), edge = new Map();
  for (let i = 0; i < n; i++) {
    const v = labels[i];
    if (v === NONE) continue;
    let c = fill.get(v);
    if (c === undefined) {
      const [r, g, b] = regionColour(v);
      c = pack(r, g, b, alpha); fill.set(v, c); edge.set(v, pack(r, g, b, 255));
    }
    const x = i % w;
    const outline = (x > 0 && labels[i - 1] !== v) || (x < w - 1 && labels[i + 1] !== v)
      || (i >= w && labels[i - w] !== v) || (i + w < n && labels[i + w] !== v);
    out[i] = outline ? edge.get(v) : c;
  }
  return new Uint8ClampedArray(out.buffer);
}

// Half size, keeping the most opaque pixel of each 2 x 2 block, so a one-pixel outline stays
// visible however far the view is zoomed out.
function halve(data, w, h) {
  const src = new Uint32Array(data.buffer, data.byteOffset, w * h);
  const w2 = Math.ceil(w / 2), h2 = Math.ceil(h / 2), out = new Uint32Array(w2 * h2);
  for (let y = 0; y < h2; y++) {
    const r0 = 2 * y * w, r1 = Math.min(h - 1, 2 * y + 1) * w;
    for (let x = 0; x < w2; x++) {
      const x0 = 2 * x, x1 = Math.min(w - 1, x0 + 1);
      let v = src[r0 + x0];
      const b = src[r0 + x1], c = src[r1 + x0], d = src[r1 + x1];
      if (b >>> 24 > v >>> 24) v = b;
      if (c >>> 24 > v >>> 24) v = c;
      if (d >>> 24 > v >>> 24) v = d;
      out[y * w2 + x] = v;
    }
  }
  return { data: new Uint8ClampedArray(out.buffer), w: w2, h: h2 };
}

function bitmap(rgba, tw, th) {
  const c = new OffscreenCanvas(tw, th);
  c.getContext("2d", CPU).putImageData(new ImageData(rgba, tw, th), 0, 0);
  return c.transferToImageBitmap();
}

// The level cut into TILE x TILE tiles; wholly transparent tiles are left out.
function tiles(data, w, h) {
  const px = new Uint32Array(data.buffer, data.byteOffset, w * h), out = [];
  for (let y = 0; y < h; y += TILE) {
    for (let x = 0; x < w; x += TILE) {
      const tw = Math.min(TILE, w - x), th = Math.min(TILE, h - y), sub = new Uint32Array(tw * th);
      let any = 0;
      for (let r = 0; r < th; r++) {
        const row = px.subarray((y + r) * w + x, (y + r) * w + x + tw);
        sub.set(row, r * tw);
        for (let i = 0; i < tw && !any; i++) any = row[i] >>> 24;
      }
      if (any) out.push({ x, y, w: tw, h: th, bitmap: bitmap(new Uint8ClampedArray(sub.buffer), tw, th) });
    }
  }
  return out;
}

// [{w, h, tiles}] of an RGBA layer (the regions), from full size down to one tile.
export function pyramid(rgba, w, h) {
  const levels = [];
  let cur = { data: rgba, w, h };
  for (;;) {
    levels.push({ w: cur.w, h: cur.h, tiles: tiles(cur.data, cur.w, cur.h) });
    if (Math.max(cur.w, cur.h) <= TILE) return levels;
    cur = halve(cur.data, cur.w, cur.h);
  }
}

// The same for a 0/1 mask in one colour, halved as a mask (a pixel is set if any of its 2 x 2 is,
// so a one-pixel edge stays visible zoomed out); only tiles with a set pixel are coloured.
export function maskPyramid(mask, w, h, rgba) {
  const colour = ((rgba[3] << 24) | (rgba[2] << 16) | (rgba[1] << 8) | rgba[0]) >>> 0, levels = [];
  let m = mask, lw = w, lh = h;
  for (;;) {
    const out = [];
    for (let y = 0; y < lh; y += TILE) {
      for (let x = 0; x < lw; x += TILE) {
        const tw = Math.min(TILE, lw - x), th = Math.min(TILE, lh - y);
        let sub = null;
        for (let r = 0; r < th; r++) {
          const o = (y + r) * lw + x;
          for (let i = 0; i < tw; i++) {
            if (m[o + i]) { if (!sub) sub = new Uint32Array(tw * th); sub[r * tw + i] = colour; }
          }
        }
        if (sub) out.push({ x, y, w: tw, h: th, bitmap: bitmap(new Uint8ClampedArray(sub.buffer), tw, th) });
      }
    }
    levels.push({ w: lw, h: lh, tiles: out });
    if (Math.max(lw, lh) <= TILE) return levels;
    const w2 = Math.ceil(lw / 2), h2 = Math.ceil(lh / 2), half = new Uint8Array(w2 * h2);
    for (let y = 0; y < lh; y++) for (let x = 0, o = y * lw; x < lw; x++) if (m[o + x]) half[(y >> 1) * w2 + (x >> 1)] = 1;
    m = half; lw = w2; lh = h2;
  }
}

// 0/1 per pixel -> 1 bit per pixel (pixel i is bit i & 7 of byte i >> 3).
export function packBits(mask) {
  const out = new Uint8Array((mask.length + 7) >> 3);
  for (let i = 0; i < mask.length; i++) if (mask[i]) out[i >> 3] |= 1 << (i & 7);
  return out;
}

// A fingerprint of a layer's runs (two 32-bit FNV-1a hashes), so an unchanged layer is not redrawn.
export function runsKey(photo, name, ...arrays) {
  let h1 = 0x811c9dc5, h2 = 0x01000193 ^ 0x5bd1e995;
  for (const arr of arrays) {
    for (let i = 0; i < arr.length; i++) {
      const v = arr[i] === null ? -2147483648 : arr[i];
      h1 = Math.imul(h1 ^ (v & 0xffff), 16777619); h1 = Math.imul(h1 ^ (v >>> 16), 16777619);
      h2 = Math.imul(h2 ^ v, 2246822519); h2 ^= h2 >>> 13;
    }
    h1 = Math.imul(h1 ^ arr.length, 16777619);
  }
  return `${photo}/${name}/${arrays.map((a) => a.length).join(",")}/${(h1 >>> 0).toString(16)}${(h2 >>> 0).toString(16)}`;
}
