// The JS replay decoder (web/js/replay.js) against docs/replay-format.md: the spec's example bytes,
// the checks of section 7, the stream rules of section 8, and real replays from the server, whose
// trailers must agree with the REST results (the trajectory hash included).

import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { decodeReplay, ReplayStream, ReplayError } from "../js/replay.js";
import { xxh64 } from "../js/xxh64.js";
import { startServer, client, register, waitFor } from "./helpers.mjs";

// docs/replay-format.md section 10, byte for byte.
const SPEC_HEX = `53 53 52 50 01 00 37 00 00 00 07 63 6c 61 73 73 69 63 00 03 00 00 00 00 00 90 8a 40
00 00 00 00 00 90 7a 40 02 08 01 4c 02 01 02 01 00 01 00 01 52 00 00 01 00 80 fc 0c 80 a4 0d 00 00
80 cc 0d 00 02 09 01 80 02 00 80 01 00 7f 00 01 0e 02 80 80 0d 80 a4 0d 80 02 00 80 ca 0d 00 02 0a
03 80 02 00 7f 00 ff d5 0d 00 03 17 03 02 00 01 02 00 00 00 00 00 98 7a 40 ef cd ab 89 67 45 23 01
00 00 04 04 68 01 02 4c 81 00 00 00 8b b8 89 b3 84 28 da a8 53 53 52 45`;
const spec = () => Uint8Array.from(SPEC_HEX.trim().split(/\s+/).map((x) => parseInt(x, 16)));

/** Rewrites the footer checksum after a test changed bytes, so the structural checks are reached. */
function reseal(b) {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  dv.setBigUint64(b.length - 12, xxh64(b.subarray(0, b.length - 12)), true);
  return b;
}
function refused(bytes, code, opts) {
  assert.throws(() => decodeReplay(bytes, opts), (e) => e instanceof ReplayError && e.code === code,
    `expected ${code}`);
}

describe("replay decoder: the spec example", () => {
  test("decodes every field of section 10", () => {
    const r = decodeReplay(spec());
    assert.equal(r.header.ruleset, "classic");
    assert.equal(r.header.frames, 3);
    assert.equal(r.header.arenaWidth, 850);
    assert.equal(r.header.centreX, 425);
    assert.equal(r.header.keyframeInterval, 2);
    assert.equal(r.header.quantumShift, 8);
    assert.deepEqual({ ...r.header.left, links: undefined }, { name: "L", direction: "auto", flags: 1, inverted: true,
      mirrored: false, flipped: true, masses: 2, links: undefined });
    assert.deepEqual(r.header.left.links, [{ a: 0, b: 1, muscle: false }]);
    assert.equal(r.header.right.name, "R");
    assert.equal(r.header.right.direction, "as-saved");
    assert.deepEqual(r.frames.map((f) => Array.from(f)), [
      [415, 425, 0, 0, 435, 0],
      [415.5, 425, 0.25, 0, 434.75, 0],
      [416, 425, 0.5, 0, 434.5, 0],
      [416.5, 425, 0.25, 0, -3, 0]]);
    assert.deepEqual(r.trailer, { frames: 3, score: 1, winner: "left", contact: { frame: 2, x: 425.5 },
      trajectoryHash: "0123456789abcdef", tunnelled: 0, saturated: 0 });
    assert.deepEqual(r.index, { trailerOffset: 104, entries: [{ frame: 2, offset: 76 }] });
  });

  test("XXH64 of the example is the footer's checksum", () => {
    const b = spec();
    assert.equal(xxh64(b.subarray(0, b.length - 12)), 0xa8da2884b389b88bn);
    assert.equal(xxh64(new TextEncoder().encode("")), 0xef46db3751d8e999n);
    assert.equal(xxh64(new TextEncoder().encode("Nobody inspects the spammish repetition")), 0xfbcea83c8a378bf1n);
  });
});

describe("replay decoder: refusals in the order of section 7", () => {
  test("bad magic, and truncated for an empty file or a prefix of the magic", () => {
    refused(new Uint8Array([0x50, 0x4b, 3, 4, 0, 0]), "bad_magic");
    refused(new Uint8Array([0x41]), "bad_magic");
    refused(new Uint8Array([]), "truncated");
    refused(new Uint8Array([0x53, 0x53]), "truncated");
  });
  test("unsupported version", () => {
    const b = spec(); b[4] = 2;
    refused(b, "unsupported_version");
  });
  test("cut short: no end marker", () => {
    refused(spec().subarray(0, 140), "truncated");
  });
  test("checksum mismatch, and the check can be skipped", () => {
    const b = spec(); b[0x44] ^= 1;
    refused(b, "checksum_mismatch");
    assert.doesNotThrow(() => decodeReplay(b, { verifyChecksum: false }));
  });
  test("winner out of range names the field", () => {
    const b = spec(); b[0x6c] = 3;
    assert.throws(() => decodeReplay(reseal(b)), (e) => e.code === "out_of_range" && /winner/.test(e.message) && e.offset === 0x6c);
  });
  test("a varint not in shortest form is malformed", () => {
    const b = spec(); b[0x48] = 0x00;   // frame 1's third value 80 01 becomes 80 00
    assert.throws(() => decodeReplay(reseal(b)), (e) => e.code === "malformed" && e.offset === 0x48);
  });
  test("a reserved record kind is malformed", () => {
    const b = spec(); b[0x41] = 0x05;
    refused(reseal(b), "malformed");
  });
  test("a delta where a keyframe belongs is malformed", () => {
    const b = spec(); b[0x4c] = 0x02;
    refused(reseal(b), "malformed");
  });
  test("an index entry that does not point at its keyframe is malformed", () => {
    const b = spec(); b[0x86] = 0x4d;
    refused(reseal(b), "malformed");
  });
  test("trailer frames must equal the header's", () => {
    const b = spec(); b[0x6a] = 2;
    refused(reseal(b), "malformed");
  });
});

