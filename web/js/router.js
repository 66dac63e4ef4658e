// Path routing for the single-page app (the server answers every non-/api path without a dot with
// index.html). Each page module exports render(main, params, query) which may return a cleanup
// function (timers, sockets, players).

let routes = [];
let main = null;
let cleanup = null;
let seq = 0;

export function startRouter(table, mainEl) {
  routes = table;
  main = mainEl;
  document.addEventListener("click", (e) => {
    if (e.defaultPrevented || e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey || e.altKey) return;
    const a = e.target.closest && e.target.closest("a[href]");
    if (!a || a.target || a.hasAttribute("download")) return;
    const url = new URL(a.href, location.href);
    if (url.origin !== location.origin || url.pathname.startsWith("/api/") || url.pathname === "/metrics") return;
    e.preventDefault();
    navigate(url.pathname + url.search + url.hash);
  });
  window.addEventListener("popstate", () => show());
  show();
}

export function navigate(path, { replace = false } = {}) {
  if (replace) history.replaceState(null, "", path); else history.pushState(null, "", path);
  show();
}

async function show() {
  const my = ++seq;
  if (typeof cleanup === "function") { try { cleanup(); } catch (e) { console.error(e); } }
  cleanup = null;
  const path = location.pathname.replace(/\/+$/, "") || "/";
  const query = new URLSearchParams(location.search);
  for (const [pattern, page, name] of routes) {
    const m = pattern.exec(path);
    if (!m) continue;
    document.body.dataset.page = name;
    for (const a of document.querySelectorAll("header.site nav a")) {
      if (a.dataset.section === name.split("-")[0]) a.setAttribute("aria-current", "page"); else a.removeAttribute("aria-current");
    }
    try {
      const c = await page.render(main, m.groups || {}, query);
      if (my !== seq) { if (typeof c === "function") c(); return; }   // navigated away meanwhile
      cleanup = c;
    } catch (e) {
      console.error(e);
      main.textContent = `Something went wrong: ${e.message}`;
    }
    if (my === seq && !location.hash) window.scrollTo(0, 0);
    return;
  }
  document.body.dataset.page = "missing";
  main.innerHTML = "";
  const h1 = document.createElement("h1");
  h1.textContent = "Nothing here";
  const p = document.createElement("p");
  p.innerHTML = 'No page at this address. <a href="/">Back to the ladder</a>.';
  main.append(h1, p);
}
