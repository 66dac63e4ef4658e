// The leaderboard: GET /api/ladder pages with thumbnails, the ladder's progress (pairings played and
// still wanted, busy or idle) and the head-to-head heat map of the top N (GET /api/ladder/matrix).
// Polls every few seconds: the progress line every time, the table and the matrix only when the
// ladder's generation changes.

import { h, clear, fmt, poller } from "../util.js";
import { api } from "../api.js";
import { navigate } from "../router.js";
import { thumbnail } from "../draw.js";
import { matrixChart } from "../charts.js";

const PAGE = 50;
const REFRESH_MS = 4000;
const TOPS = [8, 16, 32];

export async function render(main, params, query) {
  const offset = Math.max(0, Number(query.get("offset")) || 0);
  const q = (query.get("q") || "").trim();
  document.title = "Ladder · SodaSumo";
  const search = h("input", { id: "ladder-q", name: "q", type: "search", value: q, placeholder: "model or owner", autocomplete: "off" });
  const searchForm = h("form", { class: "inline-form ladder-search", role: "search", onsubmit: (e) => {
    e.preventDefault();
    const v = search.value.trim();
    navigate(v ? `/?q=${encodeURIComponent(v)}` : "/");
  } }, h("label", { for: "ladder-q" }, "Search"), search, h("button", { type: "submit", class: "btn small secondary" }, "Find"),
    q ? h("a", { href: "/", class: "small" }, "show all") : null);
  const status = h("p", { class: "muted small", role: "status", "aria-live": "polite" });
  const tbody = h("tbody");
  const pager = h("nav", { class: "pager", "aria-label": "Ladder pages" });
  const table = h("table", { class: "ladder" },
    h("caption", { class: "sr-only" }, "Models by rating"),
    h("thead", {}, h("tr", {},
      h("th", { scope: "col", class: "num" }, "#"),
      h("th", { scope: "col" }, "Model"),
      h("th", { scope: "col", class: "num" }, "Rating"),
      h("th", { scope: "col", class: "num hide-narrow" }, h("abbr", { title: "matches played on the ladder, each of two bouts" }, "Facts")),
      h("th", { scope: "col", class: "num" }, h("abbr", { title: "wins / draws / losses" }, "W/D/L")))),
    tbody);
  const progress = h("div", { class: "ladder-progress", hidden: true });
  let top = TOPS.includes(Number(query.get("top"))) ? Number(query.get("top")) : 16;
  const matrixBox = h("div", { class: "h2h-box" });
  const topSelect = h("select", { id: "h2h-top", name: "top", onchange: () => { top = Number(topSelect.value); drawMatrix(true); } },
    TOPS.map((n) => h("option", { value: n, selected: n === top }, `top ${n}`)));
  const matrixSection = h("section", { class: "card h2h-card", "aria-labelledby": "h2h-title", hidden: true },
    h("div", { class: "card-head" }, h("h2", { id: "h2h-title" }, "Head to head"),
      h("div", { class: "inline-field" }, h("label", { for: "h2h-top" }, "Show"), topSelect)),
    matrixBox,
    h("p", { class: "legend" }, h("span", { class: "key cell-win" }), "win ", h("span", { class: "key cell-draw" }), "draw ",
      h("span", { class: "key cell-loss" }), "loss ", h("span", { class: "key cell-none" }), "not played ",
      h("span", { class: "key cell-upset" }), "upset"));
  clear(main).append(
    welcome(),
    h("div", { class: "page-head" }, h("h1", {}, "Ladder"), status),
    progress,
    searchForm,
    h("div", { class: "table-wrap" }, table),
    pager,
    matrixSection);

  // The matrix: fetched when the generation or N changes, redrawn when the box's width changes a lot.
  let matrix = null, matrixWidth = 0;
  const paint = () => {
    matrixWidth = matrixBox.clientWidth;
    clear(matrixBox).append(matrixChart(matrix, matrixWidth));
  };
  const drawMatrix = async (fetchIt) => {
    try {
      if (fetchIt || !matrix) matrix = await api.matrix(top);
    } catch (e) {
      // A server without the matrix (404) shows the ladder alone.
      if (e.status !== 404) { matrixSection.hidden = false; clear(matrixBox).append(h("p", { class: "form-error" }, `Could not load the head to head: ${e.message}`)); }
      return;
    }
    matrixSection.hidden = (matrix.models || []).length < 2;
    if (!matrixSection.hidden) paint();
  };
  const ro = new ResizeObserver(() => { if (matrix && Math.abs(matrixBox.clientWidth - matrixWidth) > 40) paint(); });
  ro.observe(matrixBox);

  let generation = null;
  const load = async () => {
    let page = null;
    const pre = window.sodaLadderPrefetch;
    if (pre && pre.offset === offset && !q) { window.sodaLadderPrefetch = null; page = await pre.page; }
    if (!page) page = await api.ladder(offset, PAGE, q);
    showProgress(progress, page.progress);
    if (page.generation === generation) return;
    generation = page.generation;
    drawMatrix(true);
    fill(tbody, page.ladder || []);
    if (!performance.getEntriesByName("ladder-rows").length) performance.mark("ladder-rows");
    pages(pager, offset, page.total ?? 0, q);
    status.textContent = page.total ? `${fmt.int(page.total)} ${page.total === 1 ? "model" : "models"}${q ? ` matching “${q}”` : ""} · updated ${new Date().toLocaleTimeString("en-GB")}` : "";
    if (!(page.ladder || []).length) {
      tbody.append(h("tr", {}, h("td", { colspan: 5, class: "empty" },
        q ? `No model or owner matches “${q}”.` : offset ? "No models on this page." : ["No models on the ladder yet. ", h("a", { href: "/upload" }, "Upload one"), "."])));
    }
  };
  try { await load(); } catch (e) { status.textContent = `Could not load the ladder: ${e.message}`; }
  const stop = poller(load, REFRESH_MS);
  return () => { ro.disconnect(); stop(); };
}

