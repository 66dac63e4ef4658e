// The editor's canvas: draws a ModelDoc and turns pointer input (mouse, pen, touch) into edits.
// Invariants:
//   - drawing happens only in requestAnimationFrame, when something marked the view dirty; an input
//     event only mutates the few masses it moves and sets the flag, so dragging a 400-mass model
//     allocates nothing per move;
//   - every change to the document goes through checkpoint() first, which keeps the state before it
//     on the undo stack (UNDO_DEPTH steps); a drag is one step, taken when it starts to move;
//   - screen = (ox + x * s, oy - y * s): world y is up, the ground is y = 0.
// Tools: "add" (click empty: a mass; drag from a mass: a spring to the mass under the release, or to
// a new mass there; click a mass or link: select it) and "select" (drag a mass: move the selection;
// drag empty: box select). Shift adds to the selection in both; shift-drag on empty box-selects in
// "add" too. Wheel or pinch zooms, middle/right drag or two fingers pan.

import { LIMITS } from "./doc.js";

export const UNDO_DEPTH = 200;
const HIT_MASS = 10;     // px: how near a pointer must be to pick a mass
const HIT_LINK = 6;      // px, to a link
const CLICK_SLOP = 4;    // px of movement still counted as a click
const MASS_R = 4.5;

export class EditorCanvas {
  constructor(doc, { onChange = () => {}, onSelect = () => {}, onRefuse = () => {} } = {}) {
    this.doc = doc;
    this.limits = LIMITS;
    this.onRefuse = onRefuse;
    this.onChange = onChange;
    this.onSelect = onSelect;
    this.tool = "add";
    this.snap = false;
    this.grid = 10;
    this.s = 2; this.ox = 60; this.oy = 300;
    this.selMasses = new Set();
    this.selLinks = new Set();
    this.fault = null;         // {mass} or {link} or null: the validator's element at fault
    this.undo = []; this.redo = [];
    this.drag = null;          // the gesture in progress
    this.pointers = new Map(); // pointerId -> {x, y} (screen, for pinch)
    this.cursor = null;        // world point under the pointer
    this.dirty = true;
    this.raf = 0;
    this.bench = typeof window !== "undefined" && window.sodaBench ? window.sodaBench : null;
    this.canvas = document.createElement("canvas");
    this.canvas.className = "editor-canvas";
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute("role", "application");
    this.canvas.setAttribute("aria-label", "Model editor: click to add a mass, drag from a mass to another to add a spring");
    for (const ev of ["pointerdown", "pointermove", "pointerup", "pointercancel"]) this.canvas.addEventListener(ev, (e) => this[ev](e));
    this.canvas.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    this.canvas.addEventListener("contextmenu", (e) => e.preventDefault());
    this.resizeObserver = new ResizeObserver(() => this.kick());
    this.resizeObserver.observe(this.canvas);
  }

  // ---- document changes ----
  checkpoint() {
    this.undo.push(this.doc.snapshot());
    if (this.undo.length > UNDO_DEPTH) this.undo.shift();
    this.redo.length = 0;
  }
  changed() { this.kick(); this.onChange(); }
  undoStep() { return this.travel(this.undo, this.redo); }
  redoStep() { return this.travel(this.redo, this.undo); }
  travel(from, to) {
    if (!from.length) return false;
    to.push(this.doc.snapshot());
    this.doc.restore(from.pop());
    this.clearSelection();
    this.changed();
    return true;
  }
  setDoc(doc) { this.doc = doc; this.undo.length = 0; this.redo.length = 0; this.clearSelection(); this.fit(); this.changed(); }

  clearSelection() { this.selMasses.clear(); this.selLinks.clear(); this.onSelect(); this.kick(); }
  selectOnly(masses = [], links = []) {
    this.selMasses = new Set(masses); this.selLinks = new Set(links); this.onSelect(); this.kick();
  }
  deleteSelection() {
    if (!this.selMasses.size && !this.selLinks.size) return;
    this.checkpoint();
    this.doc.remove(this.selMasses, this.selLinks);
    this.clearSelection();
    this.changed();
  }
  selectAll() { this.selectOnly(this.doc.masses, this.doc.links); }

