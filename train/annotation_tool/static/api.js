// The server's JSON API (train/annotation_tool/server.py) and the run-length codes it answers with.

export const NONE = -2147483648;   // "no region" in a decoded label map (as in edits.py)

export class ApiError extends Error {
  constructor(message, status) { super(message); this.status = status; }
}

async function call(url, body) {
  const init = body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  };
  let r;
  try {
    r = await fetch(url, init);
  } catch (e) {
    throw new ApiError(`the annotation server does not answer (${e.message}); is it still running?`, 0);
  }
  const text = await r.text();
  let data = null;
  try { data = JSON.parse(text); } catch (e) { data = null; }
  if (!r.ok) throw new ApiError((data && data.error) || text || `HTTP ${r.status}`, r.status);
  return data;
}

const photoUrl = (id, what) => `/api/photos/${encodeURIComponent(id)}/${what}`;

export const api = {
  photos: () => call("/api/photos"),
  annotation: (id) => call(photoUrl(id, "annotation")),
  derive: (id, base, ops, canny) => call(photoUrl(id, "derive"), { base, ops, canny }),
  save: (id, base, ops, status, version) => call(photoUrl(id, "save"), { base, ops, status, version }),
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
