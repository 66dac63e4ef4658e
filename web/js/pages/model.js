// A model: its drawing, parameters, rating over time, recent bouts, XML download and a challenge.

import { h, clear, fmt, describeResult, outcomeFor, poller } from "../util.js";
import { api, account, ApiError } from "../api.js";
import { loadModel, drawModel, fitCanvas } from "../draw.js";
import { accountBox } from "../account.js";
import { navigate } from "../router.js";

export async function render(main, params) {
  const id = Number(params.id);
  let model;
  try {
    model = await api.model(id);
  } catch (e) {
    clear(main).append(h("h1", {}, "Model not found"), h("p", { class: "form-error" }, e.message));
    return;
  }
  document.title = `${model.name} · SodaSumo`;
  const canvas = h("canvas", { class: "model-canvas", role: "img", "aria-label": `Drawing of ${model.name}` });
  const paramsList = h("dl", { class: "params" });
  const comment = h("p", { class: "comment" });
  const chart = h("div", { class: "chart" });
  const bouts = h("div", { class: "table-wrap" });
  clear(main).append(
    h("div", { class: "page-head" },
      h("h1", {}, model.name, model.retired ? h("span", { class: "badge" }, "retired") : null),
      h("p", { class: "muted" }, `#${model.id} by ${model.owner?.name ?? "?"} · uploaded ${fmt.date(model.created)}`)),
    h("div", { class: "model-grid" },
      h("section", { class: "card drawing", "aria-label": "Drawing" },
        h("div", { class: "canvas-box" }, canvas),
        h("p", { class: "legend" },
          h("span", { class: "key mass" }), "masses ", h("span", { class: "key spring" }), "springs ",
          h("span", { class: "key muscle" }), "muscles"),
        comment,
        h("a", { class: "btn secondary", href: `/api/models/${id}/xml`, download: `${safeName(model.name)}.xml` }, "Download XML")),
      h("section", { class: "card", "aria-labelledby": "stats-title" },
        h("h2", { id: "stats-title" }, "Rating"),
        h("p", { class: "big-rating" }, fmt.rating(model.rating), " ", h("span", { class: "dev" }, fmt.dev(model.deviation)),
          model.rank ? h("span", { class: "rank" }, ` · rank ${model.rank}`) : null),
        h("p", {}, `${model.matches} matches · ${model.wins} won, ${model.draws} drawn, ${model.losses} lost`,
          model.placement_remaining ? ` · ${model.placement_remaining} placement matches to play` : ""),
        paramsList)),
    h("section", { class: "card", "aria-labelledby": "chart-title" }, h("h2", { id: "chart-title" }, "Rating over time"), chart),
    h("section", { class: "card", "aria-labelledby": "bouts-title" }, h("h2", { id: "bouts-title" }, "Recent bouts"), bouts),
    challengeSection(model));

  const counts = [["Masses", model.masses], ["Springs", model.springs], ["Muscles", model.muscles]];
  fillParams(paramsList, counts, null);
  renderChart(chart, model);
  renderBouts(bouts, model.recent_bouts || [], id);

  let parsed = null;
  const redraw = () => {
    if (!parsed) return;
    const w = canvas.parentElement.clientWidth || 300;
    const hh = Math.round(Math.min(320, Math.max(180, w * 0.55)));
    const ctx = fitCanvas(canvas, w, hh);
    canvas.style.height = `${hh}px`;
    ctx.clearRect(0, 0, w, hh);
    drawModel(ctx, parsed, w, hh, { pad: 16, ground: true });
  };
  let latest = model, chartWidth = chart.clientWidth;
  const ro = new ResizeObserver(() => {
    redraw();
    // The chart is drawn in units of its box's width: redraw it when that changed a lot.
    if (Math.abs(chart.clientWidth - chartWidth) > 60) { chartWidth = chart.clientWidth; renderChart(chart, latest); }
  });
  ro.observe(canvas.parentElement);
  ro.observe(chart);
  try {
    parsed = await loadModel(id);
    comment.textContent = parsed.comment || "";
    fillParams(paramsList, counts, parsed);
    redraw();
  } catch (e) {
    comment.textContent = `Could not draw the model: ${e.message}`;
  }
  const stop = poller(async () => {
    const fresh = await api.model(id);
    latest = fresh;
    renderBouts(bouts, fresh.recent_bouts || [], id);
    renderChart(chart, fresh);
  }, 10000);
  return () => { ro.disconnect(); stop(); };
}

function safeName(name) { return (name || "model").replace(/[^A-Za-z0-9_.-]+/g, "_"); }

