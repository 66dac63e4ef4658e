// A model: its drawing, parameters, rating history with its ± uncertainty band, its ladder facts
// (GET /api/models/{id}/facts: every match with both legs, points, outcome, the fit's expected
// score and the surprise), best wins and worst losses, recent bouts, XML download and a challenge.

import { h, clear, fmt, describeResult, outcomeFor, poller } from "../util.js";
import { historyChart } from "../charts.js";
import { api, account, ApiError } from "../api.js";
import { loadModel, drawModel, fitCanvas } from "../draw.js";
import { accountBox } from "../account.js";
import { navigate } from "../router.js";

export async function render(main, params) {
  const id = Number(params.id);
  let model, facts;
  try {
    [model, facts] = await Promise.all([api.model(id), loadFacts(id)]);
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
  const boutPager = h("nav", { class: "pager bout-pager", "aria-label": "Bout pages" });
  // Bouts a page at a time, newest first: one more than a page tells whether there is an older one.
  let boutOffset = 0;
  const loadBouts = async () => {
    const page = await api.bouts({ model: id, offset: boutOffset, limit: BOUTS_PAGE + 1 });
    const all = page.bouts || [];
    const shown = all.slice(0, BOUTS_PAGE);
    renderBouts(bouts, shown, id);
    clear(boutPager);
    const more = all.length > BOUTS_PAGE;
    if (boutOffset === 0 && !more) return;
    boutPager.append(
      boutOffset > 0 ? h("button", { type: "button", class: "btn secondary small", rel: "prev", onclick: () => { boutOffset = Math.max(0, boutOffset - BOUTS_PAGE); loadBouts(); } }, "← Newer") : h("span"),
      h("span", { class: "muted small bout-range" }, `${shown.length ? boutOffset + 1 : 0}–${boutOffset + shown.length}`),
      more ? h("button", { type: "button", class: "btn secondary small", rel: "next", onclick: () => { boutOffset += BOUTS_PAGE; loadBouts(); } }, "Older →") : h("span"));
  };

  const factsBox = h("div");
  const bestBox = h("div", { class: "best-worst" });
  // Node.append would print a left-out section (null) as "null".
  clear(main).append(...[
    h("div", { class: "page-head" },
      h("h1", {}, model.name, model.retired ? h("span", { class: "badge" }, "retired") : null),
      h("p", { class: "muted" }, `#${model.id} by `,
        model.owner?.name ? h("a", { href: `/owner?name=${encodeURIComponent(model.owner.name)}`, class: "owner-link" }, model.owner.name) : "?",
        ` · uploaded ${fmt.date(model.created)}`)),
    h("div", { class: "model-grid" },
      h("section", { class: "card drawing", "aria-label": "Drawing" },
        h("div", { class: "canvas-box" }, canvas),
        h("p", { class: "legend" },
          h("span", { class: "key mass" }), "masses ", h("span", { class: "key spring" }), "springs ",
          h("span", { class: "key muscle" }), "muscles"),
        comment,
        h("p", { class: "model-actions" },
          h("a", { class: "btn secondary", href: `/api/models/${id}/xml`, download: `${safeName(model.name)}.xml` }, "Download XML"),
          h("a", { class: "btn secondary remix-link", href: `/build?remix=${id}` }, "Remix in the editor")),
        familyBox(model)),
      h("section", { class: "card", "aria-labelledby": "stats-title" },
        h("h2", { id: "stats-title" }, "Rating"),
        h("p", { class: "big-rating" }, fmt.rating(facts?.model?.rating ?? model.rating), " ",
          h("span", { class: "dev", title: "one standard deviation of the rating" }, fmt.dev(facts?.model?.uncertainty ?? model.uncertainty ?? model.deviation)),
          model.rank ? h("span", { class: "rank" }, ` · rank ${model.rank}`) : null),
        h("p", {}, `${model.facts ?? model.matches} ${facts ? "facts" : "matches"} · ${model.wins} won, ${model.draws} drawn, ${model.losses} lost`,
          model.placement_remaining ? ` · ${model.placement_remaining} placement matches to play` : ""),
        paramsList)),
    h("section", { class: "card", "aria-labelledby": "chart-title" }, h("h2", { id: "chart-title" }, "Rating history"), chart),
    facts ? h("section", { class: "card", "aria-labelledby": "best-title" }, h("h2", { id: "best-title", class: "sr-only" }, "Best wins and worst losses"), bestBox) : null,
    facts ? h("section", { class: "card", "aria-labelledby": "facts-title" }, h("h2", { id: "facts-title" }, "Ladder facts"),
      h("p", { class: "muted small" }, "One fact per opponent: a match of two bouts, one on each side. ",
        h("abbr", { title: "the rating fit's expected score for this model: win 1, draw 0.5, loss 0" }, "Expected"), " is what the rating fit predicts, ",
        h("abbr", { title: "the actual score (1, 0.5, 0) minus the expected one" }, "surprise"), " how far the result was from it."),
      factsBox) : null,
    h("section", { class: "card", "aria-labelledby": "bouts-title" }, h("h2", { id: "bouts-title" }, "Bouts"), bouts, boutPager),
    challengeSection(model)].filter(Boolean));

  const counts = [["Masses", model.masses], ["Springs", model.springs], ["Muscles", model.muscles]];
  fillParams(paramsList, counts, null);
  renderChart(chart, model, facts);
  renderBouts(bouts, model.recent_bouts || [], id);
  loadBouts().catch(() => {});
  if (facts) { renderFacts(factsBox, facts); renderBestWorst(bestBox, facts); }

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
  let latest = model, latestFacts = facts, chartWidth = chart.clientWidth;
  const ro = new ResizeObserver(() => {
    redraw();
    // The chart is drawn in units of its box's width: redraw it when that changed a lot.
    if (Math.abs(chart.clientWidth - chartWidth) > 60) { chartWidth = chart.clientWidth; renderChart(chart, latest, latestFacts); }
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
    const [fresh, freshFacts] = await Promise.all([api.model(id), facts ? loadFacts(id) : null]);
    latest = fresh;
    await loadBouts();
    if (freshFacts && JSON.stringify(freshFacts) !== JSON.stringify(latestFacts)) {
      latestFacts = freshFacts;
      renderFacts(factsBox, freshFacts);
      renderBestWorst(bestBox, freshFacts);
    }
    renderChart(chart, fresh, latestFacts);
  }, 10000);
  return () => { ro.disconnect(); stop(); };
}

const BOUTS_PAGE = 10;

/** The remix family (GET /api/models/{id} `family`): its parent and its remixes. */
function familyBox(model) {
  const f = model.family;
  if (!f || (!f.parent && !(f.children || []).length)) return null;
  const link = (m) => h("a", { href: `/models/${m.id}` }, m.name || `#${m.id}`);
  return h("div", { class: "family" },
    h("h3", {}, "Family"),
    f.parent ? h("p", { class: "family-parent" }, "A remix of ", link(f.parent), ".") : null,
    (f.children || []).length ? h("p", { class: "family-children" }, `${f.children.length === 1 ? "Remix" : "Remixes"}: `,
      f.children.map((c, i) => [i ? ", " : "", link(c)])) : null);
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

/** GET /api/models/{id}/facts, or null from a server without the ladder's facts (404). */
async function loadFacts(id) {
  try { return await api.facts(id); } catch (e) { if (e.status === 404) return null; throw e; }
}

/**
 * The rating history: after each fact (with its uncertainty band) from /facts, else, from a server
 * without them, after each of the latest matches of `matches_history`.
 */
function renderChart(box, model, facts) {
  clear(box);
  const width = box.clientWidth;
  if (facts) {
    const hist = facts.history || [];
    if (!hist.length) { box.append(h("p", { class: "muted" }, "No ladder facts yet.")); return; }
    const byMatch = new Map((facts.facts || []).map((f) => [f.match, f]));
    const points = hist.map((p) => {
      const f = byMatch.get(p.match);
      const what = f ? `${f.outcome} vs ${f.opponent?.name ?? "?"} (${f.points} points)` : `match ${p.match}`;
      return { rating: p.rating, uncertainty: p.uncertainty, cls: f ? f.outcome : "",
        title: `${what}: rating ${fmt.rating(p.rating)} ${fmt.dev(p.uncertainty)}` };
    });
    box.append(historyChart(points, width, { caption: `${hist.length} ${hist.length === 1 ? "fact" : "facts"}` }));
    return;
  }
  const hist = (model.matches_history || []).slice().reverse();
  if (!hist.length) { box.append(h("p", { class: "muted" }, "No rated matches yet.")); return; }
  const points = hist.map((m) => ({ rating: m.rating_after, uncertainty: m.deviation_after ?? 0, cls: m.result,
    title: `${m.kind} match ${m.id} vs #${m.opponent}: ${m.result}, rating ${fmt.rating(m.rating_after)}` }));
  const complete = typeof model.matches !== "number" || model.matches <= hist.length;
  box.append(historyChart(points, width, { caption: complete ? `${hist.length} matches` : `latest ${hist.length} of ${model.matches} matches` }));
}

const FACTS_SHOWN = 25;

const signed = (x) => (typeof x === "number" ? `${x > 0.005 ? "+" : x < -0.005 ? "−" : "±"}${Math.abs(x).toFixed(2)}` : "–");
const legScore = (f, side) => {
  const leg = (f.legs || []).find((l) => l.side === side);
  if (!leg) return "–";
  const text = leg.score > 0 ? `+${leg.score}` : String(leg.score);
  return leg.bout ? h("a", { href: `/bouts/${leg.bout}`, title: `bout ${leg.bout}, ${side}` }, text) : text;
};

/** Every fact, newest first: the first FACTS_SHOWN and a button for the rest. */
function renderFacts(box, facts, showAll = false) {
  clear(box);
  const list = facts.facts || [];
  if (!list.length) { box.append(h("p", { class: "muted" }, "No ladder facts yet: its matches are still to be played.")); return; }
  const shown = showAll ? list : list.slice(0, FACTS_SHOWN);
  const rows = shown.map((f) => {
    const s = f.surprise;
    const big = typeof s === "number" && Math.abs(s) > 0.5;
    return h("tr", { class: f.stale ? "stale" : null, dataset: { match: f.match } },
      h("td", {}, f.opponent ? h("a", { href: `/models/${f.opponent.id}` }, f.opponent.name) : "?",
        h("span", { class: "muted small nowrap side-note" }, " ", fmt.rating(f.opponent?.rating)),
        f.stale ? h("span", { class: "badge stale", title: `played on engine ${f.engine_version}; it will be replayed` }, "stale") : null),
      h("td", { class: "num legs" }, legScore(f, "left"), " ", legScore(f, "right")),
      h("td", { class: "num hide-narrow" }, fmt.int(f.points)),
      h("td", {}, h("span", { class: `outcome ${f.outcome}` }, f.outcome)),
      h("td", { class: "num hide-narrow" }, typeof f.expected === "number" ? f.expected.toFixed(2) : "–"),
      h("td", { class: `num surprise ${s > 0.005 ? "up" : s < -0.005 ? "down" : ""}${big ? " big" : ""}` }, signed(s)),
      h("td", { class: "hide-narrow nowrap muted small" }, fmt.date(f.finished)));
  });
  box.append(h("div", { class: "table-wrap" }, h("table", { class: "facts-table" },
    h("caption", { class: "sr-only" }, `${list.length} ladder facts, newest first`),
    h("thead", {}, h("tr", {},
      h("th", { scope: "col" }, "Opponent"),
      h("th", { scope: "col", class: "num" }, h("abbr", { title: "its score in each bout: the one it played on the left, then the one on the right" }, "Legs")),
      h("th", { scope: "col", class: "num hide-narrow" }, h("abbr", { title: "match points" }, "Pts")),
      h("th", { scope: "col" }, "Result"),
      h("th", { scope: "col", class: "num hide-narrow" }, "Expected"),
      h("th", { scope: "col", class: "num" }, "Surprise"),
      h("th", { scope: "col", class: "hide-narrow" }, "Played"))),
    h("tbody", {}, rows))));
  if (shown.length < list.length) {
    box.append(h("button", { type: "button", class: "btn secondary small show-all", onclick: () => renderFacts(box, facts, true) },
      `Show all ${list.length} facts`));
  }
}

function renderBestWorst(box, facts) {
  clear(box);
  const item = (f, verb) => h("li", {},
    h("span", { class: "muted" }, `${verb} `), f.opponent ? h("a", { href: `/models/${f.opponent.id}` }, f.opponent.name) : "?",
    ` (${fmt.rating(f.opponent?.rating)})`,
    h("span", { class: "muted small" }, ` · ${f.points} points${typeof f.expected === "number" ? ` · expected ${f.expected.toFixed(2)}` : ""}`));
  const column = (title, cls, list, verb, none) => h("div", { class: `bw ${cls}` }, h("h3", {}, title),
    list.length ? h("ol", {}, list.map((f) => item(f, verb))) : h("p", { class: "muted" }, none));
  box.append(
    column("Best wins", "best", facts.best_wins || [], "beat", "No wins yet."),
    column("Worst losses", "worst", facts.worst_losses || [], "lost to", "No losses yet."));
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

