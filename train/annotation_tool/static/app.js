// The page: one photo at a time (the one #id in the URL names), its edit log (undo / redo, kept per
// photo while the page is open), autosave, saving, navigation and progress.
// The state of a photo is {base: the annotation it started from, steps: edits since} (doc.js); the
// server turns that into what the metric sees after every change (derive, via the render worker,
// which also draws it) and writes it on save.

import { api } from "./api.js";
import { View } from "./view.js";
import { Renderer } from "./renderer.js";
import { Tools } from "./tools.js";
import { Autosave, Doc, newBaseId } from "./doc.js";
import { bindKeys, fillHelp } from "./keys.js";
import { closeDraftOffer, confirmLeave, fillPhotoList, offerDraft, showCounts } from "./panels.js";

const $ = (id) => document.getElementById(id);
const ORIGINS = { annotations: "the saved annotation", "start-from": "the --start-from annotation", none: "a blank annotation" };

class App {
  constructor() {
    this.settings = { tool: "polygon", erase: false, regionId: 1, brushWidth: 15, scribbleWidth: 3, snap: true, snapRadius: 4 };
    this.layersOn = { canny: false, regions: true, er: true, es: true };
    this.photos = []; this.index = -1; this.doc = null; this.docs = new Map(); this.lastCounts = null;
    this.inflight = 0; this.deriving = false; this.pending = false; this.opening = false;
    this.renderer = new Renderer((msg) => this.error(msg));
    this.view = new View($("stage"), $("world"), $("view"), $("live"),
      (view) => (this.doc ? this.renderer.frame(this.doc.id, view) : Promise.resolve(null)));
    this.tools = new Tools(this.view, this.settings, {
      commit: (ops) => this.push(ops), replace: (step, ops) => this.replace(step, ops),
      say: (text, isError) => (isError ? this.error(text) : this.info(text)), newId: () => this.newId(),
      pick: (id) => this.setRegionId(id), labelAt: (index) => this.labelAt(index),
    });
    this.autosave = new Autosave(this);
    this.wire();
  }

  // ------------------------------------------------------------ wiring
  wire() {
    document.querySelectorAll("button[data-tool]").forEach((b) => b.addEventListener("click", () => this.setTool(b.dataset.tool)));
    for (const name of ["erase", "snap"]) $(name).addEventListener("change", (e) => { this.settings[name] = e.target.checked; this.tools.draw(); });
    for (const name of Object.keys(this.layersOn)) $(`show-${name}`).addEventListener("change", (e) => this.setLayer(name, e.target.checked));
    $("region-id").addEventListener("change", (e) => this.setRegionId(parseInt(e.target.value, 10) || 1));
    $("brush-width").addEventListener("change", (e) => { this.settings.brushWidth = Math.max(1, Number(e.target.value) || 1); });
    $("scribble-width").addEventListener("change", (e) => { this.settings.scribbleWidth = Math.max(0.5, Number(e.target.value) || 1); });
    $("new-id").addEventListener("click", () => this.newId());
    $("undo").addEventListener("click", () => this.undo());
    $("redo").addEventListener("click", () => this.redo());
    $("save").addEventListener("click", () => this.save());
    $("prev").addEventListener("click", () => this.go(-1));
    $("next").addEventListener("click", () => this.go(1));
    $("next-unfinished").addEventListener("click", () => this.nextUnfinished());
    $("status").addEventListener("change", (e) => { this.setStatus(e.target.value); e.target.blur(); });
    $("photo-select").addEventListener("change", async (e) => {
      const i = Number(e.target.value); e.target.blur();
      if (!(await this.open(i))) e.target.value = String(this.index);
    });
    $("open-json").addEventListener("click", () => $("open-file").click());
    $("open-file").addEventListener("change", (e) => { const f = e.target.files[0]; e.target.value = ""; if (f) this.openJson(f); });
    $("help-button").addEventListener("click", () => this.toggleHelp());
    $("help-close").addEventListener("click", () => this.toggleHelp());
    window.addEventListener("beforeunload", (e) => { if (this.doc && this.doc.dirty()) { e.preventDefault(); e.returnValue = ""; } });
    window.addEventListener("hashchange", () => this.followHash());
    fillHelp($("help-table"));
    bindKeys(this);
    this.setTool(this.settings.tool);
  }

  async start() {
    try {
      const r = await api.photos();
      this.photos = r.photos;
      $("annotations-dir").textContent = r.annotations_dir;
      fillPhotoList(this);
      let i = this.photos.findIndex((p) => p.id === this.hashId());
      if (i < 0) i = Math.max(0, this.photos.findIndex((p) => p.status !== "done"));
      await this.open(i);
    } catch (e) { this.error(e.message); }
  }

