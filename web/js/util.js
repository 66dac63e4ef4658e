// Small DOM and formatting helpers shared by the pages.

/** h("a", {href: "/x", class: "y", onclick: fn}, "text", child...) builds an element. */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "class") el.className = v;
    else if (k === "dataset") Object.assign(el.dataset, v);
    else if (k.startsWith("on") && typeof v === "function") el.addEventListener(k.slice(2), v);
    else if (k === "text") el.textContent = v;
    else if (v === true) el.setAttribute(k, "");
    else el.setAttribute(k, String(v));
  }
  append(el, children);
  return el;
}

function append(el, children) {
  for (const c of children) {
    if (c === undefined || c === null || c === false) continue;
    if (Array.isArray(c)) append(el, c);
    else el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
}

export function clear(el) { while (el.firstChild) el.firstChild.remove(); return el; }

export const fmt = {
  rating: (r) => (typeof r === "number" ? Math.round(r).toString() : "–"),
  dev: (d) => (typeof d === "number" ? "±" + Math.round(d) : ""),
  int: (n) => (typeof n === "number" ? n.toLocaleString("en") : "–"),
  num: (x, digits = 3) => (typeof x === "number" ? Number(x.toPrecision(digits)).toString() : "–"),
  date(iso) {
    if (!iso) return "–";
    const d = new Date(iso);
    return isNaN(d) ? iso : d.toLocaleString("en-GB", { dateStyle: "medium", timeStyle: "short" });
  },
  ago(iso) {
    if (!iso) return "";
    const s = (Date.now() - new Date(iso).getTime()) / 1000;
    if (!isFinite(s)) return "";
    if (s < 60) return "just now";
    if (s < 3600) return `${Math.floor(s / 60)} min ago`;
    if (s < 86400) return `${Math.floor(s / 3600)} h ago`;
    return `${Math.floor(s / 86400)} d ago`;
  },
  duration(seconds) {
    seconds = Math.max(0, Math.round(seconds));
    const d = Math.floor(seconds / 86400), hh = Math.floor(seconds / 3600) % 24;
    const mm = Math.floor(seconds / 60) % 60, ss = seconds % 60;
    const two = (n) => String(n).padStart(2, "0");
    if (d > 0) return `${d}d ${hh}h ${two(mm)}m`;
    if (hh > 0) return `${hh}:${two(mm)}:${two(ss)}`;
    return `${mm}:${two(ss)}`;
  },
};

/** A model link: "/models/{id}" with its name (or "#id"). */
export function modelLink(side) {
  if (!side) return "–";
  const id = side.id ?? side.model_id;
  const name = side.name || (id ? `#${id}` : "?");
  return id ? h("a", { href: `/models/${id}` }, name) : name;
}

/** The outcome of a bout for one of its sides, from a REST bout object. */
export function outcomeFor(bout, modelId) {
  const r = bout && bout.result;
  if (!r) return null;
  if (r.winner === "draw") return "draw";
  const side = bout.left && bout.left.id === modelId ? "left" : "right";
  return r.winner === side ? "win" : "loss";
}

export function describeResult(bout) {
  const r = bout && bout.result;
  if (!r) return bout && bout.status ? bout.status : "";
  if (r.winner === "draw") return `draw (${r.score})`;
  const who = r.winner === "left" ? bout.left?.name : bout.right?.name;
  return `${who || r.winner} by ${Math.abs(r.score)}`;
}

export function sleep(ms) { return new Promise((r) => setTimeout(r, ms)); }

/** Runs fn every ms until stopped; waits for each run to finish before the next. */
export function poller(fn, ms) {
  let stopped = false, timer = null;
  const tick = async () => {
    if (stopped) return;
    try { await fn(); } catch (e) { console.warn("poll failed", e); }
    if (!stopped) timer = setTimeout(tick, ms);
  };
  timer = setTimeout(tick, ms);
  return () => { stopped = true; clearTimeout(timer); };
}
