// The TV: /api/tv full screen in the player, one bout after another, with both sides' ratings
// (GET /api/models/{id}) and what is up next: the oldest queued bouts of GET /api/bouts (there is
// no TV schedule in the API, so this is what the workers will play next, not a promise of the TV).

import { h, clear, fmt, poller } from "../util.js";
import { api } from "../api.js";
import { Player } from "../player.js";
import { watchLive } from "./bout.js";

export async function render(main) {
  document.title = "TV · SodaSumo";
  const player = new Player({ tv: true });
  const status = h("span", { class: "tv-status", role: "status", "aria-live": "polite" });
  const title = h("span", { class: "tv-title" });
  const fsBtn = h("button", { type: "button", class: "btn small secondary", onclick: () => {
    if (document.fullscreenElement) document.exitFullscreen(); else wrap.requestFullscreen?.().catch(() => {});
  } }, "Full screen");
  const bar = h("div", { class: "tv-bar" }, h("a", { href: "/", class: "tv-home" }, "SodaSumo TV"), title, status, fsBtn);
  const next = h("div", { class: "tv-next", "aria-live": "off" });
  const wrap = h("div", { class: "tv-wrap" }, bar, player.el, next);
  clear(main).append(wrap);
  player.setMessage("Tuning in…");
  let conn = null, closed = false, retry = null;
  const connect = () => {
    conn = watchLive("/api/tv", player, status, {
      onBout: (msg) => {
        const b = msg.bout;
        if (!b) return;
        const left = h("span", { class: "tv-rating left" }), right = h("span", { class: "tv-rating right" });
        clear(title).append(h("a", { href: `/bouts/${b.id}` }, `#${b.id}`), ` ${b.kind}: `,
          h("span", { class: "side left" }, b.left?.name), left, " vs ", h("span", { class: "side right" }, b.right?.name), right);
        for (const [side, el] of [[b.left, left], [b.right, right]]) {
          if (side && side.id) api.model(side.id).then((m) => { el.textContent = ` ${fmt.rating(m.rating)} ${fmt.dev(m.uncertainty ?? m.deviation)}`; }).catch(() => {});
        }
        showNext();
      },
      onUnavailable: () => { player.setMessage("The TV channel is not available on this server."); schedule(10000); },
      onClose: () => schedule(2000),
    });
  };
  const schedule = (ms) => { if (!closed) retry = setTimeout(connect, ms); };
  const showNext = async () => {
    const page = await api.bouts({ limit: 100 });
    const queued = (page.bouts || []).filter((b) => b.status === "queued").sort((p, q) => p.id - q.id).slice(0, 3);
    clear(next).append(h("span", { class: "tv-next-label" }, "Up next: "),
      queued.length ? queued.map((b, i) => [i ? " · " : "", h("a", { href: `/bouts/${b.id}` }, `${b.left?.name} vs ${b.right?.name}`)])
        : h("span", { class: "muted" }, "whatever the ladder plays next"));
  };
  connect();
  showNext().catch(() => {});
  const stopNext = poller(showNext, 5000);
  return () => { closed = true; stopNext(); clearTimeout(retry); if (conn) conn.close(); player.destroy(); };
}
