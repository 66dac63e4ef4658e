// SVG charts of the ladder's facts: the head-to-head heat map (GET /api/ladder/matrix) and a
// model's rating history with its ± uncertainty band (GET /api/models/{id}/facts). Each is drawn
// in units of its box's width, so labels keep their size on a phone; the callers redraw when the
// width changes a lot. Colours come from app.css classes (win, draw, loss), never from here.

import { h, fmt } from "./util.js";

const NS = "http://www.w3.org/2000/svg";

/** svg("rect", {x: 1}, child...) builds an SVG element. */
export function svg(tag, attrs = {}, ...children) {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, String(v));
  for (const c of children) if (c !== null && c !== undefined) el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return el;
}

/** "win" | "draw" | "loss" for an outcome of 1, 0.5 or 0. */
export function outcomeName(outcome) { return outcome > 0.75 ? "win" : outcome < 0.25 ? "loss" : "draw"; }

/**
 * The result went the other way than the fit expected: |actual − expected| beyond 0.5 by more than
 * the two decimals shown, so that a loss between equally rated models (0.5 give or take rounding)
 * is no upset.
 */
export function isUpset(cell) { return typeof cell.expected === "number" && Math.abs(cell.outcome - cell.expected) > 0.505; }

const clipText = (s, n) => (s.length > n ? s.slice(0, Math.max(1, n - 1)) + "…" : s);

/**
 * The head-to-head heat map: one square per (row, column) pair of the top N, coloured by the row's
 * outcome, a dot on upsets, a <title> with points and the expected score. Screen readers get the
 * same as a table (visually hidden), since a grid of squares says nothing to them.
 */
