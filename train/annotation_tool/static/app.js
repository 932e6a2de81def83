// The page: one photo at a time, its edit log (undo / redo), saving, navigation and the panels.
// The state of a photo is {base: the annotation it started from, ops: edits since}; the server
// turns that into what the metric sees after every change (derive) and writes it on save.

import { api, decodeLabels, decodeMask } from "./api.js";
import { View, COLOURS, regionColour } from "./view.js";
import { Tools } from "./tools.js";
import { bindKeys, fillHelp } from "./keys.js";

const $ = (id) => document.getElementById(id);
const ORIGINS = { annotations: "the saved annotation", "start-from": "the --start-from annotation", none: "a blank annotation" };

class App {
  constructor() {
    this.settings = { tool: "polygon", erase: false, regionId: 1, brushWidth: 15, scribbleWidth: 3, snap: true, snapRadius: 4 };
    this.layersOn = { canny: false, regions: true, er: true, es: true };
    this.photos = []; this.index = -1; this.doc = null; this.lastCounts = null;
    this.inflight = 0; this.deriving = false; this.pending = false;
    const layers = { photo: $("photo"), regions: $("layer-regions"), canny: $("layer-canny"), es: $("layer-es"), er: $("layer-er") };
    this.view = new View($("stage"), $("world"), $("live"), layers);
    this.tools = new Tools(this.view, this.settings, (op) => this.push(op));
    this.tools.onPick = (id) => this.setRegionId(id);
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
    $("status").addEventListener("change", (e) => { this.setStatus(e.target.value); e.target.blur(); });
    $("photo-select").addEventListener("change", async (e) => {
      const i = Number(e.target.value); e.target.blur();
      if (!(await this.open(i))) e.target.value = String(this.index);
    });
    $("open-json").addEventListener("click", () => $("open-file").click());
    $("open-file").addEventListener("change", (e) => { const f = e.target.files[0]; e.target.value = ""; if (f) this.openJson(f); });
    $("help-button").addEventListener("click", () => this.toggleHelp());
    $("help-close").addEventListener("click", () => this.toggleHelp());
    window.addEventListener("beforeunload", (e) => { if (this.dirty()) { e.preventDefault(); e.returnValue = ""; } });
    fillHelp($("help-table"));
    bindKeys(this);
    this.setTool(this.settings.tool);
  }

  async start() {
    try {
      const r = await api.photos();
      this.photos = r.photos;
      $("annotations-dir").textContent = r.annotations_dir;
      this.fillPhotoList();
      const want = decodeURIComponent(location.hash.slice(1));
      let i = this.photos.findIndex((p) => p.id === want);
      if (i < 0) i = Math.max(0, this.photos.findIndex((p) => p.status !== "done"));
      await this.open(i);
    } catch (e) { this.error(e.message); }
  }

  fillPhotoList() {
    const sel = $("photo-select");
    sel.textContent = "";
    this.photos.forEach((p, i) => sel.add(new Option(`${p.id} · ${p.status}`, String(i))));
    if (this.index >= 0) sel.value = String(this.index);
  }

  // ------------------------------------------------------------ photos
  async open(i) {
    if (i < 0 || i >= this.photos.length || !(await this.confirmLeave())) return false;
    const id = this.photos[i].id;
    this.setSync(+1);
    try {
      const a = await api.annotation(id);
      const img = new Image();
      img.src = api.imageUrl(id);
      await img.decode();
      this.index = i;
      this.doc = { id, w: a.width, h: a.height, base: a.base, version: a.version, ops: [], redo: [], savedOps: [],
        baseChanged: false, status: a.status, savedStatus: a.status, fresh: true };
      this.tools.canny = null; this.tools.labels = null; this.tools.cancel();
      this.view.setSize(a.width, a.height);
      this.view.drawPhoto(img);
      $("photo-name").textContent = id; $("photo-select").value = String(i); $("status").value = a.status;
      history.replaceState(null, "", `#${encodeURIComponent(id)}`);
      const from = a.base ? `${ORIGINS[a.origin]} (source "${a.base.source}")` : ORIGINS[a.origin];
      if (a.error) this.error(a.error); else this.info(`Photo ${id}: started from ${from}.`);
      this.changed();
      return true;
    } catch (e) { this.error(e.message); return false; } finally { this.setSync(-1); }
  }

  go(step) { return this.open(this.index + step); }

  confirmLeave() {
    if (!this.dirty()) return Promise.resolve(true);
    return new Promise((resolve) => {
      $("guard-text").textContent = `Photo ${this.doc.id} has unsaved changes.`;
      $("guard").hidden = false;
      const done = async (how) => {
        $("guard").hidden = true;
        resolve(how === "save" ? await this.save() : how === "discard");
      };
      $("guard-save").onclick = () => done("save");
      $("guard-discard").onclick = () => done("discard");
      $("guard-cancel").onclick = () => done("cancel");
    });
  }

  async openJson(file) {
    let base;
    try { base = JSON.parse(await file.text()); } catch (e) { this.error(`${file.name}: not JSON (${e.message})`); return; }
    if (!this.doc || !(await this.confirmLeave())) return;
    this.setSync(+1);
    try {
      const r = await api.derive(this.doc.id, base, [], true);
      Object.assign(this.doc, { base, ops: [], redo: [], savedOps: [], baseChanged: true, fresh: true });
      this.render(r);
      this.info(`Started from ${file.name} (source "${base.source}"); save to keep it as a human annotation.`);
    } catch (e) { this.error(`${file.name} cannot be used: ${e.message}`); } finally { this.setSync(-1); this.updateDirty(); }
  }

