// Leagues: the list (GET /api/leagues) and a league's page (GET /api/leagues/{id}) with standings,
// fixtures and results, the next round's countdown and links to watch. The league API is new, so
// the readers below accept the documented shapes and a few near variants, and skip what is missing.

import { h, clear, fmt, poller } from "../util.js";
import { api, account, request, ApiError } from "../api.js";
import { navigate } from "../router.js";

const pick = (o, ...keys) => { for (const k of keys) if (o && o[k] !== undefined && o[k] !== null) return o[k]; return undefined; };
const asArray = (x, ...keys) => (Array.isArray(x) ? x : (keys.map((k) => x && x[k]).find(Array.isArray) || []));
const sideOf = (x) => {
  if (x === undefined || x === null) return null;
  if (typeof x === "number") return { id: x, name: `#${x}` };
  const m = x.model && typeof x.model === "object" ? x.model : x;
  const id = pick(m, "id", "model_id", "model");
  return { id: typeof id === "object" ? id.id : id, name: pick(m, "name", "model_name") ?? (id ? `#${id}` : "?") };
};
const plural = (n, word) => `${n} ${n === 1 ? word : `${word}s`}`;
// Dates with the reader's time zone spelled out, since a league's rounds are at fixed instants.
const ZONE = (() => { try { return Intl.DateTimeFormat().resolvedOptions().timeZone || "local time"; } catch { return "local time"; } })();
const zoned = (iso) => `${fmt.date(iso)} (${ZONE})`;
/** 3600 -> "1 hour", 90 -> "1 min 30 s", 86400 -> "1 day". */
export function spacing(seconds) {
  const parts = [];
  let s = Math.round(seconds);
  for (const [n, one, many] of [[86400, "day", "days"], [3600, "hour", "hours"], [60, "min", "min"], [1, "s", "s"]]) {
    const k = Math.floor(s / n);
    if (k) { parts.push(`${k} ${k === 1 ? one : many}`); s -= k * n; }
  }
  return parts.join(" ") || "0 s";
}
const modelLink = (s) => (s && s.id ? h("a", { href: `/models/${s.id}` }, s.name) : (s ? s.name : "–"));

function unavailable(main, e) {
  const missing = e instanceof ApiError && (e.status === 404 || e.status === 405 || e.status === 501);
  clear(main).append(h("h1", {}, "Leagues"),
    h("p", { class: missing ? "muted" : "form-error" }, missing ? "This server does not run leagues yet." : `Could not load leagues: ${e.message}`));
}

export async function renderList(main) {
  document.title = "Leagues · SodaSumo";
  let data;
  try { data = await api.leagues(); } catch (e) { unavailable(main, e); return; }
  const leagues = asArray(data, "leagues", "items");
  const list = h("ul", { class: "league-list" });
  for (const l of leagues) {
    const entries = pick(l, "entry_count", "entries_count", "size") ?? (Array.isArray(l.entries) ? l.entries.length : undefined);
    const next = nextEvent(l);
    list.append(h("li", { class: "card league-card" },
      h("h2", {}, h("a", { href: `/leagues/${l.id}` }, l.name || `League #${l.id}`)),
      h("p", { class: "muted" }, [l.status, l.ruleset, entries !== undefined ? plural(entries, "model") : null,
        next ? `${next.label.toLowerCase()} ${zoned(next.at)}` : null].filter(Boolean).join(" · "))));
  }
  clear(main).append(h("div", { class: "page-head" }, h("h1", {}, "Leagues")),
    createForm((l) => navigate(`/leagues/${l.id}`)),
    leagues.length ? list : h("p", { class: "muted" }, "No leagues yet."));
}

/** {label, at} of the league's next event: the next round (running) or the start (open). */
function nextEvent(l) {
  const s = l.schedule && !Array.isArray(l.schedule) ? l.schedule : {};
  let t = pick(l, "next_round_due", "next_round_at") ?? pick(s, "next_round_due", "next_round_at", "next_at");
  if (t && typeof t === "object") t = pick(t, "due", "at", "starts_at");
  if (t) return { label: l.status === "open" || !l.current_round ? "Starts" : "Next round", at: t };
  if (l.status === "open" && l.start_at) return { label: "Starts", at: l.start_at };
  return null;
}

