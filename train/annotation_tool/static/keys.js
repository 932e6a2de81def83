// Keyboard shortcuts: one table, used both to handle keys and to fill the help panel (so the
// panel lists exactly what is bound).

const key = (k) => (e) => !e.ctrlKey && !e.metaKey && !e.altKey && e.key.toLowerCase() === k;
const ctrl = (k, shift = false) => (e) => (e.ctrlKey || e.metaKey) && e.shiftKey === shift && e.key.toLowerCase() === k;

export const SHORTCUTS = [
  ["P", "polygon region: click corners; Enter, double-click or a click on the first corner closes it "
    + "(it is a region at once, and stays editable until committed)", key("p"), (a) => a.setTool("polygon")],
  ["drag a corner / an edge", "move the corner / insert one (polygon closed, not yet committed)", null, null],
  ["Delete or Backspace", "remove the polygon corner under the cursor (while drawing: the last one)",
    (e) => key("delete")(e) || key("backspace")(e), (a) => a.tools.removeCorner()],
  ["Enter; Shift+Enter", "close the polygon; again: commit it. A new region id follows each polygon, "
    + "unless Shift is held as it closes", key("enter"), (a, e) => a.tools.enter(e.shiftKey)],
  ["B", "brush region (drag)", key("b"), (a) => a.setTool("brush")],
  ["R", "E_R scribble on reflectance-only Canny edges (drag)", key("r"), (a) => a.setTool("scribble")],
  ["H", "pan tool (or hold Space, or drag with the middle / right button)", key("h"), (a) => a.setTool("pan")],
  ["E", "toggle erase: the region tools clear regions, the scribble tool cuts E_R", key("e"), (a) => a.toggle("erase")],
  ["N", "new region id (the next region starts a new constant-reflectance region)", key("n"), (a) => a.newId()],
  ["Alt+click", "take the region id under the cursor (add to that region)", null, null],
  ["Shift+Alt+click", "merge the region under the cursor into the current id (one reflectance split in two)", null, null],
  ["[ / ]", "thinner / wider brush or scribble", (e) => key("[")(e) || key("]")(e),
    (a, e) => a.changeWidth(e.key === "]" ? 1 : -1)],
  ["S", "snap scribbles to the nearest Canny pixel (preview shows the E_R pixels to be)", key("s"), (a) => a.toggle("snap")],
  ["1 2 3 4", "show / hide Canny, regions, E_R, E_S", (e) => /^[1-4]$/.test(e.key) && !e.ctrlKey && !e.altKey,
    (a, e) => a.toggleLayer(["canny", "regions", "er", "es"][Number(e.key) - 1])],
  ["+ / −, wheel", "zoom in / out (the wheel zooms at the cursor)", (e) => ["+", "=", "-"].includes(e.key) && !e.ctrlKey,
    (a, e) => a.view.zoomCentre(e.key === "-" ? 1 / 1.25 : 1.25)],
  ["0 or F", "fit the photo", (e) => key("0")(e) || key("f")(e), (a) => a.view.fit()],
  ["Ctrl+Z", "undo (while a polygon is edited: its last corner change)", ctrl("z"), (a) => a.undo()],
  ["Ctrl+Shift+Z or Ctrl+Y", "redo", (e) => ctrl("z", true)(e) || ctrl("y")(e), (a) => a.redo()],
  ["Esc", "drop the shape being drawn (a closed polygon stays, committed); close this panel", key("escape"), (a) => a.escape()],
  ["Ctrl+S", "save (validated by the server; the page shows any error)", ctrl("s"), (a) => a.save()],
  ["D", "mark the photo done (saved with the next save)", key("d"), (a) => a.setStatus("done")],
  [", / .", "previous / next photo (asks first if there are unsaved changes)", (e) => key(",")(e) || key(".")(e),
    (a, e) => a.go(e.key === "." ? 1 : -1)],
  ["U", "next unfinished photo (the next one not marked done)", key("u"), (a) => a.nextUnfinished()],
  ["?", "this help", (e) => e.key === "?", (a) => a.toggleHelp()],
];

// Keys a number field keeps (typing a width or an id); any other key leaves the field, which takes
// its value, and then works as the shortcut it is (Ctrl+Z undoes an edit, not the typing).
const FIELD_KEYS = /^([0-9.-]|Backspace|Delete|Arrow(Left|Right|Up|Down)|Home|End|Tab|Shift|Control|Alt|Meta)$/;
const fieldKeeps = (e) => (!e.ctrlKey && !e.metaKey && !e.altKey && FIELD_KEYS.test(e.key))
  || ((e.ctrlKey || e.metaKey) && ["a", "c", "v", "x", "control", "meta", "shift"].includes(e.key.toLowerCase()));

export function bindKeys(app) {
  document.addEventListener("keydown", (e) => {
    const t = e.target;
    if (t && t.tagName === "INPUT" && t.type === "number") {
      if (fieldKeeps(e)) return;
      t.blur();                                   // fires "change": the value is taken
      if (e.key === "Enter" || e.key === "Escape") { e.preventDefault(); return; }
    } else {
      if (e.key === " " && !inField(e)) { app.tools.spaceDown = true; e.preventDefault(); return; }
      if (inField(e) && !(ctrl("s")(e) || e.key === "Escape")) return;
    }
    for (const [, , match, run] of SHORTCUTS) {
      if (match && match(e)) { e.preventDefault(); run(app, e); return; }
    }
  });
  document.addEventListener("keyup", (e) => { if (e.key === " ") app.tools.spaceDown = false; });
}

function inField(e) {
  const t = e.target;
  if (!t) return false;
  if (t.tagName === "INPUT") return !["checkbox", "radio", "button", "file"].includes(t.type);
  return t.tagName === "SELECT" || t.tagName === "TEXTAREA";
}

export function fillHelp(table) {
  for (const [keys, what] of SHORTCUTS) {
    const tr = table.insertRow();
    const k = tr.insertCell(); k.textContent = keys; k.className = "key";
    tr.insertCell().textContent = what;
  }
}
