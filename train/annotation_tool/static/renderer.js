// The page's side of the render worker (render-worker.js): requests as promises.

export class Renderer {
  constructor(onFailure) {
    this.worker = new Worker(new URL("./render-worker.js", import.meta.url), { type: "module" });
    this.seq = 0; this.waiting = new Map(); this.sentBase = null;
    this.worker.onmessage = (e) => {
      const m = e.data, w = this.waiting.get(m.seq);
      if (!w) return;
      this.waiting.delete(m.seq);
      if (m.ok) w.resolve(m); else w.reject(Object.assign(new Error(m.error), { status: m.status }));
    };
    this.worker.onerror = (e) => {
      onFailure(`the page's render worker failed (${e.message || "it did not load"}); reload the page`);
      for (const w of this.waiting.values()) w.reject(new Error("the render worker failed"));
      this.waiting.clear();
    };
  }

  request(msg, transfer = []) {
    const seq = ++this.seq;
    return new Promise((resolve, reject) => {
      this.waiting.set(seq, { resolve, reject });
      this.worker.postMessage({ ...msg, seq }, transfer);
    });
  }

  // Forget the last photo; resolves when this one's pixels are in.
  open(id, w, h) { return this.request({ type: "open", id, w, h }); }

  // {counts, changed (whether anything to draw changed), canny? (bits, raster.packBits)}
  derive(doc, canny) {
    const msg = { type: "derive", id: doc.id, baseId: doc.baseId, ops: doc.ops(), canny };
    if (this.sentBase !== doc.baseId) { msg.base = doc.base; this.sentBase = doc.baseId; }
    return this.request(msg);
  }

  // {bitmap}: the view {cw, ch, dpr, scale, tx, ty, on: {layer: shown}} of photo `id`.
  frame(id, view) { return this.request({ type: "frame", id, ...view }); }

  // The region id at pixel `index` of the photo's label map last derived (null: none).
  async label(id, index) { return (await this.request({ type: "label", id, index })).value; }
}