export async function renderLeague(main, params) {
  const id = Number(params.id);
  let league;
  try { league = await api.league(id); } catch (e) {
    if (e instanceof ApiError && e.status === 404 && e.code !== "not_found") { unavailable(main, e); return; }
    clear(main).append(h("h1", {}, "League not found"), h("p", { class: "form-error" }, e.message));
    return;
  }
  document.title = `${league.name || `League ${id}`} · SodaSumo`;
  const head = h("div", { class: "page-head" });
  const countdown = h("p", { class: "countdown", role: "timer", "aria-live": "off" });
  const standings = h("div", { class: "table-wrap" });
  const fixtures = h("div", { class: "fixtures" });
  const entryBox = h("div");
  let entryKey = null;
  clear(main).append(head, countdown, entryBox,
    h("section", { class: "card", "aria-labelledby": "standings-title" }, h("h2", { id: "standings-title" }, "Standings"), standings),
    h("section", { class: "card", "aria-labelledby": "fixtures-title" }, h("h2", { id: "fixtures-title" }, "Fixtures and results"), fixtures));
  const draw = (l) => {
    league = l;
    clear(head).append(...[h("h1", {}, l.name || `League #${id}`),
      h("p", { class: "muted league-meta" }, [l.status, l.ruleset, l.seconds ? `${l.seconds} s bouts` : null,
        l.rounds ? `round ${l.current_round || 0} of ${l.rounds}` : null,
        l.season && l.season > 1 ? `season ${l.season}` : null,
        l.owner?.name ? `by ${l.owner.name}` : null].filter(Boolean).join(" · ")),
      h("p", { class: "muted small league-shape" }, [
        typeof l.entry_count === "number" || typeof l.max_entries === "number"
          ? `${l.entry_count ?? asArray(l.entries).length} entered, at most ${l.max_entries ?? "–"}` : null,
        l.recurrence ? (l.recurrence === "none" ? "one season, does not repeat" : `repeats ${l.recurrence}`) : null,
        typeof l.round_interval === "number" ? `a round every ${spacing(l.round_interval)}` : null,
        l.start_at ? `starts ${zoned(l.start_at)}` : null].filter(Boolean).join(" · ")),
      winnerBanner(l)].filter(Boolean));
    renderStandings(standings, l);
    renderFixtures(fixtures, l);
    const key = `${l.status}:${l.entry_count}:${account.token ? 1 : 0}`;
    if (key !== entryKey) { entryKey = key; renderEntry(entryBox, l, () => api.league(id).then(draw)); }
    tick();
  };
  function tick() {
    const next = nextEvent(league);
    const t = next ? new Date(next.at).getTime() : NaN;
    if (!isFinite(t)) {
      countdown.textContent = league.status === "done" ? "Finished." : league.status === "cancelled"
        ? `Cancelled${league.reason ? `: ${league.reason}` : "."}` : "";
      return;
    }
    const left = (t - Date.now()) / 1000;
    countdown.textContent = left > 0 ? `${next.label} in ${fmt.duration(left)}` : `${next.label === "Starts" ? "Starting" : "Next round starting"}…`;
  }
  draw(league);
  const clock = setInterval(tick, 1000);
  const stop = poller(async () => draw(await api.league(id)), 5000);
  return () => { clearInterval(clock); stop(); };
}

/** For an open league and a signed-in owner: a form to enter one of their models. */
function renderEntry(box, l, refresh) {
  clear(box);
  if (l.status !== "open") return;
  if (!account.token || !account.name) {
    box.append(h("p", { class: "muted" }, "Entries are open until the start. ", h("a", { href: "/upload" }, "Register"), " to enter a model."));
    return;
  }
  const entered = new Set(asArray(l.entries).map((e) => sideOf(e)?.id));
  const select = h("select", { id: "entry-model", name: "model_id", required: true });
  const msg = h("p", { class: "form-error", role: "alert" });
  const form = h("form", { class: "card inline-form", "aria-label": "Enter a model", onsubmit: async (e) => {
    e.preventDefault();
    msg.textContent = "";
    try {
      await request(`/api/leagues/${l.id}/entries`, { json: { model_id: Number(select.value) }, auth: true });
      refresh();
    } catch (err) { msg.textContent = err.message; }
  } }, h("label", { for: "entry-model" }, "Enter your model"), select, h("button", { type: "submit", class: "btn" }, "Enter"), msg);
  box.append(form);
  request(`/api/models?owner=${encodeURIComponent(account.name)}&limit=200`).then((page) => {
    const mine = (page.models || []).filter((m) => !m.retired && !entered.has(m.id));
    if (!mine.length) { clear(box).append(h("p", { class: "muted" }, "Entries are open until the start; you have no model to enter. ", h("a", { href: "/upload" }, "Upload one"), ".")); return; }
    for (const m of mine) select.append(h("option", { value: m.id }, m.name));
  }).catch(() => {});
}

