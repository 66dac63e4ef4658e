// The bout player: one canvas and its controls, for a stored replay (decodeReplay) or a live
// stream (ReplayStream, fed by live.js). Frames play at the engine's 50 frames/s times the speed.
// Keyboard: space or K play/pause, left/right or , . one frame (shift: one second), up/down speed,
// Home/End first/last frame, F full screen, L back to live. The seek bar marks the keyframes
// (the replay's seek points) and, once known, the first contact; "Link" copies ?t=seconds.

import { h, clear } from "./util.js";
import { COLORS, fitCanvas } from "./draw.js";
import { frameAtOrBefore } from "./replay.js";

const FPS = 50;
const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
const MIN_VIEW = 320;   // px of world shown at least

export class Player {
  constructor(opts = {}) {
    this.opts = opts;
    this.replay = null;
    this.live = false;
    this.following = true;   // live: stay at the newest frame
    this.pos = 0;            // playback position in frames (fractional)
    this.playing = false;
    this.speed = 1;
    this.cam = null;
    this.lastTs = null;
    this.raf = 0;
    this.dirty = true;
    this.shown = -1;
    this.message = "";
    this.bench = typeof window !== "undefined" && window.sodaBench ? window.sodaBench : null;
    this.build();
    this.onKey = this.onKey.bind(this);
    document.addEventListener("keydown", this.onKey);
    this.resizeObserver = new ResizeObserver(() => { this.dirty = true; this.kick(); });
    this.resizeObserver.observe(this.stage);
    this.kick();
  }

  build() {
    this.canvas = h("canvas", { class: "player-canvas", role: "img", "aria-label": "Bout" });
    this.leftName = h("span", { class: "side-name left" });
    this.rightName = h("span", { class: "side-name right" });
    this.liveBadge = h("span", { class: "live-badge", hidden: true }, "LIVE");
    this.overlay = h("div", { class: "player-message", role: "status", "aria-live": "polite" });
    this.scoreBox = h("div", { class: "player-score", hidden: true, role: "status" });
    this.stage = h("div", { class: "player-stage" }, this.canvas, this.overlay, this.scoreBox,
      h("div", { class: "player-names" }, this.leftName, h("span", { class: "vs" }, "vs"), this.rightName, this.liveBadge));
    this.playBtn = h("button", { type: "button", class: "btn icon play", "aria-label": "Play", title: "Play / pause (space)",
      onclick: () => this.toggle() }, icon("play"));
    this.restartBtn = h("button", { type: "button", class: "btn icon secondary", "aria-label": "Back to the start", title: "Start (Home)",
      onclick: () => this.seek(this.firstFrame()) }, icon("restart"));
    this.seekInput = h("input", { type: "range", min: 0, max: 0, value: 0, step: 1, class: "seek", "aria-label": "Seek to frame" });
    this.markers = h("div", { class: "seek-markers", "aria-hidden": "true" });
    this.seekWrap = h("div", { class: "seek-wrap" }, this.markers, this.seekInput);
    this.backBtn = h("button", { type: "button", class: "btn icon secondary step-back", "aria-label": "One frame back", title: "One frame back (←)",
      onclick: () => this.step(-1) }, icon("back"));
    this.fwdBtn = h("button", { type: "button", class: "btn icon secondary step-forward", "aria-label": "One frame forward", title: "One frame forward (→)",
      onclick: () => this.step(1) }, icon("forward"));
    this.fsBtn = h("button", { type: "button", class: "btn icon secondary fullscreen", "aria-label": "Full screen", title: "Full screen (F)",
      onclick: () => this.toggleFullscreen() }, icon("fullscreen"));
    this.linkBtn = h("button", { type: "button", class: "btn small secondary moment-link", title: "Copy a link to this moment",
      hidden: !this.opts.momentLinks, onclick: () => this.copyMomentLink() }, "Link");
    this.seekInput.addEventListener("input", () => { this.following = false; this.seek(Number(this.seekInput.value), true); });
    this.speedSelect = h("select", { class: "speed", "aria-label": "Playback speed", title: "Speed (up/down)" },
      SPEEDS.map((s) => h("option", { value: s, selected: s === 1 }, `${s}×`)));
    this.speedSelect.addEventListener("change", () => this.setSpeed(Number(this.speedSelect.value)));
    this.frameText = h("span", { class: "frame-counter", "aria-label": "Frame" }, "–");
    this.liveBtn = h("button", { type: "button", class: "btn small", hidden: true, onclick: () => this.goLive() }, "Go live");
    this.controls = h("div", { class: "player-controls" },
      this.restartBtn, this.backBtn, this.playBtn, this.fwdBtn, this.seekWrap, this.speedSelect, this.frameText, this.liveBtn, this.linkBtn, this.fsBtn);
    this.legend = h("p", { class: "player-legend" },
      h("span", { class: "key centre" }), "centre line ", h("span", { class: "key contact" }), "first contact ",
      h("span", { class: "key spring-l" }), "springs ", h("span", { class: "key muscle-l" }), "muscles ",
      h("span", { class: "key mass-l" }), "masses");
    this.el = h("div", { class: "player" + (this.opts.tv ? " tv" : ""), tabindex: -1 }, this.stage, this.controls, this.legend);
  }

