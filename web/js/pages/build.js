// /build: the creature editor. It never simulates: "Test run" asks the server (POST /api/preview)
// and plays the replay in the bout page's player; validation is the server's loader (POST
// /api/models/validate, debounced after each change); upload is POST /api/models with the saved
// token (and `parent` for a remix). Start: blank, a template (web/templates/, links to models/),
// a file, a ladder model (remix) or a URL (POST /api/models/import).

import { h, clear, fmt } from "../util.js";
import { api, account, request, ApiError } from "../api.js";
import { accountBox } from "../account.js";
import { parseModelXml } from "../model-xml.js";
import { decodeReplay } from "../replay.js";
import { Player } from "../player.js";
import { ModelDoc, LIMITS, WORLD_FIELDS } from "../editor/doc.js";
import { EditorCanvas } from "../editor/canvas.js";

export const TEMPLATES = [
  ["pocket_tripod", "Pocket Tripod (3 masses)"],
  ["tumbling_cube", "Tumbling Cube (5 masses)"],
  ["inchworm", "Inchworm (8 masses)"],
  ["stilt_strider", "Stilt Strider (12 masses)"],
];
const VALIDATE_MS = 400;

export async function render(main, params, query) {
  document.title = "Build · SodaSumo";
  let doc = new ModelDoc();
  let parent = null;          // {id, name} of the model this one remixes
  let validated = null;       // the last answer of /validate
  let lines = new Map();      // element key -> first line in the last export
  let validateTimer = null, validateSeq = 0;
  let player = null;

  const msg = h("p", { class: "editor-msg", role: "status", "aria-live": "polite" });
  const counts = h("p", { class: "editor-counts muted small" });
  const validBox = h("div", { class: "validate-box", "aria-live": "polite" });
  const selBox = h("div", { class: "sel-box" });
  const worldBox = h("div", { class: "world-box" });
  const parentNote = h("p", { class: "parent-note muted small" });

  const editor = new EditorCanvas(doc, {
    onChange: () => { changed(); },
    onSelect: () => renderSelection(),
    onRefuse: (text) => say(text, true),
  });
  const say = (text, bad = false) => { msg.textContent = text; msg.classList.toggle("bad", bad); };

  // ---- toolbar ----
  const toolBtn = (tool, label, key) => h("button", { type: "button", class: "btn small secondary tool", dataset: { tool },
    "aria-pressed": String(editor.tool === tool), title: `${label} (${key})`, onclick: () => setTool(tool) }, label);
  const tools = [toolBtn("add", "Add", "A"), toolBtn("select", "Select", "S")];
  const setTool = (t) => { editor.tool = t; for (const b of tools) b.setAttribute("aria-pressed", String(b.dataset.tool === t)); };
  const snap = h("input", { type: "checkbox", id: "snap", onchange: () => { editor.snap = snap.checked; editor.kick(); } });
  const btn = (label, title, fn, cls = "secondary") => h("button", { type: "button", class: `btn small ${cls}`, title, onclick: fn }, label);
  const toolbar = h("div", { class: "editor-toolbar", role: "toolbar", "aria-label": "Editor tools" },
    ...tools,
    btn("Undo", "Undo (Ctrl+Z)", () => editor.undoStep()),
    btn("Redo", "Redo (Ctrl+Y / Ctrl+Shift+Z)", () => editor.redoStep()),
    btn("Delete", "Delete the selection (Delete)", () => editor.deleteSelection()),
    h("label", { class: "check small", for: "snap" }, snap, " Snap to grid"),
    btn("−", "Zoom out (-)", () => editor.zoom(1 / 1.25)),
    btn("+", "Zoom in (+)", () => editor.zoom(1.25)),
    btn("Fit", "Fit the model in view (F)", () => editor.fit()));

  // ---- start menu ----
  const templateSelect = h("select", { id: "template", "aria-label": "Template" },
    h("option", { value: "" }, "Start from a template…"), TEMPLATES.map(([f, label]) => h("option", { value: f }, label)));
  templateSelect.addEventListener("change", async () => {
    if (!templateSelect.value) return;
    try {
      const xml = await request(`/templates/${templateSelect.value}.xml`, { as: "text" });
      load(xml, null, `Template ${templateSelect.selectedOptions[0].textContent}`);
    } catch (e) { say(`Could not load the template: ${e.message}`, true); }
    templateSelect.value = "";
  });
  const fileInput = h("input", { type: "file", id: "open-file", accept: ".xml,application/xml,text/xml", class: "file-input" });
  fileInput.addEventListener("change", async () => {
    const f = fileInput.files[0];
    fileInput.value = "";
    if (!f) return;
    if (f.size > LIMITS.fileBytes) { say(`${f.name} is larger than 1 MiB.`, true); return; }
    load(await f.text(), null, f.name, f.name.replace(/\.xml$/i, ""));
  });
  const remixInput = h("input", { id: "remix-q", type: "search", placeholder: "name or owner", autocomplete: "off" });
  const remixList = h("ul", { class: "pick-list remix-list" });
  const remixForm = h("form", { class: "inline-form", onsubmit: (e) => { e.preventDefault(); findModels(remixInput.value, remixList, remix); } },
    h("label", { for: "remix-q" }, "Remix a ladder model"), remixInput, h("button", { type: "submit", class: "btn small secondary" }, "Find"));
  const importInput = h("input", { id: "import-url", type: "url", placeholder: "https://…/model.xml or user/model" });
  const importMsg = h("p", { class: "form-error import-error", role: "alert" });
  const importForm = h("form", { class: "inline-form", onsubmit: (e) => { e.preventDefault(); importUrl(); } },
    h("label", { for: "import-url" }, "Import from URL"), importInput, h("button", { type: "submit", class: "btn small secondary" }, "Import"));
  const startMenu = h("section", { class: "card start-menu", "aria-labelledby": "start-title" },
    h("h2", { id: "start-title" }, "Start"),
    h("div", { class: "start-row" },
      btn("Blank", "An empty model", () => { if (doc.masses.length === 0 || confirm("Start again from a blank page?")) { parent = null; setDoc(new ModelDoc()); say("A blank model: click to add masses."); } }),
      templateSelect,
      h("label", { for: "open-file", class: "btn small secondary file-btn" }, "Open a file…"), fileInput),
    remixForm, remixList, importForm, importMsg);

  // ---- test run ----
  const seconds = h("input", { id: "preview-seconds", type: "number", min: 1, max: 20, value: 10, inputmode: "numeric" });
  const ruleset = h("select", { id: "preview-ruleset" }, h("option", { value: "arena" }, "arena"), h("option", { value: "classic" }, "classic"));
  const opponentSelect = h("select", { id: "opponent" }, h("option", { value: "" }, "nobody (walk alone)"));
  const oppInput = h("input", { id: "opponent-q", type: "search", placeholder: "find an opponent", autocomplete: "off" });
  const oppList = h("ul", { class: "pick-list opp-list" });
  const runResult = h("p", { class: "run-result", role: "status", "aria-live": "polite" });
  const playerBox = h("div", { class: "preview-player" });
  const runBtn = h("button", { type: "button", class: "btn", id: "test-run", onclick: () => testRun() }, "Test run");
  const runSection = h("section", { class: "card run-card", "aria-labelledby": "run-title" },
    h("h2", { id: "run-title" }, "Test run on the server"),
    h("div", { class: "run-row" },
      h("div", { class: "field" }, h("label", { for: "preview-seconds" }, "Seconds (1–20)"), seconds),
      h("div", { class: "field" }, h("label", { for: "preview-ruleset" }, "Rules"), ruleset),
      h("div", { class: "field" }, h("label", { for: "opponent" }, "Try against"), opponentSelect),
      runBtn),
    h("form", { class: "inline-form", onsubmit: (e) => { e.preventDefault(); findModels(oppInput.value, oppList, pickOpponent); } },
      h("label", { for: "opponent-q", class: "sr-only" }, "Find an opponent"), oppInput, h("button", { type: "submit", class: "btn small secondary" }, "Find")),
    oppList, runResult, playerBox);

  // ---- export and upload ----
  const nameInput = h("input", { id: "upload-name", maxlength: 64, placeholder: "the model's name" });
  const uploadMsg = h("div", { class: "upload-msg", "aria-live": "polite" });
  const uploadBtn = h("button", { type: "button", class: "btn", id: "upload", onclick: () => upload() }, "Upload to the ladder");
  const exportSection = h("section", { class: "card", "aria-labelledby": "export-title" },
    h("h2", { id: "export-title" }, "Export and upload"),
    h("div", { class: "start-row" },
      h("button", { type: "button", class: "btn secondary", id: "export", onclick: () => exportXml() }, "Export XML"),
      h("div", { class: "field" }, h("label", { for: "upload-name" }, "Name on the ladder"), nameInput),
      uploadBtn),
    parentNote, uploadMsg);

  const layout = h("div", { class: "editor-layout" },
    h("div", { class: "editor-main" },
      toolbar,
      h("div", { class: "editor-stage" }, editor.canvas),
      counts, msg,
      h("p", { class: "muted small keys" }, "Add: click for a mass, drag from a mass to another (or to empty space) for a spring. ",
        "Select: drag to move, drag on empty space to box select; shift adds. Wheel or pinch: zoom; right or middle drag, or two fingers: pan. ",
        "Keys: A/S tools · Delete · Ctrl+Z/Y · F fit · G grid · M muscle.")),
    h("aside", { class: "editor-side" },
      h("section", { class: "card", "aria-labelledby": "sel-title" }, h("h2", { id: "sel-title" }, "Selection"), selBox),
      h("section", { class: "card", "aria-labelledby": "check-title" }, h("h2", { id: "check-title" }, "Server check"), validBox),
      h("section", { class: "card", "aria-labelledby": "world-title" },
        h("details", { open: window.matchMedia("(min-width: 761px)").matches }, h("summary", { id: "world-title" }, "World"), worldBox))));

  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, "Build a creature"),
      h("p", { class: "muted" }, "Masses, springs and muscles, tested on the server's own engine.")),
    startMenu, layout, runSection, exportSection, accountBox(() => {}));
  renderWorld();
  renderSelection();
  editor.fit();
  changed(false);

  // ---- document life ----
  function setDoc(d) {
    doc = d;
    editor.setDoc(d);
    renderWorld();
    nameInput.value = d.world.name || "";
    parentNote.textContent = parent ? `A remix of #${parent.id} ${parent.name}: the upload records it as its parent.` : "";
  }

  function load(xml, parentModel, what, fileName) {
    let d;
    try { d = ModelDoc.fromParsed(parseModelXml(xml)); } catch (e) { say(`${what}: ${e.message}`, true); return false; }
    if (!d.world.name && fileName) d.world.name = fileName;
    parent = parentModel;
    setDoc(d);
    say(`${what}: ${d.masses.length} masses, ${d.links.length} springs and muscles.`);
    return true;
  }

  async function remix(m) {
    try {
      const xml = await api.modelXml(m.id);
      if (load(xml, { id: m.id, name: m.name }, `Remix of ${m.name}`)) {
        clear(remixList);
        // Try it against its parent at once: the usual next step of a remix.
        if (![...opponentSelect.options].some((o) => o.value === String(m.id))) opponentSelect.append(h("option", { value: m.id }, `${m.name} (#${m.id}, its parent)`));
        opponentSelect.value = String(m.id);
      }
    } catch (e) { say(`Could not load #${m.id}: ${e.message}`, true); }
  }
  function pickOpponent(m) {
    if (![...opponentSelect.options].some((o) => o.value === String(m.id))) opponentSelect.append(h("option", { value: m.id }, `${m.name} (#${m.id})`));
    opponentSelect.value = String(m.id);
    clear(oppList);
  }

  async function importUrl() {
    importMsg.textContent = "";
    const v = importInput.value.trim();
    if (!v) return;
    if (!account.token) { importMsg.textContent = "Register first: an import is an upload."; return; }
    const body = /^https?:\/\//i.test(v) ? { url: v } : { ref: v };
    try {
      const m = await request("/api/models/import", { json: body, auth: true });
      const xml = await api.modelXml(m.id);
      load(xml, null, `Imported #${m.id} ${m.name}`);
      importMsg.textContent = "";
      say(`Imported as #${m.id} ${m.name} (it is on the ladder now).`);
    } catch (e) {
      importMsg.textContent = e instanceof ApiError
        ? (e.status === 404 && e.code === "not_found" && !e.where ? "This server cannot import by URL." : errorText(e)) : String(e.message || e);
    }
  }

  function changed(validate = true) {
    const c = doc.counts();
    const { xml, lines: l } = doc.toXml();
    lines = l;
    const bytes = new Blob([xml]).size;
    counts.textContent = `${c.masses} / ${LIMITS.masses} masses · ${c.springs} springs + ${c.muscles} muscles = ${c.links} / ${LIMITS.links} · ${fmt.int(bytes)} bytes / 1 MiB`;
    counts.classList.toggle("bad", c.masses > LIMITS.masses || c.links > LIMITS.links || bytes > LIMITS.fileBytes);
    renderSelection();
    if (validate) scheduleValidate();
  }

  function scheduleValidate() {
    clearTimeout(validateTimer);
    validateTimer = setTimeout(validate, VALIDATE_MS);
  }

  async function validate() {
    const my = ++validateSeq;
    if (!doc.masses.length) { validated = null; editor.fault = null; clear(validBox).append(h("p", { class: "muted" }, "Add a mass to begin.")); editor.kick(); return; }
    const { xml } = doc.toXml();
    let r;
    try {
      r = await request("/api/models/validate", { method: "POST", body: xml, type: "application/xml" });
    } catch (e) {
      if (my !== validateSeq) return;
      clear(validBox).append(h("p", { class: "muted" }, e.status === 404 || e.status === 405 ? "This server cannot check models yet." : `Could not check: ${e.message}`));
      return;
    }
    if (my !== validateSeq) return;
    validated = r;
    showValidation(r);
  }

  function showValidation(r) {
    clear(validBox);
    editor.fault = null;
    for (const el of worldBox.querySelectorAll(".fault")) el.classList.remove("fault");
    if (r.valid) {
      validBox.append(...[h("p", { class: "valid", dataset: { valid: "true" } }, "✓ The loader accepts it."),
        h("p", { class: "small muted" }, `${r.masses} masses, ${r.springs} springs, ${r.muscles} muscles · hash `, h("code", { class: "hash" }, (r.hash || "").slice(0, 12))),
        r.natural_direction ? h("p", { class: "small" }, `Walks ${r.natural_direction} by itself.`) : null,
        r.duplicate_of ? h("p", { class: "small warn" }, "The same creature is on the ladder already: ", h("a", { href: `/models/${r.duplicate_of}` }, `#${r.duplicate_of}`), ". An upload would be refused.") : null].filter(Boolean));
    } else {
      const e = r.error || {};
      const target = faultOf(e.where);
      // The loader's message usually names the place already; say it once.
      const msgText = e.message || "invalid";
      validBox.append(...[h("p", { class: "invalid", dataset: { valid: "false", where: e.where || "" } }, "✗ ", msgText),
        e.where && !msgText.includes(e.where) ? h("p", { class: "small" }, "At ", h("code", { class: "where" }, e.where)) : null,
        target ? h("button", { type: "button", class: "btn small secondary show-fault", onclick: () => showFault(target, true) }, "Show it") : null].filter(Boolean));
      if (target) showFault(target, false);
    }
    editor.kick();
  }

  /** The element a loader `where` names: "Mass#3 (line 17)", "Spring#7", "line 12", "Model". */
  function faultOf(where) {
    if (!where) return null;
    const m = /(Mass|Spring|Muscle)#(\d+)/.exec(where);
    if (m) {
      const n = Number(m[2]);
      if (m[1] === "Mass") { const x = doc.masses.find((p) => p.id === n); return x ? { mass: x } : null; }
      const x = doc.links.find((l) => l.id === n && l.muscle === (m[1] === "Muscle"));
      return x ? { link: x } : null;
    }
    const line = /line (\d+)/.exec(where);
    let key = null;
    if (line) {
      let best = 0;
      for (const [k, at] of lines) if (at <= Number(line[1]) && at > best) { best = at; key = k; }
    } else if (/^(Model|Wave)/.test(where)) key = "Model";
    if (!key) return null;
    const mm = /^(Mass|Spring|Muscle)#(\d+)$/.exec(key);
    if (mm) return faultOf(key);
    return { world: key.startsWith("world:") ? key.slice(6) : null };
  }

  function showFault(t, focus) {
    editor.fault = t.mass || t.link ? t : null;
    if (t.world) {
      const input = worldBox.querySelector(`[data-key="${t.world}"]`);
      if (input) { input.closest(".field")?.classList.add("fault"); if (focus) input.focus(); }
    }
    if (focus && (t.mass || t.link)) editor.selectOnly(t.mass ? [t.mass] : [], t.link ? [t.link] : []);
    editor.kick();
  }

  // ---- panels ----
  function numberField(id, label, value, lo, hi, apply, opts = {}) {
    const input = h("input", { id, type: "number", step: opts.step || "any", value: String(value), inputmode: "decimal",
      min: lo ?? undefined, max: hi ?? undefined, dataset: opts.key ? { key: opts.key } : undefined });
    const note = h("span", { class: "range small muted" }, lo !== null && lo !== undefined ? `${fmtLimit(lo)} to ${fmtLimit(hi)}` : opts.help || "");
    const err = h("span", { class: "field-error small", role: "alert" });
    input.addEventListener("change", () => {
      const v = Number(input.value);
      if (input.value.trim() === "" || !Number.isFinite(v)) { err.textContent = "a number, please"; input.setAttribute("aria-invalid", "true"); return; }
      if ((lo !== null && lo !== undefined && v < lo) || (hi !== null && hi !== undefined && v > hi)) {
        err.textContent = `between ${fmtLimit(lo)} and ${fmtLimit(hi)}`;
        input.setAttribute("aria-invalid", "true");
        return;
      }
      if (opts.int && !Number.isInteger(v)) { err.textContent = "a whole number"; input.setAttribute("aria-invalid", "true"); return; }
      err.textContent = ""; input.removeAttribute("aria-invalid");
      editor.checkpoint();
      apply(v);
      editor.changed();
    });
    return h("div", { class: "field" }, h("label", { for: id }, label), input, note, err);
  }

  function renderWorld() {
    clear(worldBox);
    const w = doc.world;
    for (const [key, label, kind, lo, hi, help] of WORLD_FIELDS) {
      const id = `world-${key}`;
      if (kind === "number" || kind === "int") {
        worldBox.append(numberField(id, label, w[key], lo, hi, (v) => { doc.world[key] = v; },
          { key, int: kind === "int", step: kind === "int" ? 1 : "any", help }));
      } else if (kind === "bool") {
        const input = h("input", { id, type: "checkbox", checked: !!w[key], dataset: { key } });
        input.addEventListener("change", () => { editor.checkpoint(); doc.world[key] = input.checked; editor.changed(); });
        worldBox.append(h("div", { class: "field check" }, input, h("label", { for: id }, label)));
      } else {
        const input = key === "comment" ? h("textarea", { id, rows: 2, dataset: { key } }) : h("input", { id, dataset: { key }, maxlength: key === "name" ? 64 : undefined });
        input.value = w[key] || "";
        input.addEventListener("change", () => {
          editor.checkpoint(); doc.world[key] = input.value;
          if (key === "name") nameInput.value = input.value;
          editor.changed();
        });
        worldBox.append(h("div", { class: "field" }, h("label", { for: id }, label), input, help ? h("span", { class: "range small muted" }, help) : null));
      }
    }
  }

  function renderSelection() {
    clear(selBox);
    const ms = [...editor.selMasses], ls = [...editor.selLinks];
    if (!ms.length && !ls.length) { selBox.append(h("p", { class: "muted small" }, "Nothing selected.")); return; }
    const C = LIMITS.coordinate, V = LIMITS.velocity;
    if (ms.length === 1 && !ls.length) {
      const m = ms[0];
      selBox.append(h("p", { class: "small" }, h("strong", {}, `Mass#${m.id}`)),
        numberField("mass-x", "x", m.x, -C, C, (v) => { m.x = v; doc.refreshRest(new Set([m])); }),
        numberField("mass-y", "y (0 is the ground)", m.y, -C, C, (v) => { m.y = v; doc.refreshRest(new Set([m])); }),
        numberField("mass-vx", "Start speed x", m.vx, -V, V, (v) => { m.vx = v; }),
        numberField("mass-vy", "Start speed y", m.vy, -V, V, (v) => { m.vy = v; }));
    } else if (ls.length === 1 && !ms.length) {
      const l = ls[0];
      const muscle = h("input", { id: "link-muscle", type: "checkbox", checked: l.muscle });
      muscle.addEventListener("change", () => { editor.checkpoint(); doc.setMuscle(l, muscle.checked); editor.changed(); renderSelection(); });
      selBox.append(h("p", { class: "small" }, h("strong", {}, `${l.muscle ? "Muscle" : "Spring"}#${l.id}`), ` from Mass#${l.a.id} to Mass#${l.b.id}`),
        h("div", { class: "field check" }, muscle, h("label", { for: "link-muscle" }, "Muscle (it pulses with the wave)")),
        numberField("link-rest", "Rest length", l.restLength, 0, LIMITS.restLength, (v) => { l.restLength = v; }));
      if (l.muscle) {
        selBox.append(
          numberField("link-amplitude", "Amplitude", l.amplitude, -LIMITS.amplitude, LIMITS.amplitude, (v) => { l.amplitude = v; }),
          numberField("link-phase", "Phase (cycles)", l.phase, -LIMITS.phase, LIMITS.phase, (v) => { l.phase = v; }));
      }
    } else {
      selBox.append(h("p", { class: "small" }, `${ms.length} ${ms.length === 1 ? "mass" : "masses"}, ${ls.length} ${ls.length === 1 ? "link" : "links"}`));
    }
    if (ls.length) {
      const anySpring = ls.some((l) => !l.muscle);
      selBox.append(h("button", { type: "button", class: "btn small secondary", id: "make-muscle", onclick: () => setMuscles(ls, anySpring) },
        anySpring ? (ls.length > 1 ? "Make muscles" : "Make a muscle") : (ls.length > 1 ? "Make springs" : "Make a spring")));
    }
    selBox.append(h("button", { type: "button", class: "btn small secondary", onclick: () => editor.deleteSelection() }, "Delete"));
  }
  function setMuscles(ls, on) { editor.checkpoint(); for (const l of ls) doc.setMuscle(l, on); editor.changed(); renderSelection(); }

  // ---- server actions ----
  async function testRun() {
    const s = Math.round(Number(seconds.value));
    if (!(s >= 1 && s <= 20)) { runResult.textContent = "Seconds: 1 to 20."; return; }
    if (!doc.masses.length) { runResult.textContent = "Add some masses first."; return; }
    const qs = new URLSearchParams({ seconds: s, ruleset: ruleset.value });
    if (opponentSelect.value) qs.set("opponent", opponentSelect.value);
    runBtn.disabled = true;
    runResult.textContent = "Playing on the server…";
    const t0 = performance.now();
    try {
      const headers = { "Content-Type": "application/xml", Accept: "*/*" };
      if (account.token) headers.Authorization = `Bearer ${account.token}`;
      const res = await fetch(`/api/preview?${qs}`, { method: "POST", body: doc.toXml().xml, headers });
      if (!res.ok) {
        let body = null; try { body = await res.json(); } catch { /* not JSON */ }
        const e = new ApiError(res.status, body, `${res.status} ${res.statusText}`);
        runResult.textContent = (res.status === 405 || (res.status === 404 && !opponentSelect.value)) ? "This server cannot preview yet." : `Test run refused: ${errorText(e)}`;
        if (res.status === 422 && e.where) showFault(faultOf(e.where) || {}, true);
        return;
      }
      const bytes = await res.arrayBuffer();
      const replay = decodeReplay(bytes);
      if (!player) { player = new Player({ scopedKeys: true }); playerBox.append(player.el); }
      player.onFirstDraw = () => { player.el.dataset.firstFrameMs = (performance.now() - t0).toFixed(1); player.onFirstDraw = null; };
      player.setReplay(replay, { autoplay: true });
      const dist = Number(res.headers.get("X-Soda-Distance"));
      const dir = res.headers.get("X-Soda-Natural-Direction");
      runResult.textContent = [Number.isFinite(dist) ? `Walked ${dist >= 0 ? "+" : "−"}${Math.abs(dist).toFixed(1)} px in ${s} s alone` : null,
        dir ? `natural direction: ${dir}` : null,
        replay.trailer && opponentSelect.value ? "the result shows at the end" : null].filter(Boolean).join(" · ") || "Done.";
      runResult.dataset.distance = Number.isFinite(dist) ? String(dist) : "";
      runResult.dataset.direction = dir || "";
    } catch (e) {
      runResult.textContent = `Test run failed: ${e.message}`;
    } finally {
      runBtn.disabled = false;
    }
  }

  function exportXml() {
    const { xml } = doc.toXml();
    const a = h("a", { href: URL.createObjectURL(new Blob([xml], { type: "application/xml" })), download: `${safeName(doc.world.name)}.xml` });
    document.body.append(a); a.click(); a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    say(`Exported ${safeName(doc.world.name)}.xml (${fmt.int(new Blob([xml]).size)} bytes).`);
  }

  async function upload() {
    clear(uploadMsg);
    if (!account.token) { uploadMsg.append(h("p", { class: "form-error" }, "Register below first: uploads need an account.")); return; }
    const name = nameInput.value.trim() || doc.world.name || "";
    // encodeURIComponent, not URLSearchParams: the server reads "+" as a plus, not a space.
    const qs = [name ? `name=${encodeURIComponent(name)}` : null, parent ? `parent=${parent.id}` : null].filter(Boolean).join("&");
    try {
      const m = await request(`/api/models${qs ? `?${qs}` : ""}`, { method: "POST", body: doc.toXml().xml, type: "application/xml", auth: true });
      uploadMsg.append(h("p", { class: "success-text" }, "Uploaded: ", h("a", { href: `/models/${m.id}`, class: "new-model-link" }, m.name), ` (#${m.id}). Its placement matches start now.`));
    } catch (e) {
      uploadMsg.append(h("p", { class: "form-error" }, errorText(e),
        e.existingId ? [" ", h("a", { href: `/models/${e.existingId}` }, `See #${e.existingId}`)] : null));
      if (e.status === 422 && e.where) showFault(faultOf(e.where) || {}, true);
    }
  }

  // ---- keys ----
  const onKey = (e) => {
    const t = e.target, tag = t && t.tagName;
    if (tag === "INPUT" || tag === "TEXTAREA" || tag === "SELECT") return;
    if (player && player.el.contains(t)) return;
    const k = e.key, mod = e.ctrlKey || e.metaKey;
    if (mod && (k === "z" || k === "Z")) { if (e.shiftKey) editor.redoStep(); else editor.undoStep(); }
    else if (mod && (k === "y" || k === "Y")) editor.redoStep();
    else if (mod && (k === "a" || k === "A")) editor.selectAll();
    else if (mod) return;
    else if (k === "Delete" || k === "Backspace") editor.deleteSelection();
    else if (k === "a" || k === "A") setTool("add");
    else if (k === "s" || k === "S") setTool("select");
    else if (k === "f" || k === "F") editor.fit();
    else if (k === "g" || k === "G") { snap.checked = !snap.checked; editor.snap = snap.checked; editor.kick(); }
    else if (k === "m" || k === "M") { const ls = [...editor.selLinks]; if (ls.length) setMuscles(ls, ls.some((l) => !l.muscle)); }
    else if (k === "+" || k === "=") editor.zoom(1.25);
    else if (k === "-") editor.zoom(1 / 1.25);
    else if (k === "Escape") editor.clearSelection();
    else if (k === " " && t === editor.canvas) { editor.spaceHeld = true; }
    else return;
    e.preventDefault();
  };
  const onKeyUp = (e) => { if (e.key === " ") editor.spaceHeld = false; };
  document.addEventListener("keydown", onKey);
  document.addEventListener("keyup", onKeyUp);

  // "Try against" lists the top of the ladder at once; the search finds any other model.
  api.ladder(0, 50).then((page) => {
    for (const e of page.ladder || []) {
      if (![...opponentSelect.options].some((o) => o.value === String(e.model.id))) {
        opponentSelect.append(h("option", { value: e.model.id }, `${e.model.name} (${fmt.rating(e.rating)})`));
      }
    }
  }).catch(() => {});

  // ?remix=ID and ?template=NAME start there (the model page's "Remix" link uses the first).
  if (query.get("remix")) {
    try { const m = await api.model(Number(query.get("remix"))); await remix({ id: m.id, name: m.name }); } catch (e) { say(`Could not remix: ${e.message}`, true); }
  } else if (query.get("template") && TEMPLATES.some(([f]) => f === query.get("template"))) {
    const xml = await request(`/templates/${query.get("template")}.xml`, { as: "text" }).catch(() => null);
    if (xml) load(xml, null, "Template");
  } else {
    say("A blank model: click on the canvas to add masses.");
  }

  // For the tests and the benchmark: the page's editor.
  window.sodaEditor = { editor, get doc() { return doc; }, validate };
  return () => {
    clearTimeout(validateTimer);
    document.removeEventListener("keydown", onKey);
    document.removeEventListener("keyup", onKeyUp);
    editor.destroy();
    if (player) player.destroy();
    if (window.sodaEditor && window.sodaEditor.editor === editor) delete window.sodaEditor;
  };
}

