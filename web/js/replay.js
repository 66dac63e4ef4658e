// Decoder for the SodaSumo replay format, version 1 (docs/replay-format.md).
//
// Two entry points share the field readers:
//   decodeReplay(bytes)       a whole .ssrp file (header, records, trailer, index, footer), every
//                             structural rule of section 7 checked; the file is refused as a whole.
//   new ReplayStream()        a live stream (section 8): push() one WebSocket message at a time.
// Both produce the same Replay shape:
//   { header, frames: Array<Float64Array|undefined> (index = frame number, positions in px),
//     trailer: null | {...}, index: null | {...} }
// A position block is [left x..., left y..., right x..., right y...] as in section 3.
// No DOM, so it runs in node as well as in the browser.

import { xxh64 } from "./xxh64.js";

export class ReplayError extends Error {
  constructor(code, offset, message) {
    super(`byte ${offset}: ${message}`);
    this.name = "ReplayError";
    this.code = code;       // bad_magic, unsupported_version, truncated, checksum_mismatch, out_of_range, malformed
    this.offset = offset;
  }
}

const MAGIC = [0x53, 0x53, 0x52, 0x50];      // "SSRP"
const END_MARKER = [0x53, 0x53, 0x52, 0x45]; // "SSRE"
const MAX_Q = 2 ** 48;
const MAX_D = 2 ** 49;
const TWO_24 = 2 ** 24;
const KIND_KEYFRAME = 0x01, KIND_DELTA = 0x02, KIND_TRAILER = 0x03, KIND_INDEX = 0x04;
export const DIRECTIONS = ["as-saved", "inverted", "auto", "mirrored"];
export const WINNERS = ["left", "right", "draw"];

