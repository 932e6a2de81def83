// The server's JSON API (train/annotation_tool/server.py) and the run-length codes it answers with.
// No DOM here: the render worker (render-worker.js) uses it too.

export const NONE = -2147483648;   // "no region" in a decoded label map (as in edits.py)

export class ApiError extends Error {
  constructor(message, status) { super(message); this.status = status; }
}

async function request(url, body) {
  const init = body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  };
  try {
    return await fetch(url, init);
  } catch (e) {
    throw new ApiError(`the annotation server does not answer (${e.message}); is it still running?`, 0);
  }
}

function failure(r, text) {
  let data = null;
  try { data = JSON.parse(text); } catch (e) { data = null; }
  return new ApiError((data && data.error) || text || `HTTP ${r.status}`, r.status);
}

async function call(url, body) {
  const r = await request(url, body);
  const text = await r.text();
  if (!r.ok) throw failure(r, text);
  try { return JSON.parse(text); } catch (e) { throw new ApiError(`${url}: the server's answer is not JSON`, r.status); }
}

async function bytes(url) {
  const r = await request(url);
  if (!r.ok) throw failure(r, await r.text());
  return r.arrayBuffer();
}

const photoUrl = (id, what) => `/api/photos/${encodeURIComponent(id)}/${what}`;

export const api = {
  photos: () => call("/api/photos"),
  annotation: (id) => call(photoUrl(id, "annotation")),
  pixels: (id) => bytes(photoUrl(id, "pixels")),          // height x width x RGB
  derive: (id, base, ops, canny) => call(photoUrl(id, "derive"), { base, ops, canny }),
  save: (id, base, ops, status, version, draft) => call(photoUrl(id, "save"), { base, ops, status, version, draft }),
  draft: (id, body) => call(photoUrl(id, "draft"), body),
  discardDraft: (id, expect) => call(photoUrl(id, "draft/discard"), { expect }),
  imageUrl: (id) => photoUrl(id, "image"),
};

// Binary RLE (counts alternate 0 and 1 runs, starting with 0) -> Uint8Array of 0/1, row-major.
export function decodeMask(counts, n) {
  const out = new Uint8Array(n);
  let at = 0;
  for (let i = 0; i < counts.length; i++) {
    if (i % 2 === 1) out.fill(1, at, at + counts[i]);
    at += counts[i];
  }
  return out;
}

// {values, lengths} runs of region ids (null = none) -> Int32Array label map.
export function decodeLabels(runs, n) {
  const out = new Int32Array(n);
  let at = 0;
  for (let i = 0; i < runs.values.length; i++) {
    const v = runs.values[i];
    out.fill(v === null ? NONE : v, at, at + runs.lengths[i]);
    at += runs.lengths[i];
  }
  return out;
}
