// One photo's annotation as the page edits it, and its autosaved draft.
// A Doc is {base: the annotation it started from, steps: the undo steps since (each a list of
// edits, e.g. the pieces of a stroke cut at the photo's border)}; the page keeps one per photo for
// as long as it is open, so undo / redo survive going to another photo and back.
// Autosave writes the unsaved state as a draft (server: drafts.py) a few seconds after an edit; a
// page that reopens the photo offers it back. Draft writes and saves of one photo run in order.

import { api } from "./api.js";

export const DRAFT_DELAY_MS = 2000;
let baseIds = 0;
export const newBaseId = () => ++baseIds;      // names a starting annotation for the render worker

export class Doc {
  constructor(id, a) {
    Object.assign(this, { id, w: a.width, h: a.height, base: a.base, savedBase: a.base, baseId: ++baseIds,
      version: a.version, steps: [], redo: [], savedSteps: [], baseChanged: false, status: a.status,
      savedStatus: a.status, regionId: null, draftToken: null, draftTimer: 0, draftBlocked: false,
      draftState: "none", chain: Promise.resolve() });
  }

  ops() { return this.steps.flat(); }

  push(ops) { this.steps.push(ops); this.redo = []; return ops; }

  // Replace the last step (a polygon whose corners were moved); null if `old` is no longer last.
  replaceLast(old, ops) {
    if (!this.steps.length || this.steps[this.steps.length - 1] !== old) return null;
    this.steps[this.steps.length - 1] = ops; this.redo = [];
    return ops;
  }

  undo() { if (!this.steps.length) return false; this.redo.push(this.steps.pop()); return true; }

  redoStep() { if (!this.redo.length) return false; this.steps.push(this.redo.pop()); return true; }

  dirty() {
    return this.baseChanged || this.status !== this.savedStatus || this.steps.length !== this.savedSteps.length
      || this.steps.some((s, i) => s !== this.savedSteps[i]);
  }

  markSaved(version, status, steps) {
    Object.assign(this, { version, status, savedStatus: status, savedSteps: steps, savedBase: this.base, baseChanged: false });
  }

  setBase(base, baseId = newBaseId()) {
    Object.assign(this, { base, baseId, steps: [], redo: [], savedSteps: [], baseChanged: true });
  }

  // "Discard changes": back to what was last saved (the undo history up to there stays).
  revert() {
    if (this.base !== this.savedBase) this.baseId = ++baseIds;
    Object.assign(this, { base: this.savedBase, steps: this.savedSteps.slice(), redo: [], status: this.savedStatus, baseChanged: false });
  }

  // A draft written by a page that closed without saving (server: drafts.py), as undo steps again.
  restore(draft) {
    const steps = [];
    let at = 0;
    for (const n of draft.steps) { steps.push(draft.ops.slice(at, at + n)); at += n; }
    Object.assign(this, { base: draft.base, baseId: ++baseIds, steps, redo: [], savedSteps: [], baseChanged: true,
      status: draft.status, draftToken: draft.token });
  }
}

function randomToken() {
  const b = crypto.getRandomValues(new Uint8Array(16));
  return Array.from(b, (x) => x.toString(16).padStart(2, "0")).join("");
}

export class Autosave {
  // page: {doc, error(text)}
  constructor(page) { this.page = page; this.token = randomToken(); }

  // After an edit: write the draft DRAFT_DELAY_MS later (edits meanwhile go with it).
  touch(doc) {
    if (!doc || doc.draftBlocked) return;
    this.state(doc, doc.dirty() || doc.draftToken ? "pending" : "none");
    if (!doc.draftTimer) doc.draftTimer = setTimeout(() => { doc.draftTimer = 0; this.flush(doc); }, DRAFT_DELAY_MS);
  }

  // Run `fn` after the photo's earlier draft writes and saves (and before later ones).
  exclusive(doc, fn) {
    const run = doc.chain.then(fn);
    doc.chain = run.catch(() => {});
    return run;
  }

  flush(doc) { return this.exclusive(doc, () => this.write(doc)); }

  async write(doc) {
    if (doc.draftBlocked) return;
    try {
      if (doc.dirty()) {
        const r = await api.draft(doc.id, { token: this.token, expect: doc.draftToken, base: doc.base, ops: doc.ops(),
          steps: doc.steps.map((s) => s.length), status: doc.status, version: doc.version });
        doc.draftToken = r.token;
        this.state(doc, "saved");
      } else {
        if (doc.draftToken) await api.discardDraft(doc.id, doc.draftToken);
        doc.draftToken = null;
        this.state(doc, "none");
      }
    } catch (e) {
      if (e.status === 409) doc.draftBlocked = true;
      this.state(doc, e.status === 409 ? "conflict" : "error");
      if (doc === this.page.doc) this.page.error(`Autosave: ${e.message}`);
    }
  }

  // A save removed this page's draft on the server.
  saved(doc) { doc.draftToken = null; if (!doc.dirty()) this.state(doc, "none"); }

  // "Discard" in the draft offer: the other page's draft goes.
  async discardOffered(doc, draft) {
    await this.exclusive(doc, () => api.discardDraft(doc.id, draft.token));
    doc.draftToken = null; this.state(doc, "none");
  }

  state(doc, s) {
    doc.draftState = s;
    if (doc === this.page.doc) document.body.dataset.draft = s;
  }
}