  /** Shows a decoded replay or a live ReplayStream (with live = true). */
  setReplay(replay, { live = false, autoplay = true } = {}) {
    this.replay = replay;
    this.live = live;
    this.following = live;
    this.cam = null;
    this.pos = live ? Math.max(replay.current, 0) : 0;
    this.playing = autoplay;
    this.lastTs = null;
    this.shown = -1;
    const H = replay.header;
    this.leftName.textContent = H.left.name || "left";
    this.rightName.textContent = H.right.name || "right";
    this.canvas.setAttribute("aria-label", `Bout: ${H.left.name} (blue, left) against ${H.right.name} (orange, right), ${H.ruleset} rules`);
    this.seekInput.max = H.frames;
    this.liveBadge.hidden = !live;
    this.liveBadge.textContent = "LIVE";
    this.setMessage("");
    this.ended = false;
    this.frameStage();
    this.drawMarkers();
    this.updateScore();
    this.dirty = true;
    this.kick();
  }

  /**
   * The stage's shape from the creatures' extent (every keyframe of a stored replay, the first
   * frame of a live one), so the picture is the creatures and not the sky. The TV fills its window
   * instead, and draw() centres the creatures there.
   */
  frameStage() {
    const R = this.replay, H = R.header;
    const L = H.left.masses, M = H.right.masses;
    let x0 = Infinity, x1 = -Infinity, y1 = 0;
    const look = (fr) => {
      if (!fr) return;
      let a = Infinity, b = -Infinity;
      for (let i = 0; i < L; i++) { a = Math.min(a, fr[i]); b = Math.max(b, fr[i]); y1 = Math.max(y1, fr[L + i]); }
      for (let i = 0; i < M; i++) { a = Math.min(a, fr[2 * L + i]); b = Math.max(b, fr[2 * L + i]); y1 = Math.max(y1, fr[2 * L + M + i]); }
      if (b - a > x1 - x0) { x0 = a; x1 = b; }
    };
    const N = Math.max(1, H.keyframeInterval || 50);
    if (this.live) look(frameAtOrBefore(R, Math.max(0, R.current)));
    else for (let f = 0; f <= H.frames; f += N) look(R.frames[f]);
    if (!isFinite(x0) || this.opts.tv) { this.stage.style.aspectRatio = ""; return; }
    const viewW = Math.max(MIN_VIEW, (x1 - x0) * 1.2);
    const viewH = Math.max(40, y1 * 1.35) / 0.84;
    const narrow = this.stage.clientWidth > 0 && this.stage.clientWidth < 560;   // a phone: keep some height
    this.stage.style.aspectRatio = String(Math.max(narrow ? 1.2 : 1.6, Math.min(narrow ? 2 : 3.2, viewW / viewH)).toFixed(3));
  }

