// Upload a model: pick or drop an XML file, POST /api/models, show the located error of a bad file
// or the new model and its placement matches as they finish.

import { h, clear, fmt, describeResult, outcomeFor } from "../util.js";
import { api, account, ApiError } from "../api.js";
import { accountBox } from "../account.js";
import { drawModel, fitCanvas } from "../draw.js";
import { parseModelXml } from "../model-xml.js";

export async function render(main) {
  document.title = "Upload · SodaSumo";
  const result = h("div", { class: "upload-result", "aria-live": "polite" });
  const fileInput = h("input", { id: "model-file", type: "file", accept: ".xml,application/xml,text/xml", class: "file-input" });
  const nameInput = h("input", { id: "model-name", name: "name", maxlength: 64, placeholder: "the name in the file" });
  const drop = h("label", { for: "model-file", class: "dropzone", tabindex: -1 },
    h("span", { class: "drop-title" }, "Drop a SodaConstructor XML file here"),
    h("span", { class: "muted" }, "or click to choose one (at most 1 MiB)"));
  const uploadArea = h("section", { class: "card", "aria-labelledby": "upload-title" },
    h("h2", { id: "upload-title" }, "Model file"),
    h("div", { class: "field" }, h("label", { for: "model-name" }, "Name on the ladder (optional)"), nameInput),
    fileInput, drop);
  let stopPoll = null;
  const refreshAccount = () => { uploadArea.classList.toggle("disabled", !account.token); fileInput.disabled = !account.token; };
  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, "Upload a model")),
    accountBox(refreshAccount),
    uploadArea,
    result);
  refreshAccount();

  const send = async (file) => {
    if (stopPoll) { stopPoll(); stopPoll = null; }
    clear(result);
    if (!account.token) { result.append(errorBox("Register first", "Uploads need an account.")); return; }
    const text = await file.text();
    result.append(h("p", { class: "muted" }, `Uploading ${file.name} (${fmt.int(file.size)} bytes)…`));
    try {
      const model = await api.upload(text, nameInput.value.trim() || fallbackName(text, file.name));
      stopPoll = showModel(result, model, text);
    } catch (e) {
      clear(result);
      if (!(e instanceof ApiError)) { result.append(errorBox("Upload failed", String(e.message || e))); return; }
      if (e.status === 409 && e.existingId) {
        result.append(errorBox("Already uploaded", e.message, null,
          h("p", {}, h("a", { href: `/models/${e.existingId}` }, `See model #${e.existingId}`))));
      } else if (e.status === 429) {
        result.append(errorBox("Too many uploads", e.message, null, e.retryAfter ? h("p", {}, `Try again in ${fmt.duration(e.retryAfter)}.`) : null));
      } else if (e.status === 401) {
        account.forget();
        result.append(errorBox("Not signed in", `${e.message} Register again.`));
      } else {
        result.append(errorBox(e.status === 422 ? "This file is not a valid model" : `Upload refused (${e.status})`, e.message, e.where));
      }
    }
  };
  fileInput.addEventListener("change", () => { if (fileInput.files[0]) send(fileInput.files[0]); fileInput.value = ""; });
  for (const ev of ["dragenter", "dragover"]) {
    drop.addEventListener(ev, (e) => { e.preventDefault(); drop.classList.add("over"); });
  }
  for (const ev of ["dragleave", "drop"]) drop.addEventListener(ev, () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => {
    e.preventDefault();
    const f = e.dataTransfer && e.dataTransfer.files[0];
    if (f) send(f);
  });
  return () => { if (stopPoll) stopPoll(); };
}

/**
 * The ladder name of a file whose model has none: the file's name without ".xml", as the CLI
 * does; undefined (the server's choice) when the model is named or the file cannot be read.
 */
export function fallbackName(xml, fileName) {
  try { if (parseModelXml(xml).name.trim()) return undefined; } catch { return undefined; }
  const base = (fileName || "").replace(/^.*[\\/]/, "").replace(/\.xml$/i, "").trim();
  return base ? base.slice(0, 64) : undefined;
}