/** A form to create a league (needs an account). */
function createForm(onCreated) {
  const details = h("details", { class: "card create-league" }, h("summary", {}, "Create a league"));
  if (!account.token) { details.append(h("p", { class: "muted" }, h("a", { href: "/upload" }, "Register"), " to create a league.")); return details; }
  const inStr = (d) => { const z = (n) => String(n).padStart(2, "0"); return `${d.getFullYear()}-${z(d.getMonth() + 1)}-${z(d.getDate())}T${z(d.getHours())}:${z(d.getMinutes())}`; };
  const name = h("input", { id: "league-name", required: true, maxlength: 64 });
  const start = h("input", { id: "league-start", type: "datetime-local", required: true, value: inStr(new Date(Date.now() + 3600e3)) });
  const seconds = h("input", { id: "league-seconds", type: "number", min: 1, max: 300, value: 60 });
  // Round spacing in a number and a unit (sent as seconds).
  const interval = h("input", { id: "league-interval", type: "number", min: 0, step: "any", value: 1, inputmode: "decimal" });
  const unit = h("select", { id: "league-interval-unit", "aria-label": "Unit of the round spacing" },
    [[60, "minutes"], [3600, "hours", true], [86400, "days"]].map(([v, t, sel]) => h("option", { value: v, selected: !!sel }, t)));
  const size = h("input", { id: "league-size", type: "number", min: 2, max: 64, value: 16 });
  const ruleset = h("select", { id: "league-ruleset" }, h("option", { value: "" }, "server default"), h("option", { value: "arena" }, "arena"), h("option", { value: "classic" }, "classic"));
  const recurrence = h("select", { id: "league-recurrence" }, ["none", "daily", "weekly"].map((r) => h("option", { value: r }, r)));
  const msg = h("p", { class: "form-error", role: "alert" });
  const field = (id, label, input) => h("div", { class: "field" }, h("label", { for: id }, label), input);
  details.append(h("form", { class: "league-form", onsubmit: async (e) => {
    e.preventDefault();
    msg.textContent = "";
    const body = { name: name.value.trim(), start_at: new Date(start.value).toISOString(), seconds: Number(seconds.value),
      round_interval: Math.round(Number(interval.value) * Number(unit.value)), max_entries: Number(size.value), recurrence: recurrence.value };
    if (ruleset.value) body.ruleset = ruleset.value;
    try {
      const l = await request("/api/leagues", { json: body, auth: true });
      onCreated(l);
    } catch (err) { msg.textContent = `${err.message}${err.where ? ` (${err.where})` : ""}`; }
  } },
    field("league-name", "Name", name), field("league-start", `Starts (${ZONE})`, start),
    field("league-seconds", "Bout seconds", seconds), h("div", { class: "field" }, h("label", { for: "league-interval" }, "Time between rounds"), h("div", { class: "inline-pair" }, interval, unit)),
    field("league-size", "Most entries", size), field("league-ruleset", "Rules", ruleset),
    field("league-recurrence", "Repeats", recurrence),
    h("button", { type: "submit", class: "btn" }, "Create"), msg));
  return details;
}

function renderStandings(box, l) {
  clear(box);
  let rows = asArray(l.standings, "rows", "table");
  if (!rows.length) rows = asArray(l.entries, "items").map((e, i) => ({ ...e, rank: e.rank ?? i + 1 }));
  if (!rows.length) { box.append(h("p", { class: "muted" }, "No entries yet.")); return; }
  const num = (r, ...k) => { const v = pick(r, ...k); return v === undefined ? "–" : (typeof v === "number" ? fmt.int(Math.round(v * 100) / 100) : v); };
  box.append(h("table", { class: "standings" },
    h("thead", {}, h("tr", {},
      h("th", { scope: "col", class: "num" }, "#"), h("th", { scope: "col" }, "Model"),
      h("th", { scope: "col", class: "num" }, h("abbr", { title: "played" }, "P")),
      h("th", { scope: "col", class: "num" }, "W"), h("th", { scope: "col", class: "num" }, "D"), h("th", { scope: "col", class: "num" }, "L"),
      h("th", { scope: "col", class: "num hide-narrow" }, h("abbr", { title: "score difference" }, "+/−")),
      h("th", { scope: "col", class: "num" }, h("abbr", { title: "points" }, "Pts")))),
    h("tbody", {}, rows.map((r, i) => h("tr", { class: l.status === "done" && i === 0 ? "winner" : null },
      h("td", { class: "num" }, pick(r, "rank", "position") ?? i + 1),
      h("td", {}, modelLink(sideOf(r))),
      h("td", { class: "num" }, num(r, "played", "matches", "games")),
      h("td", { class: "num" }, num(r, "wins", "won", "w")),
      h("td", { class: "num" }, num(r, "draws", "drawn", "d")),
      h("td", { class: "num" }, num(r, "losses", "lost", "l")),
      h("td", { class: "num hide-narrow" }, num(r, "score_difference", "difference", "diff", "score_diff", "points_difference")),
      h("td", { class: "num strong" }, num(r, "points", "pts", "score")))))));
}