  // ------------------------------------------------------------ edits
  push(op) { this.doc.ops.push(op); this.doc.redo = []; this.changed(); }

  undo() {
    if (this.tools.busy()) { this.tools.cancel(); return; }
    if (this.doc && this.doc.ops.length) { this.doc.redo.push(this.doc.ops.pop()); this.changed(); }
  }

  redo() { if (this.doc && this.doc.redo.length) { this.doc.ops.push(this.doc.redo.pop()); this.changed(); } }

  dirty() {
    const d = this.doc;
    if (!d) return false;
    return d.baseChanged || d.status !== d.savedStatus || d.ops.length !== d.savedOps.length
      || d.ops.some((o, i) => o !== d.savedOps[i]);
  }

  changed() { this.updateDirty(); this.refresh(); }

  updateDirty() {
    const dirty = this.dirty();
    $("dirty").hidden = !dirty; document.body.dataset.dirty = dirty ? "1" : "0";
    $("undo").disabled = !(this.doc && this.doc.ops.length); $("redo").disabled = !(this.doc && this.doc.redo.length);
  }

  // Ask the server what the metric sees; one request at a time, the latest state wins.
  refresh() { if (this.deriving) this.pending = true; else this.derive(); }

  async derive() {
    const doc = this.doc;
    this.deriving = true; this.setSync(+1);
    const t0 = performance.now();
    try {
      const r = await api.derive(doc.id, doc.base, doc.ops.slice(), !this.tools.canny);
      if (doc === this.doc) this.render(r);
      document.body.dataset.deriveMs = String(Math.round(performance.now() - t0));   // edit -> masks drawn
    } catch (e) { if (doc === this.doc) this.error(e.message); } finally {
      this.deriving = false;
      if (this.pending) { this.pending = false; this.derive(); }
      this.setSync(-1);
    }
  }

  render(r) {
    const n = this.doc.w * this.doc.h;
    this.tools.labels = decodeLabels(r.labels, n);
    this.view.drawLabels(this.tools.labels, 90);
    if (r.e_canny) { this.tools.canny = decodeMask(r.e_canny, n); this.view.drawMask("canny", this.tools.canny, COLOURS.canny); }
    this.view.drawMask("er", decodeMask(r.e_r, n), COLOURS.er);
    this.view.drawMask("es", decodeMask(r.e_s, n), COLOURS.es);
    for (const [name, on] of Object.entries(this.layersOn)) this.view.show(name, on);
    this.showCounts(r.counts);
    if (this.doc.fresh) { this.doc.fresh = false; this.newId(); }
  }

  showCounts(c) {
    this.lastCounts = c;
    $("count-regions").textContent = String(c.region_pixels); $("count-nregions").textContent = String(c.n_regions);
    $("count-er").textContent = String(c.e_r); $("count-es").textContent = String(c.e_s);
    $("count-canny").textContent = String(c.e_canny); $("count-scribbles").textContent = String(c.scribbles);
    const list = $("region-list");
    list.textContent = "";
    for (const [id, px] of Object.entries(c.regions)) {
      const li = document.createElement("li");
      const sw = document.createElement("span"); sw.className = "swatch"; sw.style.background = `rgb(${regionColour(Number(id)).join(",")})`;
      li.append(sw, `id ${id}: ${px} px`);
      li.dataset.id = id; li.classList.toggle("current", Number(id) === this.settings.regionId);
      li.addEventListener("click", () => this.setRegionId(Number(id)));
      if (Number(id) !== this.settings.regionId) {
        const m = document.createElement("button");
        m.className = "merge"; m.textContent = `merge into ${this.settings.regionId}`;
        m.title = "the two regions have one reflectance (Shift+Alt+click on the photo does the same)";
        m.addEventListener("click", (e) => { e.stopPropagation(); this.push({ op: "merge", id: Number(id), into: this.settings.regionId }); });
        li.append(m);
      }
      list.append(li);
    }
  }

  async save() {
    const doc = this.doc;
    if (!doc) return false;
    const ops = doc.ops.slice(), status = doc.status;
    this.setSync(+1);
    try {
      const r = await api.save(doc.id, doc.base, ops, status, doc.version);
      Object.assign(doc, { version: r.version, savedOps: ops, baseChanged: false, status: r.status, savedStatus: r.status });
      if (doc === this.doc) { $("status").value = r.status; this.showCounts(r.counts); }
      this.photos.find((p) => p.id === doc.id).status = r.status;
      this.fillPhotoList();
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
    if (this.lastCounts) this.showCounts(this.lastCounts);
    this.tools.draw();
  }

  // The next free id: above every id on the photo and in the edit log.
  newId() {
    const ids = Object.keys((this.lastCounts && this.lastCounts.regions) || {}).map(Number);
    for (const o of (this.doc ? this.doc.ops : [])) if (o.id !== undefined && o.id !== null) ids.push(o.id);
    this.setRegionId(ids.length ? Math.max(...ids) + 1 : 1);
  }

  changeWidth(d) {
    const s = this.settings;
    if (s.tool === "scribble") { s.scribbleWidth = Math.max(1, s.scribbleWidth + d); $("scribble-width").value = String(s.scribbleWidth); }
    else { s.brushWidth = Math.max(1, Math.round(s.brushWidth * (d > 0 ? 1.25 : 0.8))); $("brush-width").value = String(s.brushWidth); }
    this.tools.draw();
  }

  setStatus(st) { if (this.doc) { this.doc.status = st; $("status").value = st; this.updateDirty(); } }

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
