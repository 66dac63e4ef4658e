// A bout: the player with its stored replay (done) or its live stream (queued or running).

import { h, clear, fmt, describeResult, sleep } from "../util.js";
import { api, ApiError } from "../api.js";
import { decodeReplay } from "../replay.js";
import { Player } from "../player.js";
import { LiveConnection } from "../live.js";

export async function render(main, params, query) {
  const id = Number(params.id);
  let bout;
  try {
    bout = await api.bout(id);
  } catch (e) {
    clear(main).append(h("h1", {}, "Bout not found"), h("p", { class: "form-error" }, e.message));
    return;
  }
  document.title = `Bout ${id} · SodaSumo`;
  // The result stays hidden until the replay reaches its end, or until the reader asks for it.
  let revealed = false;
  const reveal = () => { if (!revealed) { revealed = true; renderInfo(info, bout, revealed, reveal); } };
  const player = new Player({ momentLinks: true, onEnd: reveal });
  const info = h("div", { class: "bout-info" });
  const status = h("p", { class: "bout-status", role: "status", "aria-live": "polite" });
  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, `Bout #${id}`), status),
    player.el, info,
    h("p", { class: "muted small keys" }, "Keys: space or K play/pause · ← → or , . one frame (shift: one second) · ↑ ↓ speed · Home/End · F full screen"));
  renderInfo(info, bout, revealed, reveal);

  let live = null;
  let closed = false;
  const cleanup = () => { closed = true; if (live) live.close(); player.destroy(); };

  const loadStored = async () => {
    status.textContent = "Loading the replay…";
    player.setMessage("Loading the replay…");
    try {
      const bytes = await api.replay(id);
      if (closed) return;
      const t0 = performance.now();
      const replay = decodeReplay(bytes);
      player.el.dataset.decodeMs = (performance.now() - t0).toFixed(1);
      const t = Number(query.get("t"));
      player.setReplay(replay, { autoplay: query.get("autoplay") !== "0" && !(t > 0) });
      if (t > 0) player.seekSeconds(t);
      status.textContent = "";
    } catch (e) {
      const why = e instanceof ApiError ? e.message : `${e.code ? e.code + ": " : ""}${e.message}`;
      player.setMessage(`Could not load the replay: ${why}`);
      status.textContent = "";
    }
  };

  const waitThenLoad = async () => {
    // No live stream on this server (or it failed): wait for the result, then load the replay.
    player.setMessage(bout.status === "queued" ? "Waiting for the bout to start…" : "The bout is being played…");
    while (!closed) {
      await sleep(1500);
      if (closed) return;
      try { bout = await api.bout(id); } catch { continue; }
      renderInfo(info, bout, revealed, reveal);
      if (bout.status === "done") return loadStored();
      if (bout.status === "failed") { player.setMessage(`The bout failed: ${bout.error || "unknown error"}`); return; }
    }
  };

  if (bout.status === "done") {
    loadStored();
  } else if (bout.status === "failed") {
    player.setMessage(`The bout failed: ${bout.error || "unknown error"}`);
  } else {
    // Cut off before the end (a server restart, a node of a fleet gone, a
    // network drop): every node shows a broadcast from the same stored start
    // (docs/live.md), so connect again and carry on where the bout is now.
    // After a few refused attempts, wait for the stored result instead.
    let attempts = 0;
    const reconnect = () => {
      if (closed) return;
      if (++attempts > 5) { waitThenLoad(); return; }
      status.textContent = "Reconnecting…";
      player.el.dataset.reconnects = String(Number(player.el.dataset.reconnects || 0) + 1);
      setTimeout(connect, 500 * attempts);
    };
    const connect = () => {
      if (closed) return;
      live = watchLive(`/api/bouts/${id}/live`, player, status, {
        onBout: (msg) => { attempts = 0; if (msg.bout) { bout = msg.bout; renderInfo(info, bout, revealed, reveal); } },
        onResult: (msg) => { if (msg.bout) { bout = msg.bout; renderInfo(info, bout, revealed, reveal); } status.textContent = "Finished."; },
        // Nothing came: no live stream here, or the server is not back yet.
        onUnavailable: () => { if (!closed) { if (attempts > 0) reconnect(); else waitThenLoad(); } },
        onClose: () => { if (!closed && !(live.stream && live.stream.trailer)) reconnect(); },
      });
    };
    connect();
  }
  return cleanup;
}

/** Connects a player to a live endpoint; shared with the TV page. */
export function watchLive(path, player, status, hooks = {}) {
  let frames = 0;
  const conn = new LiveConnection(path, {
    onWaiting: () => { player.setMessage("Waiting for the bout to start…"); status.textContent = "Queued"; },
    onBout: (msg) => {
      player.setMessage("");
      status.textContent = msg.mode === "replay" ? "Replay" : `Live${typeof msg.viewers === "number" ? ` · ${msg.viewers} watching` : ""}`;
      hooks.onBout && hooks.onBout(msg);
    },
    onStream: (stream) => { frames = 0; player.setReplay(stream, { live: true }); hooks.onStream && hooks.onStream(stream); },
    onFrame: (stream, kind) => {
      frames++;
      player.update();
    },
    onSkipped: (msg) => { status.textContent = `Skipped frames ${msg.from}–${msg.to} (slow connection)`; },
    onResult: (msg) => { player.update(); hooks.onResult && hooks.onResult(msg); },
    onIdle: () => { player.setMessage("Nothing on air right now. The next bout starts soon."); hooks.onIdle && hooks.onIdle(); },
    onServerError: (msg) => { player.setMessage(`The server says: ${msg.error?.message || msg.error?.code || "error"}`); },
    onDecodeError: (e) => { console.warn("live decode", e); },
    onClose: (ev) => {
      if (!ev.gotMessages) { hooks.onUnavailable && hooks.onUnavailable(ev); return; }
      hooks.onClose && hooks.onClose(ev);
    },
  });
  return conn;
}

function renderInfo(box, b, revealed, reveal) {
  clear(box);
  const r = b.result;
  const result = !r ? b.status + (b.live ? " (live)" : "")
    : revealed ? h("strong", { class: "result" }, describeResult(b))
    : h("button", { type: "button", class: "btn small secondary reveal", onclick: reveal }, "Reveal the result");
  box.append(h("dl", { class: "facts" },
    fact("Left", h("span", { class: "side left" }, h("a", { href: `/models/${b.left.id}` }, b.left.name)),
      revealed && r && r.left && r.left.flipped ? turnNote(r.left) : null),
    fact("Right", h("span", { class: "side right" }, h("a", { href: `/models/${b.right.id}` }, b.right.name)),
      revealed && r && r.right && r.right.flipped ? turnNote(r.right) : null),
    fact("Result", result),
    fact("Kind", `${b.kind}${b.match ? ` · match ${b.match}, leg ${b.leg}` : ""}`),
    fact("Rules", `${b.ruleset}, ${b.seconds} s`),
    revealed && r && r.contact ? fact("First contact", `frame ${r.contact.frame} at x = ${r.contact.x.toFixed(1)}`) : null,
    b.finished ? fact("Finished", fmt.date(b.finished)) : null));
}

function fact(k, ...v) { return h("div", {}, h("dt", {}, k), h("dd", {}, ...v)); }
function turnNote(t) { return h("span", { class: "muted small" }, ` (${[t.inverted && "inverted", t.mirrored && "mirrored"].filter(Boolean).join(", ")})`); }