  // ---- view ----
  fit() {
    const r = this.canvas.getBoundingClientRect();
    const w = r.width || 600, hh = r.height || 400;
    const ms = this.doc.masses;
    let x0 = 0, x1 = 200, y0 = 0, y1 = 120;
    if (ms.length) {
      x0 = Infinity; x1 = -Infinity; y0 = 0; y1 = -Infinity;
      for (const m of ms) { x0 = Math.min(x0, m.x); x1 = Math.max(x1, m.x); y0 = Math.min(y0, m.y); y1 = Math.max(y1, m.y); }
    }
    const bw = Math.max(x1 - x0, 60), bh = Math.max(y1 - y0, 60);
    this.s = Math.max(0.05, Math.min(8, Math.min((w * 0.8) / bw, (hh * 0.7) / bh)));
    this.ox = w / 2 - ((x0 + x1) / 2) * this.s;
    this.oy = hh * 0.85 + y0 * this.s;
    this.kick();
  }
  zoomAt(factor, sx, sy) {
    const ns = Math.max(0.05, Math.min(40, this.s * factor));
    const wx = (sx - this.ox) / this.s, wy = (this.oy - sy) / this.s;
    this.s = ns;
    this.ox = sx - wx * ns; this.oy = sy + wy * ns;
    this.kick();
  }
  zoom(factor) { const r = this.canvas.getBoundingClientRect(); this.zoomAt(factor, r.width / 2, r.height / 2); }
  toWorld(sx, sy) { return { x: (sx - this.ox) / this.s, y: (this.oy - sy) / this.s }; }
  snapped(v) { return this.snap ? Math.round(v / this.grid) * this.grid : Math.round(v * 100) / 100; }

  // ---- hit tests (screen px) ----
  massAt(sx, sy) {
    let best = null, bd = HIT_MASS * HIT_MASS;
    for (const m of this.doc.masses) {
      const dx = this.ox + m.x * this.s - sx, dy = this.oy - m.y * this.s - sy;
      const d = dx * dx + dy * dy;
      if (d <= bd) { bd = d; best = m; }
    }
    return best;
  }
  linkAt(sx, sy) {
    let best = null, bd = HIT_LINK;
    for (const l of this.doc.links) {
      const ax = this.ox + l.a.x * this.s, ay = this.oy - l.a.y * this.s;
      const bx = this.ox + l.b.x * this.s, by = this.oy - l.b.y * this.s;
      const d = segDist(sx, sy, ax, ay, bx, by);
      if (d <= bd) { bd = d; best = l; }
    }
    return best;
  }

  // ---- pointer input ----
  local(e) { const r = this.canvas.getBoundingClientRect(); return { sx: e.clientX - r.left, sy: e.clientY - r.top }; }

  pointerdown(e) {
    this.canvas.focus({ preventScroll: true });
    const { sx, sy } = this.local(e);
    this.pointers.set(e.pointerId, { x: sx, y: sy });
    try { this.canvas.setPointerCapture(e.pointerId); } catch { /* synthetic pointer */ }
    if (this.pointers.size === 2) {   // a second finger: pinch and pan, whatever the first did
      this.cancelGesture();
      const [p, q] = [...this.pointers.values()];
      this.drag = { kind: "pinch", d: Math.hypot(p.x - q.x, p.y - q.y), cx: (p.x + q.x) / 2, cy: (p.y + q.y) / 2 };
      return;
    }
    if (this.pointers.size > 2) return;
    if (e.button === 1 || e.button === 2 || this.spaceHeld) { this.drag = { kind: "pan", sx, sy, ox: this.ox, oy: this.oy }; return; }
    const mass = this.massAt(sx, sy);
    const link = mass ? null : this.linkAt(sx, sy);
    const base = { sx, sy, moved: false, shift: e.shiftKey, mass, link };
    if (mass && this.tool === "add" && !e.shiftKey) this.drag = { ...base, kind: "spring" };
    else if (mass) this.drag = { ...base, kind: "move" };
    else if (link) this.drag = { ...base, kind: "link" };
    else if (this.tool === "select" || e.shiftKey) this.drag = { ...base, kind: "box" };
    else this.drag = { ...base, kind: "empty" };
    e.preventDefault();
  }

