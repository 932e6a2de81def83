// Shapes against the photo: image coordinates, pixel centres at integers, so the photo covers
// [-0.5, w - 0.5] x [-0.5, h - 0.5] (the annotation format's rule). Strokes and polygons drawn
// partly outside are cut at that border; nothing is moved onto it.

export const inside = (p, w, h) => p[0] >= -0.5 && p[0] <= w - 0.5 && p[1] >= -0.5 && p[1] <= h - 0.5;

const onPhoto = (p, w, h) => [Math.min(w - 0.5, Math.max(-0.5, p[0])), Math.min(h - 0.5, Math.max(-0.5, p[1]))];

// The part of segment a-b inside the photo as [t0, t1] (Liang-Barsky), or null.
function clipSegment(a, b, w, h) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  let t0 = 0, t1 = 1;
  for (const [p, q] of [[-dx, a[0] + 0.5], [dx, w - 0.5 - a[0]], [-dy, a[1] + 0.5], [dy, h - 0.5 - a[1]]]) {
    if (p === 0) { if (q < 0) return null; continue; }
    const t = q / p;
    if (p < 0) { if (t > t1) return null; t0 = Math.max(t0, t); } else { if (t < t0) return null; t1 = Math.min(t1, t); }
  }
  return [t0, t1];
}

const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];

// A stroke's pieces inside the photo: each a polyline (a single point for a click), in order.
export function clipPolyline(pts, w, h) {
  if (pts.length === 1) return inside(pts[0], w, h) ? [[pts[0]]] : [];
  const pieces = [];
  let piece = null;
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1], b = pts[i], c = clipSegment(a, b, w, h);
    if (!c) { piece = null; continue; }
    if (piece === null || c[0] > 0) { piece = [onPhoto(c[0] > 0 ? lerp(a, b, c[0]) : a, w, h)]; pieces.push(piece); }
    const q = onPhoto(c[1] < 1 ? lerp(a, b, c[1]) : b, w, h), last = piece[piece.length - 1];
    if (q[0] !== last[0] || q[1] !== last[1] || piece.length === 1) piece.push(q);
    if (c[1] < 1) piece = null;
  }
  return pieces;
}

// The polygon cut to the photo (Sutherland-Hodgman); [] if nothing of it is inside.
export function clipPolygon(pts, w, h) {
  const edges = [
    (p) => p[0] >= -0.5, (p) => p[0] <= w - 0.5, (p) => p[1] >= -0.5, (p) => p[1] <= h - 0.5];
  const cut = [
    (a, b) => lerp(a, b, (-0.5 - a[0]) / (b[0] - a[0])), (a, b) => lerp(a, b, (w - 0.5 - a[0]) / (b[0] - a[0])),
    (a, b) => lerp(a, b, (-0.5 - a[1]) / (b[1] - a[1])), (a, b) => lerp(a, b, (h - 0.5 - a[1]) / (b[1] - a[1]))];
  let out = pts;
  for (let k = 0; k < 4 && out.length; k++) {
    const src = out, keep = edges[k];
    out = [];
    for (let i = 0; i < src.length; i++) {
      const a = src[(i + src.length - 1) % src.length], b = src[i];
      if (keep(b)) { if (!keep(a)) out.push(cut[k](a, b)); out.push(b); } else if (keep(a)) out.push(cut[k](a, b));
    }
  }
  return dedupe(out.map((p) => onPhoto(p, w, h)));
}

export function area(pts) {
  let s = 0;
  for (let i = 0; i < pts.length; i++) {
    const a = pts[i], b = pts[(i + 1) % pts.length];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return Math.abs(s) / 2;
}

// Consecutive corners closer than `eps` px merged (a double-click adds the same corner twice).
export function dedupe(pts, eps = 0.5) {
  const out = pts.filter((p, i) => i === 0 || Math.hypot(p[0] - pts[i - 1][0], p[1] - pts[i - 1][1]) > eps);
  while (out.length > 1 && Math.hypot(out[0][0] - out[out.length - 1][0], out[0][1] - out[out.length - 1][1]) <= eps) out.pop();
  return out;
}

// Nearest point of segment a-b to p: {d: distance, p: the point}.
export function nearestOnSegment(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const t = l2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2));
  const q = [a[0] + t * dx, a[1] + t * dy];
  return { d: Math.hypot(p[0] - q[0], p[1] - q[1]), p: q };
}