function errorBox(title, message, where, extra) {
  // A message that already names the place ("line 1: ...") does not get it a second time.
  const sayWhere = where && !message.includes(where);
  return h("div", { class: "error-box", role: "alert" },
    h("h2", {}, title),
    h("p", { class: "error-message" }, message),
    sayWhere ? h("p", { class: "error-where" }, "Where: ", h("code", {}, where)) : null,
    extra || null);
}

function showModel(box, model, xml) {
  clear(box);
  const canvas = h("canvas", { class: "model-canvas small", role: "img", "aria-label": `Drawing of ${model.name}` });
  const list = h("ul", { class: "placement-list" });
  const progress = h("p", { class: "placement-progress" });
  box.append(h("section", { class: "card success", "aria-labelledby": "new-model-title" },
    h("h2", { id: "new-model-title" }, "Uploaded: ", h("a", { href: `/models/${model.id}`, class: "new-model-link" }, model.name)),
    h("p", {}, `#${model.id} · ${model.masses} masses, ${model.springs} springs, ${model.muscles} muscles`),
    h("div", { class: "canvas-box" }, canvas),
    h("h3", {}, "Placement matches"), progress, list));
  try {
    const parsed = parseModelXml(xml);
    const w = Math.min(box.clientWidth || 320, 480), hh = 160;
    canvas.style.height = `${hh}px`;
    drawModel(fitCanvas(canvas, w, hh), parsed, w, hh, { pad: 10, ground: true });
  } catch { /* the server accepted it; drawing is a nicety */ }
  // Placement bouts by id. They are queued with the upload, so the first look (at once) finds
  // them; later looks follow each by id, since on a busy server ladder bouts soon push them out of
  // the model's latest bouts.
  const known = new Map();
  const poll = async () => {
    const [m, b] = await Promise.all([api.model(model.id), api.bouts({ model: model.id, limit: 200 })]);
    const latest = new Set();
    for (const x of b.bouts || []) if (x.kind === "placement") { known.set(x.id, x); latest.add(x.id); }
    const stale = [...known.values()].filter((x) => !latest.has(x.id) && x.status !== "done" && x.status !== "failed");
    for (const x of await Promise.all(stale.map((x) => api.bout(x.id).catch(() => x)))) known.set(x.id, x);
    const bouts = [...known.values()].sort((p, q) => p.id - q.id);
    const done = bouts.filter((x) => x.status === "done").length;
    progress.textContent = m.placement_remaining
      ? `${done} of ${bouts.length} bouts played; ${m.placement_remaining} ${m.placement_remaining === 1 ? "match" : "matches"} to go.`
      : `Placement done: rating ${fmt.rating(m.rating)} ${fmt.dev(m.deviation)}${m.rank ? `, rank ${m.rank}` : ""}.`;
    clear(list);
    for (const x of bouts) {
      const opp = x.left.id === model.id ? x.right : x.left;
      const o = outcomeFor(x, model.id);
      list.append(h("li", { dataset: { status: x.status } },
        h("a", { href: `/bouts/${x.id}` }, `Bout #${x.id}`), ` vs ${opp.name}: `,
        o ? h("span", { class: `outcome ${o}` }, o) : h("span", { class: "muted" }, x.status),
        o ? ` · ${describeResult(x)}` : ""));
    }
    if (!bouts.length && !m.placement_remaining) {
      // Missed the bouts altogether: the matches still tell the story.
      for (const h0 of (m.matches_history || []).filter((x) => x.kind === "placement").reverse()) {
        list.append(h("li", {}, `Match vs #${h0.opponent}: `, h("span", { class: `outcome ${h0.result}` }, h0.result), ` (${h0.points > 0 ? "+" : ""}${h0.points})`));
      }
    }
    return m.placement_remaining === 0 && bouts.every((x) => x.status === "done" || x.status === "failed");
  };
  let stopped = false, timer = null;
  const loop = async () => {
    let finished = false;
    try { finished = await poll(); } catch (e) { progress.textContent = `Could not check: ${e.message}`; }
    if (!finished && !stopped) timer = setTimeout(loop, 1500);
  };
  loop();
  return () => { stopped = true; clearTimeout(timer); };
}
