// Drawing a creature: the model page's picture and the ladder's thumbnails. Coordinates are
// SodaConstructor pixels with y up and the ground at y = 0 (as in the replay), so every drawing
// flips y. Masses, springs and muscles are drawn distinctly: springs as thin dark lines, muscles as
// thick coloured lines, masses as dots.

import { api } from "./api.js";
import { parseModelXml, bounds } from "./model-xml.js";

export const COLORS = {
  spring: "#3d4451",
  muscle: "#d6336c",
  mass: "#111827",
  left: "#1c64d6", leftMuscle: "#74a7f2", leftMass: "#0b3a85",
  right: "#d9480f", rightMuscle: "#f7a072", rightMass: "#7a2604",
  ground: "#cdb89a", groundLine: "#8a6d46", centre: "#6b7280", contact: "#16a34a",
};

/** Sets a canvas's backing store to its CSS size times the device pixel ratio; returns the ctx. */
export function fitCanvas(canvas, cssWidth, cssHeight) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(cssWidth * dpr)), hgt = Math.max(1, Math.round(cssHeight * dpr));
  if (canvas.width !== w || canvas.height !== hgt) { canvas.width = w; canvas.height = hgt; }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/**
 * Draws a parsed model into ctx within a css-pixel box (w x h), fitted with a margin.
 */
export function drawModel(ctx, model, w, h, opts = {}) {
  const pad = opts.pad ?? 6;
  const b = bounds(model);
  const bw = Math.max(b.x1 - b.x0, 1), bh = Math.max(b.y1 - b.y0, 1);
  // With a ground strip, the creature stands on it (its lowest mass at the strip's top edge).
  const groundH = opts.ground ? Math.round(h * 0.16) : 0;
  const s = Math.min((w - 2 * pad) / bw, (h - groundH - 2 * pad) / bh);
  const ox = (w - bw * s) / 2 - b.x0 * s;
  // Model files use the engine's coordinates (y up, the ground at y = 0), as the replay does.
  const oy = opts.ground ? h - groundH + b.y0 * s : (h + bh * s) / 2 + b.y0 * s;
  const X = (x) => ox + x * s, Y = (y) => oy - y * s;
  const lw = opts.lineScale ?? Math.max(0.6, Math.min(2, s * 1.2));
  ctx.lineCap = "round";
  if (opts.ground) {
    ctx.fillStyle = "#efe6d8";
    ctx.fillRect(0, Y(b.y0), w, h - Y(b.y0));
    ctx.strokeStyle = COLORS.groundLine; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(0, Y(b.y0) + 0.5); ctx.lineTo(w, Y(b.y0) + 0.5); ctx.stroke();
  }
  const m = model.masses;
  ctx.strokeStyle = opts.springColor || COLORS.spring;
  ctx.lineWidth = lw;
  ctx.beginPath();
  for (const l of model.springs) { ctx.moveTo(X(m[l.a].x), Y(m[l.a].y)); ctx.lineTo(X(m[l.b].x), Y(m[l.b].y)); }
  ctx.stroke();
  ctx.strokeStyle = opts.muscleColor || COLORS.muscle;
  ctx.lineWidth = lw * 2.2;
  ctx.globalAlpha = 0.85;
  ctx.beginPath();
  for (const l of model.muscles) { ctx.moveTo(X(m[l.a].x), Y(m[l.a].y)); ctx.lineTo(X(m[l.b].x), Y(m[l.b].y)); }
  ctx.stroke();
  ctx.globalAlpha = 1;
  const r = opts.massRadius ?? Math.max(1, Math.min(4, s * 2.5));
  ctx.fillStyle = opts.massColor || COLORS.mass;
  ctx.beginPath();
  for (const p of m) { ctx.moveTo(X(p.x) + r, Y(p.y)); ctx.arc(X(p.x), Y(p.y), r, 0, Math.PI * 2); }
  ctx.fill();
  return { scale: s };
}

// Parsed models by id (models are immutable, so this never goes stale).
const modelCache = new Map();
export function loadModel(id) {
  if (!modelCache.has(id)) {
    const p = queued(() => api.modelXml(id)).then(parseModelXml);
    p.catch(() => modelCache.delete(id));
    modelCache.set(id, p);
  }
  return modelCache.get(id);
}

// At most a few XML downloads at a time, so a page of 50 thumbnails does not flood the server.
let active = 0;
const waiting = [];
function queued(fn) {
  return new Promise((resolve, reject) => {
    const run = () => {
      active++;
      fn().then(resolve, reject).finally(() => { active--; if (waiting.length) waiting.shift()(); });
    };
    if (active < 4) run(); else waiting.push(run);
  });
}

const thumbCache = new Map(); // id -> data URL
const THUMB_W = 64, THUMB_H = 40;

/** An <img> placeholder that fills itself with the model's drawing when it scrolls into view. */
export function thumbnail(id, name) {
  const img = document.createElement("img");
  img.className = "thumb";
  img.width = THUMB_W; img.height = THUMB_H;
  img.alt = "";  // decorative: the name is next to it
  img.decoding = "async";
  img.dataset.model = id;
  if (thumbCache.has(id)) { img.src = thumbCache.get(id); img.classList.add("ready"); return img; }
  observer().observe(img);
  return img;
}

let io = null;
function observer() {
  if (io) return io;
  io = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      io.unobserve(e.target);
      fillThumb(e.target);
    }
  }, { rootMargin: "200px" });
  return io;
}

async function fillThumb(img) {
  const id = Number(img.dataset.model);
  try {
    if (!thumbCache.has(id)) {
      const model = await loadModel(id);
      const c = document.createElement("canvas");
      const dpr = Math.min(2, window.devicePixelRatio || 1);
      c.width = THUMB_W * dpr; c.height = THUMB_H * dpr;
      const ctx = c.getContext("2d");
      ctx.scale(dpr, dpr);
      drawModel(ctx, model, THUMB_W, THUMB_H, { pad: 3, massRadius: 1.1, lineScale: 0.8 });
      thumbCache.set(id, c.toDataURL());
    }
    img.src = thumbCache.get(id);
    img.classList.add("ready");
  } catch (e) {
    img.classList.add("failed");
  }
}