// A bounded cursor over bytes[pos, end). Reading past `end` is `truncated` when `end` is the end of
// the data and `malformed` when it is the end of a length-delimited body (the field runs past it).
class Cursor {
  constructor(bytes, pos, end, pastEndCode = "truncated") {
    this.bytes = bytes;
    this.pos = pos;
    this.end = end;
    this.pastEndCode = pastEndCode;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  need(n, what) {
    if (this.pos + n > this.end) {
      throw new ReplayError(this.pastEndCode, this.pos,
        this.pastEndCode === "truncated" ? `${what} cut off` : `${what} runs past the end of its record`);
    }
  }
  u8(what) { this.need(1, what); return this.bytes[this.pos++]; }
  u16(what) { this.need(2, what); const v = this.view.getUint16(this.pos, true); this.pos += 2; return v; }
  u32(what) { this.need(4, what); const v = this.view.getUint32(this.pos, true); this.pos += 4; return v; }
  u64hex(what) {
    this.need(8, what);
    const v = this.view.getBigUint64(this.pos, true);
    this.pos += 8;
    return v.toString(16).padStart(16, "0");
  }
  f64(what, finite = true) {
    this.need(8, what);
    const at = this.pos;
    const v = this.view.getFloat64(this.pos, true);
    this.pos += 8;
    if (finite && !Number.isFinite(v)) throw new ReplayError("out_of_range", at, `${what} is not finite`);
    return v;
  }
  // Unsigned LEB128, shortest form, at most 2^53 - 1 (section 2).
  varint(what, max = Number.MAX_SAFE_INTEGER) {
    const bytes = this.bytes;
    const start = this.pos;
    let value = 0, scale = 1;
    for (let i = 0; i < 10; i++) {
      if (this.pos >= this.end) {
        throw new ReplayError(this.pastEndCode, this.pos,
          this.pastEndCode === "truncated" ? `${what} cut off` : `${what} runs past the end of its record`);
      }
      const b = bytes[this.pos++];
      value += (b & 0x7f) * scale;
      if (b < 0x80) {
        if (b === 0 && i > 0) throw new ReplayError("malformed", this.pos - 1, `${what} is not in shortest form`);
        if (value > Number.MAX_SAFE_INTEGER || value > max) {
          throw new ReplayError("out_of_range", start, `${what} is ${value}, more than ${max}`);
        }
        return value;
      }
      scale *= 128;
    }
    throw new ReplayError("out_of_range", start, `${what} is longer than 10 bytes`);
  }
  zigzag(what, maxZ) {
    const z = this.varint(what, maxZ);
    return z % 2 === 0 ? z / 2 : -(z + 1) / 2;
  }
  string(what) {
    const n = this.varint(`${what} length`, 65535);
    this.need(n, what);
    const s = utf8.decode(this.bytes.subarray(this.pos, this.pos + n));
    this.pos += n;
    return s;
  }
  flag(what) {
    const at = this.pos;
    const v = this.u8(what);
    if (v > 1) throw new ReplayError("out_of_range", at, `${what} is not 0 or 1`);
    return v === 1;
  }
}

const utf8 = new TextDecoder("utf-8");

function readSide(c, label) {
  const name = c.string(`${label} name`);
  let at = c.pos;
  const direction = c.u8(`${label} direction`);
  if (direction > 3) throw new ReplayError("out_of_range", at, `${label} direction is not 0..3`);
  at = c.pos;
  const flags = c.u8(`${label} flags`);
  if (flags & ~3) throw new ReplayError("out_of_range", at, `${label} flags has bits other than 0 and 1 set`);
  const masses = c.varint(`${label} mass_count`, 65535);
  at = c.pos;
  const linkCount = c.varint(`${label} link_count`, 2 ** 20);
  if (masses === 0 && linkCount !== 0) throw new ReplayError("malformed", at, `${label} has links but no masses`);
  const links = new Array(linkCount);
  for (let i = 0; i < linkCount; i++) {
    at = c.pos;
    const a = c.varint(`${label} link ${i} a`);
    const b = c.varint(`${label} link ${i} b`);
    if (a >= masses || b >= masses) throw new ReplayError("out_of_range", at, `${label} link ${i} refers to a mass that does not exist`);
    if (a === b) throw new ReplayError("malformed", at, `${label} link ${i} joins a mass to itself`);
    const muscle = c.flag(`${label} link ${i} is_muscle`);
    links[i] = { a, b, muscle };
  }
  return {
    name, direction: DIRECTIONS[direction], flags,
    inverted: (flags & 1) !== 0, mirrored: (flags & 2) !== 0, flipped: flags !== 0,
    masses, links,
  };
}

// Reads the 10-byte prefix and the header body starting at `pos`; `end` bounds the data.
function readHeader(bytes, end) {
  if (end < 4) {
    for (let i = 0; i < end; i++) if (bytes[i] !== MAGIC[i]) throw new ReplayError("bad_magic", 0, "not a SodaSumo replay (no SSRP magic)");
    throw new ReplayError("truncated", 0, "file cut off inside the magic");
  }
  for (let i = 0; i < 4; i++) if (bytes[i] !== MAGIC[i]) throw new ReplayError("bad_magic", 0, "not a SodaSumo replay (no SSRP magic)");
  const c = new Cursor(bytes, 4, end);
  const version = c.u16("version");
  if (version !== 1) throw new ReplayError("unsupported_version", 4, `version ${version} is not supported (only 1)`);
  const length = c.u32("header_length");
  return { version, length, bodyStart: 10 };
}

function parseHeaderBody(bytes, bodyStart, length) {
  const c = new Cursor(bytes, bodyStart, bodyStart + length, "malformed");
  const ruleset = c.string("ruleset");
  const seconds = c.varint("seconds", TWO_24);
  const frames = c.varint("frames", TWO_24);
  const arenaWidth = c.f64("arena_width");
  const centreX = c.f64("centre_x");
  const keyframeInterval = c.varint("keyframe_interval", 65536);
  if (keyframeInterval < 1) throw new ReplayError("out_of_range", c.pos - 1, "keyframe_interval is 0");
  const at = c.pos;
  const quantumShift = c.u8("quantum_shift");
  if (quantumShift > 16) throw new ReplayError("out_of_range", at, "quantum_shift is more than 16");
  const left = readSide(c, "left side");
  const right = readSide(c, "right side");
  const header = {
    ruleset, seconds, frames, arenaWidth, centreX, keyframeInterval, quantumShift,
    scale: 2 ** -quantumShift, left, right,
    values: 2 * (left.masses + right.masses),
  };
  const q = new Float64Array(header.values);
  readBlock(c, q, false, "start");
  if (c.pos !== c.end) throw new ReplayError("malformed", c.pos, "header body is longer than its fields");
  return { header, q };
}

// Reads a position block into q: absolute values (keyframe/header) or deltas added to q.
function readBlock(c, q, delta, what) {
  const n = q.length;
  const maxZ = delta ? 2 * MAX_D : 2 * MAX_Q;
  for (let i = 0; i < n; i++) {
    const at = c.pos;
    // Inlined fast path for one- and two-byte varints (almost every value).
    let z;
    const bytes = c.bytes;
    if (c.pos < c.end && bytes[c.pos] < 0x80) {
      z = bytes[c.pos++];
    } else if (c.pos + 1 < c.end && bytes[c.pos + 1] < 0x80 && bytes[c.pos + 1] !== 0) {
      z = (bytes[c.pos] & 0x7f) + bytes[c.pos + 1] * 128;
      c.pos += 2;
    } else {
      z = c.varint(`${what} value ${i}`, maxZ);
    }
    const v = (z % 2 === 0) ? z / 2 : -(z + 1) / 2;
    if (delta) {
      const r = q[i] + v;
      if (r > MAX_Q || r < -MAX_Q) throw new ReplayError("out_of_range", at, `${what} value ${i} moves a position beyond 2^48 units`);
      q[i] = r;
    } else {
      if (v > MAX_Q || v < -MAX_Q) throw new ReplayError("out_of_range", at, `${what} value ${i} is beyond 2^48 units`);
      q[i] = v;
    }
  }
}

function toPx(q, scale) {
  const out = new Float64Array(q.length);
  for (let i = 0; i < q.length; i++) out[i] = q[i] * scale;
  return out;
}

function readTrailerBody(c, header) {
  let at = c.pos;
  const frames = c.varint("trailer frames");
  if (frames !== header.frames) throw new ReplayError("malformed", at, `trailer frames ${frames} is not the header's ${header.frames}`);
  at = c.pos;
  const score = c.zigzag("score");
  if (score > 2147483647 || score < -2147483648) throw new ReplayError("out_of_range", at, "score is not a 32-bit integer");
  at = c.pos;
  const w = c.u8("winner");
  if (w > 2) throw new ReplayError("out_of_range", at, "winner is not 0 (left), 1 (right) or 2 (draw)");
  const hasContact = c.flag("has_contact");
  let contact = null;
  if (hasContact) {
    at = c.pos;
    const frame = c.varint("contact_frame");
    if (frame < 1 || frame > header.frames) throw new ReplayError("out_of_range", at, "contact_frame is outside 1..F");
    const x = c.f64("contact_x");
    contact = { frame, x };
  }
  const trajectoryHash = c.u64hex("trajectory_hash");
  const tunnelled = c.varint("tunnelled", 2 ** 31 - 1);
  const saturated = c.varint("saturated", (header.frames + 1) * header.values);
  return { frames, score, winner: WINNERS[w], contact, trajectoryHash, tunnelled, saturated };
}

function readRecordHead(c) {
  const offset = c.pos;
  const kind = c.u8("record kind");
  const length = c.varint("record length", 2 ** 32 - 1);
  return { offset, kind, length, bodyStart: c.pos };
}

function isReserved(kind) { return kind === 0x00 || (kind >= 0x05 && kind <= 0x7f); }

/**
 * Decodes a whole replay file (Uint8Array or ArrayBuffer). Throws ReplayError.
 * options.verifyChecksum (default true): check the XXH64 footer checksum.
 */
export function decodeReplay(input, options = {}) {
  const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
  const size = bytes.length;
  const { length } = readHeader(bytes, size);
  if (size < 10 + length + 16) throw new ReplayError("truncated", size, "file is shorter than its header and footer");
  for (let i = 0; i < 4; i++) {
    if (bytes[size - 4 + i] !== END_MARKER[i]) throw new ReplayError("truncated", size - 4, "file does not end with SSRE (cut short or still being written)");
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (options.verifyChecksum !== false) {
    const want = view.getBigUint64(size - 12, true);
    const got = xxh64(bytes.subarray(0, size - 12));
    if (got !== want) throw new ReplayError("checksum_mismatch", size - 12, `checksum ${got.toString(16)} does not match the footer's ${want.toString(16)}`);
  }
  const { header, q } = parseHeaderBody(bytes, 10, length);
  const F = header.frames, N = header.keyframeInterval;
  const frames = new Array(F + 1);
  frames[0] = toPx(q, header.scale);
  const footerStart = size - 16;
  const c = new Cursor(bytes, 10 + length, footerStart);
  const keyframeOffsets = [];
  let frame = 0, trailer = null, trailerOffset = -1;
  while (trailer === null) {
    const rec = readRecordHead(c);
    c.need(rec.length, "record body");
    const body = new Cursor(bytes, rec.bodyStart, rec.bodyStart + rec.length, "malformed");
    if (rec.kind >= 0x80) { c.pos = body.end; continue; }
    if (isReserved(rec.kind)) throw new ReplayError("malformed", rec.offset, `record kind 0x${rec.kind.toString(16)} is reserved`);
    if (rec.kind === KIND_INDEX) throw new ReplayError("malformed", rec.offset, "index record before the trailer");
    if (rec.kind === KIND_TRAILER) {
      if (frame !== F) throw new ReplayError("malformed", rec.offset, `trailer after frame ${frame}, before frame ${F}`);
      trailer = readTrailerBody(body, header);
      trailerOffset = rec.offset;
    } else {
      const at = body.pos;
      const f = body.varint("frame");
      if (f !== frame + 1 || f > F) throw new ReplayError("malformed", at, `record for frame ${f} where frame ${frame + 1} was expected`);
      const wantKey = f % N === 0;
      if (wantKey && rec.kind !== KIND_KEYFRAME) throw new ReplayError("malformed", rec.offset, `frame ${f} should be a keyframe`);
      if (!wantKey && rec.kind !== KIND_DELTA) throw new ReplayError("malformed", rec.offset, `frame ${f} should be a delta`);
      readBlock(body, q, rec.kind === KIND_DELTA, `frame ${f}`);
      if (rec.kind === KIND_KEYFRAME) keyframeOffsets.push(rec.offset);
      frames[f] = toPx(q, header.scale);
      frame = f;
    }
    if (body.pos !== body.end) throw new ReplayError("malformed", body.pos, "record is longer than its fields");
    c.pos = body.end;
  }
  // Index record at index_offset, right after the trailer, ending where the footer begins.
  const indexOffset = view.getUint32(size - 16, true);
  if (indexOffset !== c.pos) throw new ReplayError("malformed", size - 16, `index_offset ${indexOffset} is not right after the trailer (${c.pos})`);
  const rec = readRecordHead(c);
  if (rec.kind !== KIND_INDEX) throw new ReplayError("malformed", rec.offset, "the record after the trailer is not the index");
  c.need(rec.length, "index body");
  if (rec.bodyStart + rec.length !== footerStart) throw new ReplayError("malformed", rec.offset, "index does not end where the footer begins");
  const body = new Cursor(bytes, rec.bodyStart, rec.bodyStart + rec.length, "malformed");
  let at = body.pos;
  const tOff = body.varint("trailer_offset");
  if (tOff !== trailerOffset) throw new ReplayError("malformed", at, `trailer_offset ${tOff} is not the trailer's offset ${trailerOffset}`);
  at = body.pos;
  const K = body.varint("keyframe_count");
  if (K !== Math.floor(F / N)) throw new ReplayError("malformed", at, `keyframe_count ${K} is not floor(F / N) = ${Math.floor(F / N)}`);
  const entries = new Array(K);
  for (let i = 0; i < K; i++) {
    at = body.pos;
    const f = body.varint("index entry frame");
    const off = body.varint("index entry offset");
    if (f !== (i + 1) * N || off !== keyframeOffsets[i]) throw new ReplayError("malformed", at, `index entry ${i} does not point at the keyframe of frame ${(i + 1) * N}`);
    entries[i] = { frame: f, offset: off };
  }
  if (body.pos !== body.end) throw new ReplayError("malformed", body.pos, "index is longer than its fields");
  return { header, frames, trailer, index: { trailerOffset: tOff, entries }, size };
}

/**
 * A live stream decoder (section 8). push(message) takes one WebSocket binary message (the header
 * first, then one record each) and returns what it was: {type: "header"|"keyframe"|"delta"|
 * "trailer"|"optional", frame?}. A refused message throws and leaves the state unchanged.
 */
export class ReplayStream {
  constructor() {
    this.header = null;
    this.frames = [];
    this.trailer = null;
    this.index = null;
    this.current = -1;       // the latest frame held
    this.firstFrame = -1;    // the earliest frame held (late joiners start at a keyframe)
    this.q = null;
    this.received = 0;       // frames received
  }
  push(input) {
    const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
    if (this.header === null) {
      const { length } = readHeader(bytes, bytes.length);
      if (bytes.length < 10 + length) throw new ReplayError("truncated", bytes.length, "header message cut off");
      if (bytes.length !== 10 + length) throw new ReplayError("malformed", 10 + length, "header message holds more than the header");
      const { header, q } = parseHeaderBody(bytes, 10, length);
      this.header = header;
      this.q = q;
      this.frames = new Array(header.frames + 1);
      this.frames[0] = toPx(q, header.scale);
      this.current = 0;
      this.firstFrame = 0;
      this.received = 1;
      return { type: "header", frame: 0 };
    }
    if (this.trailer !== null) throw new ReplayError("malformed", 0, "a record after the trailer");
    const c = new Cursor(bytes, 0, bytes.length);
    const rec = readRecordHead(c);
    c.need(rec.length, "record body");
    if (rec.bodyStart + rec.length !== bytes.length) throw new ReplayError("malformed", rec.bodyStart + rec.length, "message holds more than one record");
    const body = new Cursor(bytes, rec.bodyStart, bytes.length, "malformed");
    if (rec.kind >= 0x80) return { type: "optional" };
    if (isReserved(rec.kind) || rec.kind === KIND_INDEX) throw new ReplayError("malformed", 0, `record kind 0x${rec.kind.toString(16)} is not allowed in a stream`);
    const H = this.header;
    if (rec.kind === KIND_TRAILER) {
      if (this.current !== H.frames) throw new ReplayError("malformed", 0, `trailer after frame ${this.current}, before frame ${H.frames}`);
      const t = readTrailerBody(body, H);
      if (body.pos !== body.end) throw new ReplayError("malformed", body.pos, "trailer is longer than its fields");
      this.trailer = t;
      return { type: "trailer" };
    }
    const at = body.pos;
    const f = body.varint("frame");
    if (f < 1 || f > H.frames) throw new ReplayError("out_of_range", at, `frame ${f} is outside 1..${H.frames}`);
    const q = Float64Array.from(this.q);
    if (rec.kind === KIND_KEYFRAME) {
      if (f <= this.current) throw new ReplayError("malformed", at, `keyframe for frame ${f}, not after frame ${this.current}`);
      readBlock(body, q, false, `frame ${f}`);
    } else {
      if (f !== this.current + 1) throw new ReplayError("malformed", at, `delta for frame ${f} where frame ${this.current + 1} was expected`);
      readBlock(body, q, true, `frame ${f}`);
    }
    if (body.pos !== body.end) throw new ReplayError("malformed", body.pos, "record is longer than its fields");
    if (rec.kind === KIND_KEYFRAME && f > this.current + 1 && this.current === 0 && this.received === 1) {
      this.firstFrame = f;   // joined late: nothing before this keyframe but frame 0
    }
    this.q = q;
    this.frames[f] = toPx(q, H.scale);
    this.current = f;
    this.received++;
    return { type: rec.kind === KIND_KEYFRAME ? "keyframe" : "delta", frame: f };
  }
}

/** The frame at or before f that is held (live streams may have gaps). */
export function frameAtOrBefore(replay, f) {
  for (let i = f; i >= 0; i--) if (replay.frames[i]) return replay.frames[i];
  return replay.frames[0];
}