function fillParams(dl, counts, parsed) {
  clear(dl);
  const rows = [...counts];
  if (parsed) {
    rows.push(["Friction", fmt.num(parsed.friction)], ["Gravity", fmt.num(parsed.gravity)],
      ["Springyness", fmt.num(parsed.springyness)], ["Wave amplitude", fmt.num(parsed.wave.amplitude)],
      ["Wave speed", fmt.num(parsed.wave.speed)], ["Wave phase", fmt.num(parsed.wave.phase)]);
  }
  for (const [k, v] of rows) dl.append(h("div", {}, h("dt", {}, k), h("dd", {}, String(v))));
}

/** An SVG line of rating_after over the model's matches (oldest first), with the deviation band. */
function renderChart(box, model) {
  clear(box);
  const hist = (model.matches_history || []).slice().reverse();
  if (!hist.length) { box.append(h("p", { class: "muted" }, "No rated matches yet.")); return; }
  // The API sends the latest 100 matches: start from the initial 1500 ± 350 only when that is all.
  const complete = typeof model.matches !== "number" || model.matches <= hist.length;
  const pts = (complete ? [{ r: hist[0].rating_before ?? 1500, d: 350, m: null }] : []).concat(
    hist.map((m) => ({ r: m.rating_after, d: m.deviation_after ?? 0, m })));
  // The chart's own units follow the box's width, so its labels keep their size on a phone.
  const W = Math.round(Math.max(300, Math.min(900, box.clientWidth || 640))), H = W < 500 ? 180 : 220;
  const padL = 44, padR = 10, padT = 10, padB = 24;
  let lo = Infinity, hi = -Infinity;
  for (const p of pts) { lo = Math.min(lo, p.r - Math.min(p.d, 150)); hi = Math.max(hi, p.r + Math.min(p.d, 150)); }
  if (hi - lo < 50) { const c = (hi + lo) / 2; lo = c - 25; hi = c + 25; }
  const X = (i) => padL + (i / Math.max(1, pts.length - 1)) * (W - padL - padR);
  const Y = (r) => padT + (1 - (r - lo) / (hi - lo)) * (H - padT - padB);
  const ns = "http://www.w3.org/2000/svg";
  const el = (tag, attrs) => { const e = document.createElementNS(ns, tag); for (const k in attrs) e.setAttribute(k, attrs[k]); return e; };
  const svg = el("svg", { viewBox: `0 0 ${W} ${H}`, class: "rating-chart", role: "img",
    "aria-label": `Rating over ${hist.length} matches, from ${Math.round(pts[0].r)} to ${Math.round(pts[pts.length - 1].r)}` });
  const band = pts.map((p, i) => `${X(i)},${Y(p.r + Math.min(p.d, 150))}`).concat(
    pts.map((p, i) => `${X(i)},${Y(p.r - Math.min(p.d, 150))}`).reverse());
  svg.append(el("polygon", { points: band.join(" "), class: "band" }));
  // Round grid lines: a step of 10, 25, 50, 100 ... giving at most five lines.
  const stepChoices = [10, 20, 25, 50, 100, 200, 250, 500];
  const step = stepChoices.find((st) => (hi - lo) / st <= 5) || 1000;
  for (let r = Math.ceil(lo / step) * step; r <= hi; r += step) {
    svg.append(el("line", { x1: padL, x2: W - padR, y1: Y(r), y2: Y(r), class: "grid" }));
    const label = el("text", { x: padL - 6, y: Y(r) + 4, class: "axis", "text-anchor": "end" });
    label.textContent = r;
    svg.append(label);
  }
  svg.append(el("polyline", { points: pts.map((p, i) => `${X(i)},${Y(p.r)}`).join(" "), class: "line" }));
  pts.forEach((p, i) => {
    if (!p.m) return;
    const c = el("circle", { cx: X(i), cy: Y(p.r), r: pts.length > 60 ? 1.5 : 3, class: `dot ${p.m.result}` });
    const title = el("title", {});
    title.textContent = `${p.m.kind} match ${p.m.id} vs #${p.m.opponent}: ${p.m.result} (${p.m.points > 0 ? "+" : ""}${p.m.points}), rating ${Math.round(p.m.rating_after)}`;
    c.append(title);
    svg.append(c);
  });
  const xl = el("text", { x: W - padR, y: H - 6, class: "axis", "text-anchor": "end" });
  xl.textContent = complete ? `${hist.length} matches` : `latest ${hist.length} of ${model.matches} matches`;
  svg.append(xl);
  box.append(svg);
}