  /** Ticks on the seek bar: every keyframe, and the first contact once the trailer tells it. */
  drawMarkers() {
    clear(this.markers);
    const R = this.replay;
    if (!R || !R.header || !R.header.frames) return;
    const F = R.header.frames, N = R.header.keyframeInterval;
    const pct = (f) => `${(100 * f) / F}%`;
    if (N > 0 && F / N <= 400) {
      for (let f = N; f < F; f += N) this.markers.append(h("span", { class: "mark keyframe", style: `left: ${pct(f)}` }));
    }
    const c = R.trailer && R.trailer.contact;
    if (c) this.markers.append(h("span", { class: "mark contact", style: `left: ${pct(c.frame)}`, title: `first contact, frame ${c.frame}` }));
    this.markersFor = R.trailer ? "trailer" : "header";
  }

  toggleFullscreen() {
    if (document.fullscreenElement) document.exitFullscreen?.().catch(() => {});
    else (this.opts.fullscreenEl || this.el).requestFullscreen?.().catch(() => {});
  }

  /** The page's address with ?t= at the current moment (seconds, one decimal). */
  momentUrl() {
    const u = new URL(location.href);
    u.searchParams.set("t", (Math.floor(this.pos) / FPS).toFixed(1));
    return u.toString();
  }
  copyMomentLink() {
    const url = this.momentUrl();
    history.replaceState(null, "", url);
    navigator.clipboard?.writeText(url).then(() => { this.linkBtn.textContent = "Copied"; setTimeout(() => { this.linkBtn.textContent = "Link"; }, 1500); }, () => {});
  }

  /** Shows the moment at t seconds, paused (a ?t= link). */
  seekSeconds(t) { if (this.replay) { this.pause(); this.seek(t * FPS); } }

  /** A live stream got frames (or its trailer). */
  update() {
    if (!this.replay) return;
    if (this.replay.trailer && this.markersFor !== "trailer") this.drawMarkers();
    if (this.live && this.replay.trailer) this.liveBadge.textContent = "ENDED";
    this.dirty = true;
    this.kick();
  }

  setMessage(text) {
    this.message = text;
    this.overlay.textContent = text;
    this.overlay.hidden = !text;
  }

  firstFrame() { return this.live && this.replay ? Math.max(0, this.replay.firstFrame) : 0; }
  lastFrame() {
    if (!this.replay) return 0;
    return this.live ? Math.max(0, this.replay.current) : this.replay.header.frames;
  }

  toggle() { this.playing ? this.pause() : this.play(); }
  play() {
    if (!this.replay) return;
    if (this.pos >= this.lastFrame() && (!this.live || this.replay.trailer)) {
      this.pos = this.firstFrame();   // at the end: play again from the start
      this.following = false;
      this.cam = null;
    }
    this.playing = true; this.lastTs = null; this.dirty = true; this.kick();
  }
  pause() { this.playing = false; this.following = false; this.dirty = true; this.kick(); }
  goLive() { this.following = true; this.playing = true; this.pos = this.lastFrame(); this.dirty = true; this.kick(); }
  setSpeed(s) {
    this.speed = s;
    this.speedSelect.value = String(s);
    this.lastTs = null;
  }
  seek(f, fromInput = false) {
    if (!this.replay) return;
    const last = this.lastFrame();
    this.pos = Math.max(this.firstFrame(), Math.min(last, Math.round(f)));
    if (this.live && this.pos < last) this.following = false;
    if (!fromInput) this.seekInput.value = String(this.pos);
    this.cam = null;   // jump: no camera glide
    this.dirty = true;
    this.kick();
  }
  step(n) { this.pause(); this.seek(Math.floor(this.pos) + n); }

