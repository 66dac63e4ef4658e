// /owner?name=NAME: an account's models (GET /api/models?owner=NAME), "My models" when it is the
// signed-in account. A query, not a path segment, since account names may hold dots and the server
// answers paths with a dot as files.

import { h, clear, fmt } from "../util.js";
import { account, request } from "../api.js";
import { thumbnail } from "../draw.js";

const PAGE = 100;

export async function render(main, params, query) {
  const name = (query.get("name") || account.name || "").trim();
  const offset = Math.max(0, Number(query.get("offset")) || 0);
  const mine = name && name === account.name;
  document.title = `${mine ? "My models" : name} · SodaSumo`;
  if (!name) {
    clear(main).append(h("h1", {}, "My models"), h("p", { class: "muted" }, h("a", { href: "/upload" }, "Register"), " to have models of your own."));
    return;
  }
  let page;
  try {
    page = await request(`/api/models?owner=${encodeURIComponent(name)}&offset=${offset}&limit=${PAGE}`);
  } catch (e) {
    clear(main).append(h("h1", {}, name), h("p", { class: "form-error" }, e.status === 404 ? `No account called ${name}.` : e.message));
    return;
  }
  const models = page.models || [];
  const total = page.total ?? models.length;
  const list = h("ul", { class: "owner-models" }, models.map((m) => h("li", { class: "card owner-model", dataset: { model: m.id } },
    h("a", { href: `/models/${m.id}`, class: "thumb-link", tabindex: -1, "aria-hidden": "true" }, thumbnail(m.id, m.name)),
    h("div", {},
      h("a", { href: `/models/${m.id}`, class: "model-name" }, m.name),
      m.retired ? h("span", { class: "badge" }, "retired") : null,
      h("p", { class: "muted small" }, `rating ${fmt.rating(m.rating)} ${fmt.dev(m.uncertainty ?? m.deviation)}${m.rank ? ` · rank ${m.rank}` : ""} · `,
        `${m.wins ?? 0}/${m.draws ?? 0}/${m.losses ?? 0} · ${m.masses} masses`),
      mine ? h("a", { href: `/build?remix=${m.id}`, class: "small" }, "Remix in the editor") : null))));
  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, mine ? "My models" : `Models by ${name}`),
      h("p", { class: "muted" }, `${fmt.int(total)} ${total === 1 ? "model" : "models"}`)),
    models.length ? list : h("p", { class: "muted" }, mine ? ["None yet. ", h("a", { href: "/build" }, "Build one"), " or ", h("a", { href: "/upload" }, "upload one"), "."] : "No models."),
    total > offset + PAGE || offset > 0 ? h("nav", { class: "pager" },
      offset > 0 ? h("a", { class: "btn secondary", href: `/owner?name=${encodeURIComponent(name)}&offset=${Math.max(0, offset - PAGE)}` }, "← Previous") : h("span"),
      total > offset + PAGE ? h("a", { class: "btn secondary", href: `/owner?name=${encodeURIComponent(name)}&offset=${offset + PAGE}` }, "Next →") : h("span")) : null);
}
