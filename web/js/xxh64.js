// XXH64 (seed 0 by default) over a Uint8Array, returned as a BigInt. The 64-bit arithmetic runs on
// pairs of 32-bit halves in plain Numbers (BigInt arithmetic is ~100x slower), so checking a 2 MB
// replay takes a few milliseconds. Reference: https://github.com/Cyan4973/xxHash (XXH64).

let H = 0, L = 0; // result registers of the helpers below

function mul(ah, al, bh, bl) {
  const a0 = al & 0xffff, a1 = al >>> 16, b0 = bl & 0xffff, b1 = bl >>> 16;
  const mid = a0 * b1 + a1 * b0;                  // < 2^33
  const low = a0 * b0 + (mid % 65536) * 65536;     // < 2^33
  L = low >>> 0;
  const carry = (low - L) / 4294967296;
  H = (a1 * b1 + Math.floor(mid / 65536) + carry + Math.imul(ah, bl) + Math.imul(al, bh)) >>> 0;
}
function add(ah, al, bh, bl) {
  const lo = al + bl;
  L = lo >>> 0;
  H = (ah + bh + (lo > 0xffffffff ? 1 : 0)) >>> 0;
}
function rotl(h, l, r) {
  if (r >= 32) { const t = h; h = l; l = t; r -= 32; }
  if (r === 0) { H = h; L = l; return; }
  H = ((h << r) | (l >>> (32 - r))) >>> 0;
  L = ((l << r) | (h >>> (32 - r))) >>> 0;
}

const P1H = 0x9E3779B1, P1L = 0x85EBCA87;
const P2H = 0xC2B2AE3D, P2L = 0x27D4EB4F;
const P3H = 0x165667B1, P3L = 0x9E3779F9;
const P4H = 0x85EBCA77, P4L = 0xC2B2AE63;
const P5H = 0x27D4EB2F, P5L = 0x165667C5;

// round(acc, input) = rotl(acc + input * P2, 31) * P1
function round(ah, al, ih, il) {
  mul(ih, il, P2H, P2L);
  add(ah, al, H, L);
  rotl(H, L, 31);
  mul(H, L, P1H, P1L);
}

export function xxh64(bytes, seed = 0n) {
  const len = bytes.length;
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const sh = Number((seed >> 32n) & 0xffffffffn) >>> 0, sl = Number(seed & 0xffffffffn) >>> 0;
  let p = 0, hh, hl;
  if (len >= 32) {
    add(sh, sl, P1H, P1L); add(H, L, P2H, P2L); let v1h = H, v1l = L;
    add(sh, sl, P2H, P2L); let v2h = H, v2l = L;
    let v3h = sh, v3l = sl;
    // seed - P1 = seed + (2^64 - P1)
    add(sh, sl, (~P1H) >>> 0, (~P1L) >>> 0); add(H, L, 0, 1); let v4h = H, v4l = L;
    const limit = len - 32;
    while (p <= limit) {
      round(v1h, v1l, dv.getUint32(p + 4, true), dv.getUint32(p, true)); v1h = H; v1l = L;
      round(v2h, v2l, dv.getUint32(p + 12, true), dv.getUint32(p + 8, true)); v2h = H; v2l = L;
      round(v3h, v3l, dv.getUint32(p + 20, true), dv.getUint32(p + 16, true)); v3h = H; v3l = L;
      round(v4h, v4l, dv.getUint32(p + 28, true), dv.getUint32(p + 24, true)); v4h = H; v4l = L;
      p += 32;
    }
    rotl(v1h, v1l, 1); hh = H; hl = L;
    rotl(v2h, v2l, 7); add(hh, hl, H, L); hh = H; hl = L;
    rotl(v3h, v3l, 12); add(hh, hl, H, L); hh = H; hl = L;
    rotl(v4h, v4l, 18); add(hh, hl, H, L); hh = H; hl = L;
    for (const [vh, vl] of [[v1h, v1l], [v2h, v2l], [v3h, v3l], [v4h, v4l]]) {
      round(0, 0, vh, vl);
      hh = (hh ^ H) >>> 0; hl = (hl ^ L) >>> 0;
      mul(hh, hl, P1H, P1L); add(H, L, P4H, P4L); hh = H; hl = L;
    }
  } else {
    add(sh, sl, P5H, P5L); hh = H; hl = L;
  }
  add(hh, hl, Math.floor(len / 4294967296), len >>> 0); hh = H; hl = L;
  while (p + 8 <= len) {
    round(0, 0, dv.getUint32(p + 4, true), dv.getUint32(p, true));
    hh = (hh ^ H) >>> 0; hl = (hl ^ L) >>> 0;
    rotl(hh, hl, 27); mul(H, L, P1H, P1L); add(H, L, P4H, P4L); hh = H; hl = L;
    p += 8;
  }
  if (p + 4 <= len) {
    mul(0, dv.getUint32(p, true), P1H, P1L);
    hh = (hh ^ H) >>> 0; hl = (hl ^ L) >>> 0;
    rotl(hh, hl, 23); mul(H, L, P2H, P2L); add(H, L, P3H, P3L); hh = H; hl = L;
    p += 4;
  }
  while (p < len) {
    mul(0, bytes[p], P5H, P5L);
    hh = (hh ^ H) >>> 0; hl = (hl ^ L) >>> 0;
    rotl(hh, hl, 11); mul(H, L, P1H, P1L); hh = H; hl = L;
    p++;
  }
  // avalanche
  hl = (hl ^ (hh >>> 1)) >>> 0;                                  // h ^= h >> 33
  mul(hh, hl, P2H, P2L); hh = H; hl = L;
  hl = (hl ^ ((hl >>> 29) | (hh << 3))) >>> 0;                   // h ^= h >> 29
  hh = (hh ^ (hh >>> 29)) >>> 0;
  mul(hh, hl, P3H, P3L); hh = H; hl = L;
  hl = (hl ^ hh) >>> 0;                                          // h ^= h >> 32
  return (BigInt(hh) << 32n) | BigInt(hl);
}
