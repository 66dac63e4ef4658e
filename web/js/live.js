// A WebSocket viewer of /api/bouts/{id}/live or /api/tv (docs/live.md). Binary messages are
// replay-format messages (a header starts a new ReplayStream); text messages are JSON with a type.
// Callbacks: onBout(msg), onStream(stream) (a new header), onFrame(stream, kind), onResult(msg),
// onWaiting(msg), onIdle(msg), onSkipped(msg), onServerError(msg), onClose({code, reason, opened,
// gotMessages}), onDecodeError(err).

import { ReplayStream } from "./replay.js";
import { wsUrl, account } from "./api.js";

export class LiveConnection {
  constructor(path, handlers = {}) {
    this.path = path;
    this.handlers = handlers;
    this.stream = null;
    this.lastBout = null;
    this.opened = false;
    this.gotMessages = 0;
    this.closed = false;
    // A browser cannot set Authorization on a WebSocket: the token goes as a
    // second subprotocol, and the server answers with "sodasumo" only
    // (docs/live.md). It lets the bout's requester turn a queued bout live.
    const protocols = ["sodasumo"];
    const token = account.token;
    if (token && /^[A-Za-z0-9_.-]+$/.test(token)) protocols.push(`sodasumo.bearer.${token}`);
    this.ws = new WebSocket(wsUrl(path), protocols);
    this.ws.binaryType = "arraybuffer";
    this.ws.onopen = () => { this.opened = true; this.call("onOpen"); };
    this.ws.onmessage = (ev) => this.onMessage(ev);
    this.ws.onclose = (ev) => {
      this.closed = true;
      this.call("onClose", { code: ev.code, reason: ev.reason, opened: this.opened, gotMessages: this.gotMessages });
    };
    this.ws.onerror = () => { /* onclose follows with the details */ };
  }

  call(name, ...args) {
    const f = this.handlers[name];
    if (f) {
      try { f(...args); } catch (e) { console.error(`live handler ${name}`, e); }
    }
  }

  onMessage(ev) {
    this.gotMessages++;
    if (typeof ev.data === "string") {
      let msg;
      try { msg = JSON.parse(ev.data); } catch { return; }
      switch (msg.type) {
        case "bout": this.lastBout = msg; this.stream = null; this.call("onBout", msg); break;
        case "result": this.call("onResult", msg); break;
        case "waiting": this.call("onWaiting", msg); break;
        case "idle": this.call("onIdle", msg); break;
        case "skipped": this.call("onSkipped", msg); break;
        case "error": this.call("onServerError", msg); break;
        default: this.call("onOther", msg);
      }
      return;
    }
    const bytes = new Uint8Array(ev.data);
    try {
      const isHeader = bytes.length >= 4 && bytes[0] === 0x53 && bytes[1] === 0x53 && bytes[2] === 0x52 && bytes[3] === 0x50;
      if (isHeader || !this.stream) {
        this.stream = new ReplayStream();
        this.stream.push(bytes);
        this.call("onStream", this.stream, this.lastBout);
        return;
      }
      const r = this.stream.push(bytes);
      this.call("onFrame", this.stream, r.type);
    } catch (e) {
      this.call("onDecodeError", e);
    }
  }

  close() {
    if (!this.closed) { this.closed = true; try { this.ws.close(1000); } catch { /* already closing */ } }
  }
}