  hashId() { return decodeURIComponent(location.hash.slice(1)); }

  setHash() { if (this.doc) history.replaceState(null, "", `#${encodeURIComponent(this.doc.id)}`); }

  // The URL's #id was changed (typed, or back / forward): open that photo, or say why not.
  async followHash() {
    const want = this.hashId();
    if (this.opening || (this.doc && want === this.doc.id)) return;
    const i = this.photos.findIndex((p) => p.id === want);
    if (i < 0) {
      this.error(`There is no photo #${want} in this folder; staying on ${this.doc ? this.doc.id : "none"}.`);
      this.setHash();
      return;
    }
    if (!(await this.open(i))) this.setHash();
  }

  // ------------------------------------------------------------ photos
  async open(i) {
    if (i < 0 || i >= this.photos.length || this.opening) return false;
    this.tools.cancel();
    if (!(await confirmLeave(this))) return false;
    const id = this.photos[i].id;
    this.opening = true; this.setSync(+1);
    try {
      const a = await api.annotation(id);
      let doc = this.docs.get(id), note = "";
      if (doc && doc.version !== a.version) {
        doc = null; note = " Its file changed on disk since this page last had it, so its undo history here starts again.";
      }
      const kept = Boolean(doc);
      if (!doc) { doc = new Doc(id, a); this.docs.set(id, doc); }
      const pixels = this.renderer.open(id, a.width, a.height);
      closeDraftOffer();
      Object.assign(this, { index: i, doc, lastCounts: null });
      this.tools.canny = null; this.tools.cancel();
      this.view.setSize(a.width, a.height);
      $("photo-name").textContent = id; $("photo-select").value = String(i); $("status").value = doc.status;
      document.body.dataset.draft = doc.draftState;
      this.setHash();
      const from = a.base ? `${ORIGINS[a.origin]} (source "${a.base.source}")` : ORIGINS[a.origin];
      if (a.error) this.error(a.error);
      else if (a.draft_error) this.error(a.draft_error);
      else this.info(kept ? `Photo ${id}: your edits and their undo history are as you left them.`
        : `Photo ${id}: started from ${from}.${note}`);
      this.updateDirty(); this.refresh();
      await pixels;
      if (doc === this.doc) this.view.refresh();
      if (!kept && a.draft) offerDraft(this, doc, a);
      return true;
    } catch (e) { this.error(e.message); return false; } finally { this.opening = false; this.setSync(-1); }
  }

  go(step) { return this.open(this.index + step); }

  // The next photo (after this one, wrapping round) not marked done.
  nextUnfinished() {
    const n = this.photos.length;
    for (let k = 1; k < n; k++) {
      const j = (this.index + k) % n;
      if (this.photos[j].status !== "done") return this.open(j);
    }
    const left = this.photos[this.index] && this.photos[this.index].status !== "done";
    this.info(left ? `This is the only photo not done (${n - 1} / ${n} done).` : `All ${n} photos are done.`);
    return Promise.resolve(false);
  }

  async openJson(file) {
    let base;
    try { base = JSON.parse(await file.text()); } catch (e) { this.error(`${file.name}: not JSON (${e.message})`); return; }
    if (!this.doc) return;
    this.tools.cancel();
    if (!(await confirmLeave(this))) return;
    this.setSync(+1);
    const doc = this.doc;
    try {
      const probe = { id: doc.id, w: doc.w, h: doc.h, baseId: newBaseId(), base, ops: () => [] };
      const r = await this.renderer.derive(probe, !this.tools.canny);
      doc.setBase(base, probe.baseId);
      this.render(r);
      this.autosave.touch(doc);
      this.info(`Started from ${file.name} (source "${base.source}"); save to keep it as a human annotation.`);
    } catch (e) { this.error(`${file.name} cannot be used: ${e.message}`); } finally { this.setSync(-1); this.updateDirty(); }
  }

  // The region id under a pixel of the current photo, as last derived (null: none).
  async labelAt(index) {
    const doc = this.doc;
    try { return doc ? await this.renderer.label(doc.id, index) : null; } catch (e) { this.error(e.message); return null; }
  }

  // ------------------------------------------------------------ edits
  push(ops) { const step = this.doc.push(ops); this.changed(); return step; }

  replace(step, ops) { const s = this.doc.replaceLast(step, ops); if (s) this.changed(); return s; }

  undo() {
    if (this.tools.undo()) return;
    if (this.doc && this.doc.undo()) this.changed();
  }

  redo() { this.tools.cancel(); if (this.doc && this.doc.redoStep()) this.changed(); }

  changed() { this.updateDirty(); this.refresh(); this.autosave.touch(this.doc); }