describe("replay stream decoder (section 8)", () => {
  const pieces = () => {
    const b = spec();
    return { header: b.subarray(0, 0x41), d1: b.subarray(0x41, 0x4c), k2: b.subarray(0x4c, 0x5c),
      d3: b.subarray(0x5c, 0x68), trailer: b.subarray(0x68, 0x81) };
  };
  test("header, records one per message, trailer", () => {
    const p = pieces(), s = new ReplayStream();
    assert.equal(s.push(p.header).type, "header");
    assert.equal(s.push(p.d1).type, "delta");
    assert.equal(s.push(p.k2).type, "keyframe");
    assert.equal(s.push(p.d3).type, "delta");
    assert.equal(s.push(p.trailer).type, "trailer");
    assert.deepEqual(Array.from(s.frames[3]), [416.5, 425, 0.25, 0, -3, 0]);
    assert.equal(s.trailer.score, 1);
    assert.throws(() => s.push(p.d3), ReplayError);   // nothing after the trailer
  });
  test("a late joiner starts at a keyframe; a refused record leaves the state as it was", () => {
    const p = pieces(), s = new ReplayStream();
    s.push(p.header);
    assert.throws(() => s.push(p.d3), ReplayError);        // delta for frame 3 after frame 0
    assert.equal(s.current, 0);
    s.push(p.k2);
    assert.equal(s.firstFrame, 2);
    assert.throws(() => s.push(p.trailer), ReplayError);   // trailer before frame F
    assert.throws(() => s.push(p.k2), ReplayError);        // keyframe not later than the current
    s.push(p.d3);
    s.push(p.trailer);
    assert.deepEqual(Array.from(s.frames[3]), [416.5, 425, 0.25, 0, -3, 0]);
  });
  test("a message with two records is refused", () => {
    const p = pieces(), s = new ReplayStream();
    s.push(p.header);
    const two = new Uint8Array([...p.d1, ...p.k2]);
    assert.throws(() => s.push(two), (e) => e.code === "malformed");
  });
});

describe("real replays from the server", () => {
  let server;
  before(async () => { server = await startServer({ args: ["--seconds", "4", "--no-ladder"] }); });
  after(async () => { if (server) await server.stop(); });

  test("decoded trailers agree with the REST results, hash included", async () => {
    const api = client(server.url);
    // Three challenges: with the ladder off no other bout is played (there is no placement).
    const me = client(server.url, await register(server.url, "replays"));
    const models = (await api.get("/api/models?limit=3")).json.models;
    assert.equal(models.length, 3);
    for (const [l, r] of [[0, 1], [1, 2], [2, 0]]) {
      const posted = await me.post("/api/bouts", { left: models[l].id, right: models[r].id, seconds: 4 });
      assert.equal(posted.status, 202, posted.text);
    }
    const done = await waitFor(async () => {
      const r = await api.get("/api/bouts?limit=200");
      const d = r.json.bouts.filter((b) => b.status === "done");
      return d.length >= 3 ? d : null;
    }, { what: "three finished bouts", timeout: 60000 });
    for (const b of done.slice(0, 3)) {
      const res = await api.get(`/api/bouts/${b.id}/replay`, { raw: true });
      assert.equal(res.status, 200);
      const bytes = new Uint8Array(await res.arrayBuffer());
      const r = decodeReplay(bytes);
      assert.equal(r.header.ruleset, b.ruleset);
      assert.equal(r.header.seconds, b.seconds);
      assert.equal(r.header.frames, b.result.frames);
      assert.equal(r.header.left.name, b.left.name);
      assert.equal(r.header.right.name, b.right.name);
      assert.equal(r.trailer.score, b.result.score);
      assert.equal(r.trailer.winner, b.result.winner);
      assert.equal(r.trailer.trajectoryHash, b.result.trajectory_hash);
      assert.equal(r.trailer.contact ? r.trailer.contact.frame : null, b.result.contact ? b.result.contact.frame : null);
      assert.equal(r.header.left.flipped, b.result.left.flipped);
      assert.equal(r.frames.length, r.header.frames + 1);
      for (const f of r.frames) assert.equal(f.length, r.header.values);
    }
  });
});