  pointermove(e) {
    const { sx, sy } = this.local(e);
    if (this.pointers.has(e.pointerId)) this.pointers.set(e.pointerId, { x: sx, y: sy });
    this.cursor = this.toWorld(sx, sy);
    const d = this.drag;
    if (!d) return;
    if (d.kind === "pinch") {
      const [p, q] = [...this.pointers.values()];
      if (!q) return;
      const nd = Math.hypot(p.x - q.x, p.y - q.y), cx = (p.x + q.x) / 2, cy = (p.y + q.y) / 2;
      this.ox += cx - d.cx; this.oy += cy - d.cy;
      if (d.d > 0 && nd > 0) this.zoomAt(nd / d.d, cx, cy);
      d.d = nd; d.cx = cx; d.cy = cy;
      this.kick();
      return;
    }
    if (d.kind === "pan") { this.ox = d.ox + sx - d.sx; this.oy = d.oy + sy - d.sy; this.kick(); return; }
    if (!d.moved && Math.hypot(sx - d.sx, sy - d.sy) < CLICK_SLOP) return;
    if (!d.moved) {
      d.moved = true;
      if (d.kind === "move") {
        if (!this.selMasses.has(d.mass)) this.selectOnly(d.shift ? [...this.selMasses, d.mass] : [d.mass], d.shift ? this.selLinks : []);
        this.checkpoint();
        // The masses that move and where each started, made once per drag, not per move.
        d.items = [...this.selMasses];
        d.start = new Float64Array(d.items.length * 2);
        d.items.forEach((m, i) => { d.start[2 * i] = m.x; d.start[2 * i + 1] = m.y; });
        d.anchor = { x: d.mass.x, y: d.mass.y };
        d.w0 = this.toWorld(d.sx, d.sy);
      } else if (d.kind === "empty" || d.kind === "link") {
        d.kind = "pan"; d.ox = this.ox; d.oy = this.oy;
      }
    }
    if (d.kind === "move") {
      const w = this.cursor;
      // The grabbed mass lands on the grid; the others keep their offsets from it.
      const nx = this.snapped(d.anchor.x + w.x - d.w0.x), ny = this.snapped(d.anchor.y + w.y - d.w0.y);
      const dx = nx - d.anchor.x, dy = ny - d.anchor.y;
      const items = d.items, start = d.start;
      for (let i = 0; i < items.length; i++) { items[i].x = start[2 * i] + dx; items[i].y = start[2 * i + 1] + dy; }
      d.movedMasses = true;
    } else if (d.kind === "pan") {
      this.ox = d.ox + sx - d.sx; this.oy = d.oy + sy - d.sy;
    } else if (d.kind === "box" || d.kind === "spring") {
      d.ex = sx; d.ey = sy;
    }
    this.kick();
  }

  pointerup(e) {
    this.pointers.delete(e.pointerId);
    const d = this.drag;
    if (!d) return;
    if (d.kind === "pinch") { if (this.pointers.size === 0) this.drag = null; return; }
    this.drag = null;
    const { sx, sy } = this.local(e);
    if (d.kind === "move" && d.moved) {
      this.doc.refreshRest(new Set(d.items));
      this.changed();
    } else if (d.kind === "spring" && d.moved) {
      const target = this.massAt(sx, sy);
      if (target !== d.mass) this.addSpringTo(d.mass, target, sx, sy);
    } else if (d.kind === "box" && d.moved) {
      const x0 = Math.min(d.sx, sx), x1 = Math.max(d.sx, sx), y0 = Math.min(d.sy, sy), y1 = Math.max(d.sy, sy);
      const inside = (m) => { const X = this.ox + m.x * this.s, Y = this.oy - m.y * this.s; return X >= x0 && X <= x1 && Y >= y0 && Y <= y1; };
      const masses = this.doc.masses.filter(inside);
      const set = new Set(masses);
      const links = this.doc.links.filter((l) => set.has(l.a) && set.has(l.b));
      if (d.shift) this.selectOnly([...this.selMasses, ...masses], [...this.selLinks, ...links]);
      else this.selectOnly(masses, links);
    } else if (!d.moved && (d.kind === "spring" || d.kind === "move")) {
      this.clickSelect(d.mass, null, d.shift);
    } else if (!d.moved && d.kind === "link") {
      this.clickSelect(null, d.link, d.shift);
    } else if (!d.moved && (d.kind === "empty" || d.kind === "box")) {
      if (d.kind === "empty") this.addMassAt(sx, sy);
      else if (!d.shift) this.clearSelection();
    }
    this.kick();
  }