function renderFixtures(box, l) {
  clear(box);
  // GET /api/leagues/{id}: schedule = [{round, due, status, fixtures: [...]}]; also accept a flat
  // fixtures list with a round on each.
  const rounds = [];
  if (Array.isArray(l.schedule) && l.schedule.length && Array.isArray(l.schedule[0].fixtures)) {
    for (const r of l.schedule) rounds.push({ round: r.round, due: r.due, status: r.status, fixtures: r.fixtures || [] });
  } else {
    const flat = asArray(l.fixtures, "items").concat(asArray(l.schedule, "fixtures"));
    const byRound = new Map();
    for (const f of flat) {
      const r = pick(f, "round", "round_number") ?? "–";
      if (!byRound.has(r)) byRound.set(r, { round: r, due: pick(f, "due", "scheduled_at", "starts_at"), fixtures: [] });
      byRound.get(r).fixtures.push(f);
    }
    rounds.push(...byRound.values());
  }
  if (!rounds.length) {
    box.append(h("p", { class: "muted" }, l.status === "open" ? "Fixtures are drawn when the league starts." : "No fixtures yet."));
    return;
  }
  for (const r of rounds) {
    box.append(h("div", { class: "round", dataset: { status: r.status || "" } },
      h("h3", {}, `Round ${r.round}`,
        r.status ? h("span", { class: `round-status ${r.status}` }, r.status) : null,
        r.due ? h("span", { class: "muted small" }, ` ${zoned(r.due)}`) : null),
      r.fixtures.length ? h("ul", { class: "fixture-list" }, r.fixtures.map(fixtureItem)) : h("p", { class: "muted small" }, "No fixtures (a bye).")));
  }
}

function fixtureItem(f) {
  const left = sideOf(pick(f, "left", "home", "a"));
  const right = sideOf(pick(f, "right", "away", "b"));
  const boutIds = [];
  for (const b of [].concat(pick(f, "bouts", "bout_ids") ?? [], pick(f, "bout", "bout_id") ?? [])) {
    const bid = typeof b === "object" ? b.id : b;
    if (bid) boutIds.push(bid);
  }
  const res = pick(f, "result", "outcome");
  const status = pick(f, "status") ?? (res ? "done" : "scheduled");
  let resText = "";
  if (res && typeof res === "object") {
    const pts = pick(res, "points", "score", "margin");
    const w = pick(res, "winner");
    const wn = w === "left" ? left?.name : w === "right" ? right?.name : w;
    resText = w === "draw" ? `draw${pts !== undefined ? ` (${pts})` : ""}` : `${wn ?? ""}${pts !== undefined ? ` by ${Math.abs(pts)}` : ""}`;
  } else if (res) resText = String(res);
  return h("li", { class: "fixture", dataset: { status } },
    h("span", { class: "side left" }, modelLink(left)), h("span", { class: "vs" }, " vs "), h("span", { class: "side right" }, modelLink(right)),
    h("span", { class: "fixture-result" }, resText ? h("strong", {}, resText) : status),
    boutIds.map((bid, i) => h("a", { class: `btn small ${status === "running" || status === "queued" ? "" : "secondary"}`, href: `/bouts/${bid}`,
      "aria-label": `Watch ${left?.name ?? ""} vs ${right?.name ?? ""}` },
      status === "running" || status === "queued" ? "Watch live" : boutIds.length > 1 ? `Leg ${i + 1}` : "Watch")));
}

/** A finished league names its winner (the top of the standings) above everything else. */
function winnerBanner(l) {
  if (l.status !== "done") return null;
  let rows = asArray(l.standings, "rows", "table");
  if (!rows.length) return null;
  const w = sideOf(rows[0]);
  return w ? h("p", { class: "league-winner" }, "🏆 Winner: ", modelLink(w)) : null;
}