  updateDirty() {
    const d = this.doc, dirty = Boolean(d && d.dirty());
    $("dirty").hidden = !dirty; document.body.dataset.dirty = dirty ? "1" : "0";
    $("undo").disabled = !(d && d.steps.length); $("redo").disabled = !(d && d.redo.length);
  }

  // Ask the server what the metric sees; one request at a time, the latest state wins.
  refresh() { if (this.deriving) this.pending = true; else this.derive(); }

  async derive() {
    const doc = this.doc;
    this.deriving = true; this.setSync(+1);
    const t0 = performance.now();
    try {
      const r = await this.renderer.derive(doc, !this.tools.canny);
      if (doc === this.doc) this.render(r);
      document.body.dataset.deriveMs = String(Math.round(performance.now() - t0));   // edit -> masks drawn
    } catch (e) { if (doc === this.doc) this.error(e.message); } finally {
      this.deriving = false;
      if (this.pending) { this.pending = false; this.derive(); }
      this.setSync(-1);
    }
  }

  render(r) {
    if (r.canny) this.tools.canny = r.canny;
    if (r.changed) this.view.refresh();
    showCounts(this, r.counts);
    if (this.doc.regionId === null) this.newId(); else if (this.doc.regionId !== this.settings.regionId) this.setRegionId(this.doc.regionId);
  }

  async save() {
    const doc = this.doc;
    if (!doc) return false;
    const steps = doc.steps.slice(), status = doc.status, base = doc.base;
    this.setSync(+1);
    try {
      const r = await this.autosave.exclusive(doc, () => api.save(doc.id, base, steps.flat(), status, doc.version, doc.draftToken));
      doc.markSaved(r.version, r.status, steps);
      this.autosave.saved(doc);
      if (doc === this.doc) { $("status").value = r.status; showCounts(this, r.counts); }
      this.photos.find((p) => p.id === doc.id).status = r.status;
      fillPhotoList(this);
      this.info(`Saved ${r.path} (${r.status}).`);
      return true;
    } catch (e) { this.error(`Not saved: ${e.message}`); return false; } finally { this.setSync(-1); this.updateDirty(); }
  }

  // ------------------------------------------------------------ settings
  setTool(t) {
    this.settings.tool = t; this.tools.cancel();
    document.querySelectorAll("button[data-tool]").forEach((b) => b.setAttribute("aria-pressed", String(b.dataset.tool === t)));
    $("stage").dataset.tool = t;
  }

  toggle(name) { this.settings[name] = !this.settings[name]; $(name).checked = this.settings[name]; this.tools.draw(); }

  setLayer(name, on) { this.layersOn[name] = on; $(`show-${name}`).checked = on; this.view.show(name, on); }

  toggleLayer(name) { this.setLayer(name, !this.layersOn[name]); }

  setRegionId(id) {
    this.settings.regionId = id; $("region-id").value = String(id);
    if (this.doc) this.doc.regionId = id;
    if (this.lastCounts) showCounts(this, this.lastCounts);
    this.tools.draw();
  }

  // The next free id: above every id on the photo and in the edit log.
  newId() {
    const ids = Object.keys((this.lastCounts && this.lastCounts.regions) || {}).map(Number);
    for (const o of (this.doc ? this.doc.ops() : [])) if (o.id !== undefined && o.id !== null) ids.push(o.id);
    this.setRegionId(ids.length ? Math.max(...ids) + 1 : 1);
  }

  changeWidth(d) {
    const s = this.settings;
    if (s.tool === "scribble") { s.scribbleWidth = Math.max(1, s.scribbleWidth + d); $("scribble-width").value = String(s.scribbleWidth); }
    else { s.brushWidth = Math.max(1, Math.round(s.brushWidth * (d > 0 ? 1.25 : 0.8))); $("brush-width").value = String(s.brushWidth); }
    this.tools.draw();
  }

  setStatus(st) {
    if (!this.doc) return;
    this.doc.status = st; $("status").value = st;
    this.updateDirty(); this.autosave.touch(this.doc);
  }

  toggleHelp() { $("help").hidden = !$("help").hidden; }

  escape() { if (!$("help").hidden) this.toggleHelp(); else this.tools.cancel(); }

  // ------------------------------------------------------------ messages
  setSync(d) {
    this.inflight += d;
    document.body.dataset.sync = this.inflight > 0 ? "busy" : "idle";
    $("busy").hidden = this.inflight === 0;
  }

  info(text) { const m = $("message"); m.textContent = text; m.className = "info"; }

  error(text) { const m = $("message"); m.textContent = text; m.className = "error"; }
}

window.annotator = new App();
window.annotator.start();