/** "120 of 351 pairings played · 231 wanted · busy", with a bar, from the page's `progress`. */
function showProgress(box, p) {
  if (!p || typeof p.pairings_possible !== "number") { box.hidden = true; return; }
  box.hidden = false;
  const possible = p.pairings_possible, played = Math.min(p.pairings_played ?? 0, possible);
  const all = possible > 0 && played >= possible;
  const parts = [possible === 0 ? `no pairings yet (${fmt.int(p.active_models ?? 0)} active)`
    : all ? `all ${fmt.int(possible)} pairings played` : `${fmt.int(played)} of ${fmt.int(possible)} pairings played`];
  if (possible > 0) parts.push(p.pairings_wanted > 0 ? `${fmt.int(p.pairings_wanted)} wanted` : "none wanted");
  if (p.pairings_failed > 0) parts.push(`${fmt.int(p.pairings_failed)} failed`);
  const state = p.state === "busy" ? "busy" : "idle";
  const text = parts.join(" · ");
  const label = `${text}, ${state}`;
  // Rewritten only when it changed, so the status region does not announce every poll.
  if (box.dataset.label === label) return;
  box.dataset.label = label;
  clear(box).append(
    h("span", { class: `state ${state}`, title: state === "busy" ? "the matchmaker is playing pairings" : "nothing to play: the ladder is quiet" }, state),
    h("progress", { max: Math.max(1, possible), value: played, "aria-label": "pairings played" }),
    h("span", { class: "progress-text", role: "status" }, text),
    p.ruleset ? h("span", { class: "muted small" }, `${p.ruleset}, ${p.seconds} s`) : null);
}

function fill(tbody, entries) {
  clear(tbody);
  for (const e of entries) {
    const m = e.model || {};
    tbody.append(h("tr", { dataset: { model: m.id } },
      h("td", { class: "num rank" }, e.rank ?? ""),
      h("td", { class: "model-cell" }, h("div", { class: "mc" },
        h("a", { href: `/models/${m.id}`, tabindex: -1, "aria-hidden": "true", class: "thumb-link" }, thumbnail(m.id, m.name)),
        h("div", { class: "mc-text" },
          h("a", { href: `/models/${m.id}`, class: "model-name" }, m.name || `#${m.id}`),
          e.provisional ? h("span", { class: "badge", title: "too few facts yet for the rating to settle" }, "provisional") : null,
          e.stale_facts > 0 ? h("span", { class: "badge stale", title: `${e.stale_facts} of its facts are from an older engine version and wait to be replayed` }, "stale") : null,
          m.owner && m.owner.name ? h("span", { class: "owner" }, m.owner.name) : null))),
      h("td", { class: "num rating" }, fmt.rating(e.rating), h("span", { class: "dev", title: "one standard deviation of the rating" }, " ", fmt.dev(e.uncertainty ?? e.deviation))),
      h("td", { class: "num hide-narrow" }, fmt.int(e.facts ?? e.matches)),
      h("td", { class: "num wdl" }, `${e.wins ?? 0}/${e.draws ?? 0}/${e.losses ?? 0}`)));
  }
}

function pages(nav, offset, total, q) {
  clear(nav);
  if (total <= PAGE) return;
  const prev = Math.max(0, offset - PAGE), next = offset + PAGE;
  const at = (o) => `/?${q ? `q=${encodeURIComponent(q)}&` : ""}offset=${o}`;
  nav.append(
    offset > 0 ? h("a", { href: at(prev), class: "btn secondary", rel: "prev" }, "← Previous") : h("span"),
    h("span", { class: "muted" }, `${offset + 1}–${Math.min(total, offset + PAGE)} of ${fmt.int(total)}`),
    next < total ? h("a", { href: at(next), class: "btn secondary", rel: "next" }, "Next →") : h("span"));
}

/** A few lines for a first visit: what the site is and where to start. */
function welcome() {
  return h("section", { class: "card welcome", "aria-label": "Welcome" },
    h("p", {}, h("strong", {}, "Sumo for SodaConstructor creatures. "),
      "Two mass-and-spring creatures push each other across the floor; whoever moves the meeting point wins. ",
      "Every model meets every other, on both sides, and the ladder ranks them."),
    h("p", { class: "welcome-links" },
      h("a", { href: "/build", class: "btn small" }, "Build a creature"),
      h("a", { href: "/upload", class: "btn small secondary" }, "Upload a file"),
      h("a", { href: "/tv", class: "btn small secondary" }, "Watch TV"),
      h("a", { href: "/about" }, "How scoring and ratings work")));
}