  onKey(e) {
    if (!this.el.isConnected || !this.replay || e.altKey || e.ctrlKey || e.metaKey) return;
    const t = e.target;
    const tag = t && t.tagName;
    if (tag === "TEXTAREA" || tag === "SELECT" || (tag === "INPUT" && t.type !== "range")) return;
    if (this.opts.scopedKeys && !this.el.contains(t)) return;   // a page with keys of its own
    if (tag === "INPUT" && t.type === "range" && e.key.startsWith("Arrow")) return;  // the slider's own
    switch (e.key) {
      case " ":
        if (tag === "BUTTON") return;   // the button's own click
        this.toggle(); break;
      case "k": case "K": this.toggle(); break;
      case "ArrowLeft": case ",": this.step(e.shiftKey ? -FPS : -1); break;
      case "ArrowRight": case ".": this.step(e.shiftKey ? FPS : 1); break;
      case "f": case "F": this.toggleFullscreen(); break;
      case "ArrowUp": this.setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(this.speed) + 1)]); break;
      case "ArrowDown": this.setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(this.speed) - 1)]); break;
      case "Home": this.pause(); this.seek(this.firstFrame()); break;
      case "End": this.pause(); this.seek(this.lastFrame()); break;
      case "l": case "L": if (this.live) this.goLive(); else return; break;
      default: return;
    }
    e.preventDefault();
  }

  kick() {
    if (!this.raf && this.el) this.raf = requestAnimationFrame((ts) => this.tick(ts));
  }

  tick(ts) {
    this.raf = 0;
    if (!this.el.isConnected && this.destroyed) return;
    const dt = this.lastTs === null ? 0 : Math.min(100, ts - this.lastTs);
    this.lastTs = ts;
    if (this.replay && this.playing) {
      const last = this.lastFrame();
      if (this.live && this.following) {
        // Follow the stream at real time, a few frames behind its edge to absorb network jitter.
        this.pos += (dt / 1000) * FPS;
        if (this.pos > last) this.pos = last;
        if (this.pos < last - 25) this.pos = last - 3;
        if (this.replay.trailer && this.pos >= last) this.playing = false;   // the stream ended
      } else {
        this.pos += (dt / 1000) * FPS * this.speed;
        if (this.pos >= last) {
          this.pos = last;
          if (!this.live || this.replay.trailer) this.playing = false;
        }
      }
      this.dirty = true;
    }
    if (this.dirty) {
      if (this.bench) {
        const t0 = performance.now();
        this.draw(dt);
        this.bench.draw = (this.bench.draw || []);
        if (this.bench.on) this.bench.draw.push(performance.now() - t0);
      } else {
        this.draw(dt);
      }
    }
    if (this.bench) this.bench.push(ts, Math.floor(this.pos));
    if (this.playing || this.dirty) this.kick();
  }

  draw(dt) {
    this.dirty = false;
    const rect = this.stage.getBoundingClientRect();
    const w = rect.width, hh = rect.height;
    if (w < 2 || hh < 2) return;
    const ctx = fitCanvas(this.canvas, w, hh);
    ctx.fillStyle = "#f5f8fc";
    ctx.fillRect(0, 0, w, hh);
    const R = this.replay;
    if (!R || !R.header) { this.updateControls(); return; }
    const H = R.header;
    const f = Math.floor(this.pos);
    const frame = frameAtOrBefore(R, f);
    const L = H.left.masses, Rm = H.right.masses;

    // Camera: the box around both creatures and the ground, eased towards when playing.
    let x0 = Infinity, x1 = -Infinity, y1 = 0;
    for (let i = 0; i < L; i++) { const x = frame[i]; if (x < x0) x0 = x; if (x > x1) x1 = x; const y = frame[L + i]; if (y > y1) y1 = y; }
    for (let i = 0; i < Rm; i++) { const x = frame[2 * L + i]; if (x < x0) x0 = x; if (x > x1) x1 = x; const y = frame[2 * L + Rm + i]; if (y > y1) y1 = y; }
    if (!isFinite(x0)) { x0 = H.centreX - MIN_VIEW / 2; x1 = H.centreX + MIN_VIEW / 2; }
    const aspect = w / hh;
    const targetW = Math.max(MIN_VIEW, (x1 - x0) * 1.2, y1 * 1.35 * aspect);
    const targetCx = (x0 + x1) / 2;
    if (!this.cam || dt === 0 && !this.playing) {
      this.cam = { cx: targetCx, w: targetW };
    } else {
      const k = 1 - Math.exp(-dt / 300);
      this.cam.cx += (targetCx - this.cam.cx) * k;
      // Zoom out at once when something would leave the view, in gently otherwise.
      this.cam.w = targetW > this.cam.w ? targetW : this.cam.w + (targetW - this.cam.w) * k * 0.5;
    }
    const s = w / this.cam.w;
    // The creatures' height in view, eased like the width; the ground sits so that they are
    // centred when the view is wider than they are tall (the TV), and low otherwise.
    this.cam.y1 = this.cam.y1 === undefined || dt === 0 ? y1 : this.cam.y1 + (y1 - this.cam.y1) * (1 - Math.exp(-dt / 300));
    const groundY = Math.max(hh * 0.6, Math.min(hh * 0.84, hh * 0.45 + this.cam.y1 * s * 0.5));
    const X = (x) => (x - this.cam.cx) * s + w / 2;
    const Y = (y) => groundY - y * s;

    // Ground, with a tick every 50 px so motion reads even when the camera follows.
    ctx.fillStyle = "#ece2d2";
    ctx.fillRect(0, groundY, w, hh - groundY);
    ctx.strokeStyle = COLORS.groundLine;
    ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(0, groundY); ctx.lineTo(w, groundY); ctx.stroke();
    const step = 50;
    const wx0 = this.cam.cx - this.cam.w / 2, wx1 = this.cam.cx + this.cam.w / 2;
    ctx.strokeStyle = "#c9b79b"; ctx.lineWidth = 1;
    ctx.beginPath();
    for (let gx = Math.ceil(wx0 / step) * step; gx <= wx1; gx += step) { ctx.moveTo(X(gx), groundY); ctx.lineTo(X(gx), groundY + 6); }
    ctx.stroke();

    // Centre line (from the header) and, once it happened, the first contact's line.
    ctx.setLineDash([6, 6]);
    ctx.strokeStyle = COLORS.centre; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(X(H.centreX), 0); ctx.lineTo(X(H.centreX), groundY); ctx.stroke();
    ctx.setLineDash([]);
    const contact = R.trailer && R.trailer.contact;
    if (contact && f >= contact.frame) {
      ctx.strokeStyle = COLORS.contact; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(X(contact.x), 0); ctx.lineTo(X(contact.x), groundY); ctx.stroke();
    }

    drawSide(ctx, frame, 0, L, H.left.links, X, Y, s, COLORS.left, COLORS.leftMuscle, COLORS.leftMass);
    drawSide(ctx, frame, 2 * L, Rm, H.right.links, X, Y, s, COLORS.right, COLORS.rightMuscle, COLORS.rightMass);
    this.shown = f;
    if (this.onFirstDraw) this.onFirstDraw();
    this.updateControls();
  }

  updateControls() {
    const R = this.replay;
    const want = this.playing ? "pause" : "play";
    if (this.playBtn.dataset.icon !== want) {
      this.playBtn.dataset.icon = want;
      this.playBtn.replaceChildren(icon(want));
      this.playBtn.setAttribute("aria-label", this.playing ? "Pause" : "Play");
    }
    if (!R || !R.header) { this.frameText.textContent = "–"; return; }
    const f = Math.floor(this.pos);
    if (document.activeElement !== this.seekInput) this.seekInput.value = String(f);
    const F = R.header.frames;
    const t = f / FPS;
    this.frameText.textContent = `${f} / ${F} · ${t.toFixed(1)} s`;
    this.liveBtn.hidden = !(this.live && !this.following && !R.trailer);
    this.updateScore();
  }

  updateScore() {
    const R = this.replay;
    const end = R && R.trailer && Math.floor(this.pos) >= R.header.frames;
    this.scoreBox.hidden = !end;
    if (!end) return;
    if (!this.ended) { this.ended = true; if (this.opts.onEnd) this.opts.onEnd(); }
    const t = R.trailer, H = R.header;
    const text = t.winner === "draw" ? `Draw · score ${t.score}`
      : `${(t.winner === "left" ? H.left.name : H.right.name) || t.winner} wins · score ${t.score > 0 ? "+" : ""}${t.score}`;
    if (this.scoreBox.textContent !== text) {
      this.scoreBox.textContent = text;
      this.scoreBox.className = `player-score ${t.winner}`;
    }
  }

  destroy() {
    this.destroyed = true;
    document.removeEventListener("keydown", this.onKey);
    this.resizeObserver.disconnect();
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
  }
}

