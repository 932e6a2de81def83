// The side panel's lists and the page's dialogs: pixel counts and regions, the photo list with its
// progress ("12 / 100 done"), the unsaved-changes guard, and the offer of an autosaved draft.

import { regionColour } from "./colours.js";

const $ = (id) => document.getElementById(id);

export function showCounts(app, c) {
  app.lastCounts = c;
  $("count-regions").textContent = String(c.region_pixels); $("count-nregions").textContent = String(c.n_regions);
  $("count-er").textContent = String(c.e_r); $("count-es").textContent = String(c.e_s);
  $("count-canny").textContent = String(c.e_canny); $("count-scribbles").textContent = String(c.scribbles);
  const list = $("region-list"), current = app.settings.regionId;
  list.textContent = "";
  for (const [id, px] of Object.entries(c.regions)) {
    const li = document.createElement("li");
    const sw = document.createElement("span"); sw.className = "swatch"; sw.style.background = `rgb(${regionColour(Number(id)).join(",")})`;
    li.append(sw, `id ${id}: ${px} px`);
    li.dataset.id = id; li.classList.toggle("current", Number(id) === current);
    li.addEventListener("click", () => app.setRegionId(Number(id)));
    if (Number(id) !== current) {
      const m = document.createElement("button");
      m.className = "merge"; m.textContent = `merge into ${current}`;
      m.title = "the two regions have one reflectance (Shift+Alt+click on the photo does the same)";
      m.addEventListener("click", (e) => { e.stopPropagation(); app.push([{ op: "merge", id: Number(id), into: app.settings.regionId }]); });
      li.append(m);
    }
    list.append(li);
  }
}

export function fillPhotoList(app) {
  const sel = $("photo-select");
  sel.textContent = "";
  app.photos.forEach((p, i) => sel.add(new Option(`${p.id} · ${p.status}`, String(i))));
  if (app.index >= 0) sel.value = String(app.index);
  const done = app.photos.filter((p) => p.status === "done").length;
  $("progress").textContent = `${done} / ${app.photos.length} done`;
}

// Save / Discard / Cancel before leaving a photo with unsaved changes; resolves true to go on.
export function confirmLeave(app) {
  const doc = app.doc;
  if (!doc || !doc.dirty()) return Promise.resolve(true);
  return new Promise((resolve) => {
    $("guard-text").textContent = `Photo ${doc.id} has unsaved changes.`;
    $("guard").hidden = false;
    const done = async (how) => {
      $("guard").hidden = true;
      if (how === "save") { resolve(await app.save()); return; }
      if (how === "discard") { doc.revert(); app.autosave.flush(doc); }
      resolve(how === "discard");
    };
    $("guard-save").onclick = () => done("save");
    $("guard-discard").onclick = () => done("discard");
    $("guard-cancel").onclick = () => done("cancel");
  });
}

// A draft autosaved by a page that was closed (or crashed) before saving: restore or discard it.
export function offerDraft(app, doc, a) {
  const d = a.draft, n = d.ops.length, when = new Date(d.saved_at).toLocaleString();
  const changed = d.version !== a.version
    ? " The saved annotation changed after this draft was written: restoring and saving replaces it (the replaced version is kept in history)."
    : "";
  $("draft-text").textContent = `Photo ${doc.id} has an autosaved draft from ${when} with ${n} edit${n === 1 ? "" : "s"} `
    + `(status ${d.status}) that was never saved.${changed}`;
  $("draft").hidden = false;
  const close = () => { $("draft").hidden = true; $("draft-restore").onclick = null; $("draft-discard").onclick = null; };
  $("draft-restore").onclick = () => {
    close();
    if (doc !== app.doc) return;
    doc.restore(d);
    $("status").value = doc.status;
    app.changed();
    app.info(`Restored the draft of ${doc.id} (${n} edits); save to keep it.`);
  };
  $("draft-discard").onclick = async () => {
    close();
    app.setSync(+1);
    try { await app.autosave.discardOffered(doc, d); app.info(`Discarded the draft of ${doc.id}.`); } catch (e) {
      app.error(e.message);
    } finally { app.setSync(-1); }
  };
}

export function closeDraftOffer() { $("draft").hidden = true; }
