// The leaderboard: GET /api/ladder pages, thumbnails, refreshed every few seconds when the ladder's
// generation changes.

import { h, clear, fmt, poller } from "../util.js";
import { api } from "../api.js";
import { thumbnail } from "../draw.js";

const PAGE = 50;
const REFRESH_MS = 4000;

export async function render(main, params, query) {
  const offset = Math.max(0, Number(query.get("offset")) || 0);
  document.title = "Ladder · SodaSumo";
  const status = h("p", { class: "muted small", role: "status", "aria-live": "polite" });
  const tbody = h("tbody");
  const pager = h("nav", { class: "pager", "aria-label": "Ladder pages" });
  const table = h("table", { class: "ladder" },
    h("caption", { class: "sr-only" }, "Models by rating"),
    h("thead", {}, h("tr", {},
      h("th", { scope: "col", class: "num" }, "#"),
      h("th", { scope: "col" }, "Model"),
      h("th", { scope: "col", class: "num" }, "Rating"),
      h("th", { scope: "col", class: "num hide-narrow" }, "Matches"),
      h("th", { scope: "col", class: "num" }, h("abbr", { title: "wins / draws / losses" }, "W/D/L")))),
    tbody);
  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, "Ladder"), status),
    h("div", { class: "table-wrap" }, table),
    pager);

  let generation = null;
  const load = async () => {
    let page = null;
    const pre = window.sodaLadderPrefetch;
    if (pre && pre.offset === offset) { window.sodaLadderPrefetch = null; page = await pre.page; }
    if (!page) page = await api.ladder(offset, PAGE);
    if (page.generation === generation) return;
    generation = page.generation;
    fill(tbody, page.ladder || []);
    if (!performance.getEntriesByName("ladder-rows").length) performance.mark("ladder-rows");
    pages(pager, offset, page.total ?? 0);
    status.textContent = page.total ? `${fmt.int(page.total)} models · updated ${new Date().toLocaleTimeString("en-GB")}` : "";
    if (!(page.ladder || []).length) {
      tbody.append(h("tr", {}, h("td", { colspan: 5, class: "empty" },
        offset ? "No models on this page." : ["No models on the ladder yet. ", h("a", { href: "/upload" }, "Upload one"), "."])));
    }
  };
  try { await load(); } catch (e) { status.textContent = `Could not load the ladder: ${e.message}`; }
  return poller(load, REFRESH_MS);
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
          e.provisional ? h("span", { class: "badge", title: "placement matches still to play" }, "provisional") : null,
          m.owner && m.owner.name ? h("span", { class: "owner" }, m.owner.name) : null))),
      h("td", { class: "num rating" }, fmt.rating(e.rating), h("span", { class: "dev" }, " ", fmt.dev(e.deviation))),
      h("td", { class: "num hide-narrow" }, fmt.int(e.matches)),
      h("td", { class: "num wdl" }, `${e.wins ?? 0}/${e.draws ?? 0}/${e.losses ?? 0}`)));
  }
}

function pages(nav, offset, total) {
  clear(nav);
  if (total <= PAGE) return;
  const prev = Math.max(0, offset - PAGE), next = offset + PAGE;
  nav.append(
    offset > 0 ? h("a", { href: `/?offset=${prev}`, class: "btn secondary", rel: "prev" }, "← Previous") : h("span"),
    h("span", { class: "muted" }, `${offset + 1}–${Math.min(total, offset + PAGE)} of ${fmt.int(total)}`),
    next < total ? h("a", { href: `/?offset=${next}`, class: "btn secondary", rel: "next" }, "Next →") : h("span"));
}