export function matrixChart(matrix, width) {
  const models = matrix.models || [];
  const cells = matrix.cells || [];
  const n = models.length;
  const W = Math.round(Math.max(280, Math.min(900, width || 640)));
  const labelW = Math.round(Math.min(170, Math.max(92, W * 0.26)));
  const cell = Math.max(10, Math.min(34, Math.floor((W - labelW - 4) / Math.max(1, n))));
  const headH = 22;
  const Wt = labelW + n * cell + 2, Ht = headH + n * cell + 2;
  const font = Math.max(9, Math.min(12, cell - 3));
  let played = 0;
  const root = svg("svg", { viewBox: `0 0 ${Wt} ${Ht}`, width: Wt, height: Ht, class: "h2h", "aria-hidden": "true" });
  models.forEach((m, j) => {
    root.append(svg("text", { x: labelW + j * cell + cell / 2, y: headH - 7, class: "axis", "text-anchor": "middle", "font-size": font }, j + 1));
  });
  const chars = Math.floor((labelW - 6) / (font * 0.62));
  models.forEach((m, i) => {
    const y = headH + i * cell;
    const label = svg("text", { x: labelW - 6, y: y + cell / 2 + font / 3, class: "axis row-label", "text-anchor": "end", "font-size": font },
      clipText(`${i + 1} ${m.name ?? `#${m.id}`}`, chars));
    root.append(label);
    for (let j = 0; j < n; j++) {
      const c = (cells[i] || [])[j];
      const x = labelW + j * cell;
      let kind = "none", title;
      if (i === j) { kind = "self"; title = m.name; }
      else if (c) {
        played++;
        kind = outcomeName(c.outcome);
        const exp = typeof c.expected === "number" ? `, expected ${c.expected.toFixed(2)}` : "";
        title = `${m.name} vs ${models[j].name}: ${kind}, ${c.points} points${exp}${isUpset(c) ? " (an upset)" : ""}`;
      } else title = `${m.name} vs ${models[j].name}: not played yet`;
      const g = svg("g", { class: `cell ${kind}` });
      g.dataset.row = i; g.dataset.col = j;
      g.append(svg("rect", { x: x + 0.5, y: y + 0.5, width: cell - 1, height: cell - 1, rx: Math.min(3, cell / 6) }),
        svg("title", {}, title));
      if (c && isUpset(c)) g.append(svg("circle", { cx: x + cell / 2, cy: y + cell / 2, r: Math.max(1.5, cell / 7), class: "upset" }));
      root.append(g);
    }
  });
  played /= 2;
  const pairs = (n * (n - 1)) / 2;
  const summary = `Head to head of the top ${n}: ${played} of ${pairs} pairings played`;
  const box = h("figure", { class: "h2h-figure", role: "group", "aria-label": summary });
  box.append(h("div", { class: "h2h-scroll" }, root), accessibleTable(models, cells), h("figcaption", { class: "muted small" }, summary,
    ". Each row against each column, from the row's side; hover a square for the points and the expected score."));
  return box;
}

// In a visually hidden box: a table itself is as wide as its content, whatever its own width says.
function accessibleTable(models, cells) {
  return h("div", { class: "sr-only" }, h("table", {},
    h("caption", {}, "Head to head: each row's result against each column"),
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Model"), models.map((m) => h("th", { scope: "col" }, m.name)))),
    h("tbody", {}, models.map((m, i) => h("tr", {}, h("th", { scope: "row" }, m.name), models.map((o, j) => {
      const c = (cells[i] || [])[j];
      if (i === j) return h("td", {}, "–");
      if (!c) return h("td", {}, "not played");
      return h("td", {}, `${outcomeName(c.outcome)}, ${c.points} points${typeof c.expected === "number" ? `, expected ${c.expected.toFixed(2)}` : ""}`);
    }))))));
}

/**
 * A rating history: points [{rating, uncertainty, cls, title}] oldest first, a line through the
 * ratings, the band rating ± uncertainty around it, a dot per point coloured by `cls`. The y range
 * holds every rating and the latest band whole (what the model's rating is now, and how sure);
 * earlier, wider bands are clipped at the chart's edge (they say "very unsure" just as well)
 * rather than flattening the line.
 */
export function historyChart(points, width, { caption = "" } = {}) {
  const W = Math.round(Math.max(300, Math.min(900, width || 640))), H = W < 500 ? 180 : 220;
  const padL = 44, padR = 10, padT = 10, padB = 24;
  const latest = points[points.length - 1];
  let lo = latest.rating - (latest.uncertainty || 0), hi = latest.rating + (latest.uncertainty || 0);
  for (const p of points) { lo = Math.min(lo, p.rating); hi = Math.max(hi, p.rating); }
  const pad = (hi - lo) * 0.05;
  lo -= pad; hi += pad;
  if (hi - lo < 50) { const c = (hi + lo) / 2; lo = c - 25; hi = c + 25; }
  const X = (i) => padL + (points.length > 1 ? i / (points.length - 1) : 0.5) * (W - padL - padR);
  const Y = (r) => padT + (1 - (r - lo) / (hi - lo)) * (H - padT - padB);
  const first = points[0], last = points[points.length - 1];
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, class: "rating-chart", role: "img",
    "aria-label": `Rating after each of ${points.length} facts, from ${fmt.rating(first.rating)} ${fmt.dev(first.uncertainty)} to ${fmt.rating(last.rating)} ${fmt.dev(last.uncertainty)}` });
  const clipId = `clip-${Math.random().toString(36).slice(2, 9)}`;
  root.append(svg("defs", {}, svg("clipPath", { id: clipId }, svg("rect", { x: padL, y: padT, width: W - padL - padR, height: H - padT - padB }))));
  const stepChoices = [10, 20, 25, 50, 100, 200, 250, 500];
  const step = stepChoices.find((st) => (hi - lo) / st <= 5) || 1000;
  for (let r = Math.ceil(lo / step) * step; r <= hi; r += step) {
    root.append(svg("line", { x1: padL, x2: W - padR, y1: Y(r), y2: Y(r), class: "grid" }),
      svg("text", { x: padL - 6, y: Y(r) + 4, class: "axis", "text-anchor": "end" }, r));
  }
  const upper = points.map((p, i) => `${X(i)},${Y(p.rating + (p.uncertainty || 0))}`);
  const lower = points.map((p, i) => `${X(i)},${Y(p.rating - (p.uncertainty || 0))}`).reverse();
  // A single point still gets a band: a short bar around the dot.
  const band = points.length > 1 ? upper.concat(lower).join(" ")
    : `${X(0) - 6},${Y(first.rating + (first.uncertainty || 0))} ${X(0) + 6},${Y(first.rating + (first.uncertainty || 0))} ${X(0) + 6},${Y(first.rating - (first.uncertainty || 0))} ${X(0) - 6},${Y(first.rating - (first.uncertainty || 0))}`;
  root.append(svg("polygon", { points: band, class: "band", "clip-path": `url(#${clipId})` }));
  root.append(svg("polyline", { points: points.map((p, i) => `${X(i)},${Y(p.rating)}`).join(" "), class: "line" }));
  points.forEach((p, i) => {
    root.append(svg("circle", { cx: X(i), cy: Y(p.rating), r: points.length > 60 ? 1.5 : 3, class: `dot ${p.cls || ""}` },
      p.title ? svg("title", {}, p.title) : null));
  });
  if (caption) root.append(svg("text", { x: W - padR, y: H - 6, class: "axis", "text-anchor": "end" }, caption));
  return root;
}