const ICONS = {
  play: "M5 3.5v13l11-6.5z",
  pause: "M5 3.5h3.5v13H5zM11.5 3.5H15v13h-3.5z",
  restart: "M4 3.5h2.2v13H4zM16.5 3.5v13L7.5 10z",
  back: "M13.8 3.5h2.2v13h-2.2zM12 3.5v13L4 10z",
  forward: "M4 3.5h2.2v13H4zM8 3.5v13l8-6.5z",
  fullscreen: "M3 3h5v2H5v3H3zM12 3h5v5h-2V5h-3zM3 12h2v3h3v2H3zM15 12h2v5h-5v-2h3z",
};
function icon(name) {
  const ns = "http://www.w3.org/2000/svg";
  const svg = document.createElementNS(ns, "svg");
  svg.setAttribute("viewBox", "0 0 20 20");
  svg.setAttribute("width", "18");
  svg.setAttribute("height", "18");
  svg.setAttribute("aria-hidden", "true");
  svg.setAttribute("focusable", "false");
  const path = document.createElementNS(ns, "path");
  path.setAttribute("d", ICONS[name]);
  path.setAttribute("fill", "currentColor");
  svg.append(path);
  return svg;
}

function drawSide(ctx, frame, base, M, links, X, Y, s, springColor, muscleColor, massColor) {
  if (M === 0) return;
  const xs = base, ys = base + M;
  const lw = Math.max(1, Math.min(2.5, s * 1.1));
  ctx.lineCap = "round";
  ctx.strokeStyle = muscleColor;
  ctx.lineWidth = lw * 2.4;
  ctx.beginPath();
  for (let i = 0; i < links.length; i++) {
    const l = links[i];
    if (!l.muscle) continue;
    ctx.moveTo(X(frame[xs + l.a]), Y(frame[ys + l.a]));
    ctx.lineTo(X(frame[xs + l.b]), Y(frame[ys + l.b]));
  }
  ctx.stroke();
  ctx.strokeStyle = springColor;
  ctx.lineWidth = lw;
  ctx.beginPath();
  for (let i = 0; i < links.length; i++) {
    const l = links[i];
    if (l.muscle) continue;
    ctx.moveTo(X(frame[xs + l.a]), Y(frame[ys + l.a]));
    ctx.lineTo(X(frame[xs + l.b]), Y(frame[ys + l.b]));
  }
  ctx.stroke();
  const r = Math.max(1.2, Math.min(3.5, s * 1.6));
  ctx.fillStyle = massColor;
  ctx.beginPath();
  for (let i = 0; i < M; i++) {
    const x = X(frame[xs + i]), y = Y(frame[ys + i]);
    ctx.rect(x - r, y - r, 2 * r, 2 * r);
  }
  ctx.fill();
}