  pointercancel(e) { this.pointers.delete(e.pointerId); this.cancelGesture(); }

  cancelGesture() {
    const d = this.drag;
    this.drag = null;
    if (d && d.kind === "move" && d.moved) {   // put the masses back: the step is undone
      d.items.forEach((m, i) => { m.x = d.start[2 * i]; m.y = d.start[2 * i + 1]; });
      this.undo.pop();
    }
    this.kick();
  }

  wheel(e) {
    e.preventDefault();
    const { sx, sy } = this.local(e);
    this.zoomAt(Math.exp(-e.deltaY * 0.0015), sx, sy);
  }

  clickSelect(mass, link, shift) {
    const set = mass ? this.selMasses : this.selLinks, item = mass || link;
    if (shift) { if (set.has(item)) set.delete(item); else set.add(item); this.onSelect(); this.kick(); }
    else this.selectOnly(mass ? [mass] : [], link ? [link] : []);
  }

  addMassAt(sx, sy) {
    if (this.doc.masses.length >= this.limits.masses) { this.onRefuse(`At most ${this.limits.masses} masses.`); return null; }
    const w = this.toWorld(sx, sy);
    this.checkpoint();
    const m = this.doc.addMass(this.snapped(w.x), this.snapped(Math.max(w.y, 0)));
    this.selectOnly([m]);
    this.changed();
    return m;
  }

  addSpringTo(a, b, sx, sy) {
    if (this.doc.links.length >= this.limits.links) { this.onRefuse(`At most ${this.limits.links} springs and muscles.`); return; }
    if (b && this.doc.links.some((l) => (l.a === a && l.b === b) || (l.a === b && l.b === a))) { this.selectOnly([], this.doc.links.filter((l) => (l.a === a && l.b === b) || (l.a === b && l.b === a))); return; }
    if (!b && this.doc.masses.length >= this.limits.masses) { this.onRefuse(`At most ${this.limits.masses} masses.`); return; }
    this.checkpoint();
    if (!b) { const w = this.toWorld(sx, sy); b = this.doc.addMass(this.snapped(w.x), this.snapped(Math.max(w.y, 0))); }
    const l = this.doc.addSpring(a, b);
    this.selectOnly([], l ? [l] : []);
    this.changed();
  }

  // ---- drawing ----
  kick() { this.dirty = true; if (!this.raf) this.raf = requestAnimationFrame((ts) => this.frame(ts)); }

  frame(ts) {
    this.raf = 0;
    if (this.destroyed) return;
    if (this.bench && this.bench.on) this.bench.ts.push(ts);
    if (this.dirty) {
      this.dirty = false;
      if (this.bench && this.bench.on) { const t0 = performance.now(); this.draw(); this.bench.draw.push(performance.now() - t0); }
      else this.draw();
    }
    if (this.bench && this.bench.on) this.kick();   // keep sampling the frame clock
  }