/** Finds ladder models by name or owner (GET /api/ladder?q=) and lists them as buttons. */
async function findModels(q, list, pick) {
  clear(list);
  try {
    const page = await request(`/api/ladder?limit=20${q.trim() ? `&q=${encodeURIComponent(q.trim())}` : ""}`);
    const rows = page.ladder || [];
    if (!rows.length) { list.append(h("li", { class: "muted" }, "No model matches.")); return; }
    for (const e of rows) {
      const m = e.model;
      list.append(h("li", {}, h("button", { type: "button", class: "btn small secondary pick", dataset: { model: m.id }, onclick: () => pick(m) },
        `${m.name}`), h("span", { class: "muted small" }, ` #${m.id}${m.owner?.name ? ` by ${m.owner.name}` : ""} · ${fmt.rating(e.rating)}`)));
    }
  } catch (e) { list.append(h("li", { class: "form-error" }, `Could not search: ${e.message}`)); }
}

/** One line for an API error: the message, then where, unless the message already says it. */
export function errorText(e) {
  const msg = e.message || String(e);
  return e.where && !msg.includes(e.where) ? `${msg} (at ${e.where})` : msg;
}

function fmtLimit(v) { return Math.abs(v) >= 1e6 ? v.toExponential(0).replace("e+", "e") : String(v); }
function safeName(name) { return (name || "creature").replace(/[^A-Za-z0-9_.-]+/g, "_"); }