function renderBouts(box, bouts, id) {
  clear(box);
  if (!bouts.length) { box.append(h("p", { class: "muted" }, "No bouts yet.")); return; }
  const rows = bouts.map((b) => {
    const mine = b.left?.id === id ? "left" : "right";
    const opp = mine === "left" ? b.right : b.left;
    const o = outcomeFor(b, id);
    return h("tr", {},
      h("td", {}, h("a", { href: `/bouts/${b.id}` }, `#${b.id}`)),
      h("td", { class: "hide-narrow" }, b.kind),
      h("td", {}, opp ? h("a", { href: `/models/${opp.id}` }, opp.name) : "?", h("span", { class: "muted small nowrap side-note" }, ` (${mine === "left" ? "as left" : "as right"})`)),
      h("td", {}, o ? h("span", { class: `outcome ${o}` }, o) : h("span", { class: "muted" }, b.status)),
      h("td", { class: "hide-narrow" }, describeResult(b)),
      h("td", { class: "hide-narrow" }, h("a", { href: `/bouts/${b.id}`, class: "btn small secondary", "aria-label": `Watch bout ${b.id}` }, "Watch")));
  });
  box.append(h("table", { class: "bouts" },
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Bout"), h("th", { scope: "col", class: "hide-narrow" }, "Kind"),
      h("th", { scope: "col" }, "Opponent"), h("th", { scope: "col" }, "Outcome"),
      h("th", { scope: "col", class: "hide-narrow" }, "Result"), h("th", { scope: "col", class: "hide-narrow" }, h("span", { class: "sr-only" }, "Watch")))),
    h("tbody", {}, rows)));
}

function challengeSection(model) {
  const section = h("section", { class: "card", "aria-labelledby": "challenge-title" }, h("h2", { id: "challenge-title" }, "Challenge"));
  const body = h("div");
  section.append(body);
  const renderForm = async () => {
    clear(body);
    if (!account.token) {
      body.append(h("p", { class: "muted" }, "Register to ask for a bout against another model."), accountBox(renderForm));
      return;
    }
    const select = h("select", { id: "challenge-opponent", name: "opponent", required: true });
    const ruleset = h("select", { id: "challenge-ruleset", name: "ruleset" },
      h("option", { value: "" }, "server default"), h("option", { value: "arena" }, "arena"), h("option", { value: "classic" }, "classic"));
    const seconds = h("input", { id: "challenge-seconds", name: "seconds", type: "number", min: 1, max: 600, value: 30, inputmode: "numeric" });
    const side = h("select", { id: "challenge-side", name: "side" },
      h("option", { value: "left" }, `${model.name} on the left`), h("option", { value: "right" }, `${model.name} on the right`));
    const live = h("input", { id: "challenge-live", name: "live", type: "checkbox", checked: true });
    const msg = h("p", { class: "form-error", role: "alert" });
    const form = h("form", { class: "challenge-form", onsubmit: async (e) => {
      e.preventDefault();
      msg.textContent = "";
      const other = Number(select.value);
      const spec = side.value === "left" ? { left: model.id, right: other } : { left: other, right: model.id };
      if (ruleset.value) spec.ruleset = ruleset.value;
      spec.seconds = Number(seconds.value) || 30;
      if (live.checked) spec.live = true;
      try {
        const r = await api.challenge(spec);
        navigate(`/bouts/${r.id}`);
      } catch (err) {
        msg.textContent = err instanceof ApiError ? `${err.message}${err.where ? ` (${err.where})` : ""}` : String(err);
      }
    } },
      h("div", { class: "field" }, h("label", { for: "challenge-opponent" }, "Opponent"), select),
      h("div", { class: "field" }, h("label", { for: "challenge-side" }, "Side"), side),
      h("div", { class: "field" }, h("label", { for: "challenge-ruleset" }, "Rules"), ruleset),
      h("div", { class: "field" }, h("label", { for: "challenge-seconds" }, "Seconds"), seconds),
      h("div", { class: "field check" }, live, h("label", { for: "challenge-live" }, "Watch it live")),
      h("button", { type: "submit", class: "btn" }, "Challenge"),
      msg);
    body.append(form);
    try {
      const page = await api.ladder(0, 200);
      for (const e of page.ladder || []) {
        if (e.model.id === model.id) continue;
        select.append(h("option", { value: e.model.id }, `${e.model.name} (${fmt.rating(e.rating)})`));
      }
    } catch (e) {
      msg.textContent = `Could not load opponents: ${e.message}`;
    }
  };
  renderForm();
  return section;
}

