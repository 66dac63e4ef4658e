// The TV: /api/tv full screen in the player, one bout after another.

import { h, clear } from "../util.js";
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
  const wrap = h("div", { class: "tv-wrap" }, bar, player.el);
  clear(main).append(wrap);
  player.setMessage("Tuning in…");
  let conn = null, closed = false, retry = null;
  const connect = () => {
    conn = watchLive("/api/tv", player, status, {
      onBout: (msg) => {
        const b = msg.bout;
        if (!b) return;
        clear(title).append(h("a", { href: `/bouts/${b.id}` }, `#${b.id}`), ` ${b.kind}: `,
          h("span", { class: "side left" }, b.left?.name), " vs ", h("span", { class: "side right" }, b.right?.name));
      },
      onUnavailable: () => { player.setMessage("The TV channel is not available on this server."); schedule(10000); },
      onClose: () => schedule(2000),
    });
  };
  const schedule = (ms) => { if (!closed) retry = setTimeout(connect, ms); };
  connect();
  return () => { closed = true; clearTimeout(retry); if (conn) conn.close(); player.destroy(); };
}