  draw() {
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    const w = r.width, hh = r.height;
    if (w < 2 || hh < 2) return;
    const dpr = window.devicePixelRatio || 1;
    const W = Math.round(w * dpr), H = Math.round(hh * dpr);
    if (c.width !== W || c.height !== H) { c.width = W; c.height = H; }
    const ctx = c.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const s = this.s, ox = this.ox, oy = this.oy;
    ctx.fillStyle = "#f7f9fc"; ctx.fillRect(0, 0, w, hh);
    // Grid (when it is at least 6 px apart), then the ground.
    const g = this.grid * s;
    if (g >= 6) {
      ctx.strokeStyle = this.snap ? "#d5deec" : "#e8edf5"; ctx.lineWidth = 1;
      ctx.beginPath();
      for (let x = ((ox % g) + g) % g; x < w; x += g) { ctx.moveTo(Math.round(x) + 0.5, 0); ctx.lineTo(Math.round(x) + 0.5, hh); }
      for (let y = ((oy % g) + g) % g; y < hh; y += g) { ctx.moveTo(0, Math.round(y) + 0.5); ctx.lineTo(w, Math.round(y) + 0.5); }
      ctx.stroke();
    }
    if (oy < hh) { ctx.fillStyle = "#efe6d8"; ctx.fillRect(0, Math.max(0, oy), w, hh - Math.max(0, oy)); }
    ctx.strokeStyle = "#8a6d46"; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(0, oy); ctx.lineTo(w, oy); ctx.stroke();

    const links = this.doc.links, masses = this.doc.masses;
    const lw = Math.max(1, Math.min(3, s * 0.9));
    ctx.lineCap = "round";
    for (const pass of [0, 1]) {   // springs, then muscles on top
      ctx.strokeStyle = pass ? "#d6336c" : "#3d4451";
      ctx.lineWidth = pass ? lw * 2.4 : lw;
      ctx.beginPath();
      for (let i = 0; i < links.length; i++) {
        const l = links[i];
        if (l.muscle !== (pass === 1)) continue;
        ctx.moveTo(ox + l.a.x * s, oy - l.a.y * s); ctx.lineTo(ox + l.b.x * s, oy - l.b.y * s);
      }
      ctx.stroke();
    }
    if (this.selLinks.size) {
      ctx.strokeStyle = "rgba(28,100,214,.55)"; ctx.lineWidth = lw * 2.4 + 5;
      ctx.beginPath();
      for (const l of this.selLinks) { ctx.moveTo(ox + l.a.x * s, oy - l.a.y * s); ctx.lineTo(ox + l.b.x * s, oy - l.b.y * s); }
      ctx.stroke();
    }
    // Selected masses get a halo filled under them (a stroked ring per mass costs several times
    // more to rasterize, which shows when all 400 are selected and dragged).
    if (this.selMasses.size) {
      ctx.fillStyle = "#5b93e8";
      ctx.beginPath();
      for (const m of this.selMasses) { const X = ox + m.x * s, Y = oy - m.y * s; ctx.moveTo(X + MASS_R + 3, Y); ctx.arc(X, Y, MASS_R + 3, 0, 6.2832); }
      ctx.fill();
    }
    ctx.fillStyle = "#111827";
    ctx.beginPath();
    for (let i = 0; i < masses.length; i++) {
      const X = ox + masses[i].x * s, Y = oy - masses[i].y * s;
      ctx.moveTo(X + MASS_R, Y); ctx.arc(X, Y, MASS_R, 0, 6.2832);
    }
    ctx.fill();
    if (this.doc.nodes.length) {
      ctx.fillStyle = "#6b7280";
      for (const n of this.doc.nodes) ctx.fillRect(ox + n.x * s - 4, oy - n.y * s - 4, 8, 8);
    }
    if (this.fault) {
      ctx.strokeStyle = "#dc2626"; ctx.lineWidth = 3; ctx.setLineDash([5, 3]);
      ctx.beginPath();
      const f = this.fault;
      if (f.mass) { const X = ox + f.mass.x * s, Y = oy - f.mass.y * s; ctx.moveTo(X + 11, Y); ctx.arc(X, Y, 11, 0, 6.2832); }
      if (f.link) { ctx.moveTo(ox + f.link.a.x * s, oy - f.link.a.y * s); ctx.lineTo(ox + f.link.b.x * s, oy - f.link.b.y * s); }
      ctx.stroke(); ctx.setLineDash([]);
    }
    const d = this.drag;
    if (d && d.moved && d.kind === "spring" && d.ex !== undefined) {
      ctx.strokeStyle = "#1c64d6"; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
      ctx.beginPath(); ctx.moveTo(ox + d.mass.x * s, oy - d.mass.y * s); ctx.lineTo(d.ex, d.ey); ctx.stroke(); ctx.setLineDash([]);
    }
    if (d && d.moved && d.kind === "box" && d.ex !== undefined) {
      ctx.fillStyle = "rgba(28,100,214,.08)"; ctx.strokeStyle = "#1c64d6"; ctx.lineWidth = 1;
      ctx.fillRect(Math.min(d.sx, d.ex), Math.min(d.sy, d.ey), Math.abs(d.ex - d.sx), Math.abs(d.ey - d.sy));
      ctx.strokeRect(Math.min(d.sx, d.ex) + 0.5, Math.min(d.sy, d.ey) + 0.5, Math.abs(d.ex - d.sx), Math.abs(d.ey - d.sy));
    }
  }

  destroy() {
    this.destroyed = true;
    this.resizeObserver.disconnect();
    if (this.raf) cancelAnimationFrame(this.raf);
  }
}

function segDist(px, py, ax, ay, bx, by) {
  const dx = bx - ax, dy = by - ay;
  const L = dx * dx + dy * dy;
  const t = L ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / L)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

