// The editor's model document: what the C++ loader reads (common/src/model_xml.cpp), held so that
// writing it back gives the exact bytes soda::export_model writes. Invariants:
//   - masses, springs, muscles keep their file ids (Mass#n, Spring#n, Muscle#n); new elements get
//     the next free id of their kind, so an untouched model exports byte for byte as it came;
//   - a link holds its two end masses by object (not index), so deleting a mass never shifts a
//     link onto another mass; export sorts by id, as the loader and the exporter do;
//   - coordinates are the engine's (y up, the ground at y = 0), in SodaConstructor pixels.
// LIMITS are soda::default_limits (common/include/soda/limits.hpp, docs/models.md).

export const LIMITS = {
  fileBytes: 1 << 20, masses: 400, links: 1200, nodes: 400,
  coordinate: 5000, velocity: 100, restLength: 10000, gravity: 10, springyness: 10,
  amplitude: 10, phase: 1e6, waveSpeed: 1,
};

/**
 * Every world field the loader reads: [key, label, kind, min, max, help]. kind is "number",
 * "int", "bool" or "text". Ranges are the loader's; fields it reads without a range get none.
 */
export const WORLD_FIELDS = [
  ["name", "Name", "text", null, null, "shown on the ladder; empty: the file name"],
  ["comment", "Comment", "text", null, null, ""],
  ["friction", "Friction", "number", 0, 1, "air drag per frame"],
  ["gravity", "Gravity", "number", -LIMITS.gravity, LIMITS.gravity, "px per frame², down"],
  ["springyness", "Spring stiffness (springyness)", "number", 0, LIMITS.springyness, "k of every spring and muscle"],
  ["surfaceFriction", "Ground friction", "number", -1e9, 1e9, ""],
  ["surfaceReflection", "Ground bounce (reflection)", "number", -1e9, 1e9, "negative: bounces back"],
  ["waveAmplitude", "Wave amplitude", "number", -LIMITS.amplitude, LIMITS.amplitude, "how far muscles stretch"],
  ["wavePhase", "Wave phase", "number", -LIMITS.phase, LIMITS.phase, "cycles"],
  ["waveSpeed", "Wave speed", "number", -LIMITS.waveSpeed, LIMITS.waveSpeed, "cycles per frame"],
  ["waveDirection", "Wave direction", "text", null, null, "forward or reverse"],
  ["autoReverse", "Auto reverse", "bool", null, null, ""],
  ["gravityDirection", "Gravity direction", "int", null, null, "kept as in the file"],
  ["width", "Width", "int", null, null, "the applet's stage, kept as in the file"],
  ["height", "Height", "int", null, null, "the applet's stage, kept as in the file"],
];

export function blankWorld() {
  return {
    name: "", comment: "", friction: 0.05, gravity: 0.1, springyness: 0.3, surfaceFriction: 0.1,
    surfaceReflection: -0.75, waveAmplitude: 0.5, wavePhase: 0, waveSpeed: 0.02, waveDirection: "forward",
    autoReverse: true, gravityDirection: 1, width: 0, height: 0,
  };
}

export class ModelDoc {
  constructor() {
    this.world = blankWorld();
    this.masses = [];   // {id, x, y, vx, vy}
    this.nodes = [];    // fixed points {id, x, y}: kept, not edited (no spring may use one)
    this.links = [];    // {id, muscle, a, b, restLength, amplitude, phase} (a, b: mass objects)
  }

  nextId(kind) {
    let n = 0;
    if (kind === "mass") for (const m of this.masses) n = Math.max(n, m.id);
    else for (const l of this.links) if (l.muscle === (kind === "muscle")) n = Math.max(n, l.id);
    return n + 1;
  }

  addMass(x, y) {
    const m = { id: this.nextId("mass"), x, y, vx: 0, vy: 0 };
    this.masses.push(m);
    return m;
  }

  /** A spring between two masses at their current distance (null if they are linked already). */
  addSpring(a, b) {
    if (a === b || this.links.some((l) => (l.a === a && l.b === b) || (l.a === b && l.b === a))) return null;
    const l = { id: this.nextId("spring"), muscle: false, a, b, restLength: dist(a, b), amplitude: 0, phase: 0 };
    this.links.push(l);
    return l;
  }

  /** Turns a spring into a muscle or back; it takes the next free id of its new kind. */
  setMuscle(l, muscle) {
    if (l.muscle === muscle) return;
    l.id = this.nextId(muscle ? "muscle" : "spring");
    l.muscle = muscle;
    if (muscle && !l.amplitude) l.amplitude = 0.5;
  }

  /** Deletes masses (with their links) and links. */
  remove(masses, links) {
    const gone = new Set(masses);
    const goneLinks = new Set(links);
    this.masses = this.masses.filter((m) => !gone.has(m));
    this.links = this.links.filter((l) => !goneLinks.has(l) && !gone.has(l.a) && !gone.has(l.b));
  }

  /** Rest lengths follow the drawing: a link whose end moved gets its new length. */
  refreshRest(moved) {
    for (const l of this.links) if (moved.has(l.a) || moved.has(l.b)) l.restLength = dist(l.a, l.b);
  }

  counts() {
    let muscles = 0;
    for (const l of this.links) if (l.muscle) muscles++;
    return { masses: this.masses.length, springs: this.links.length - muscles, muscles, links: this.links.length };
  }

  /** A compact copy for the undo history (plain numbers, links by mass index). */
  snapshot() {
    const index = new Map(this.masses.map((m, i) => [m, i]));
    return {
      world: { ...this.world },
      masses: this.masses.map((m) => [m.id, m.x, m.y, m.vx, m.vy]),
      nodes: this.nodes.map((n) => ({ ...n })),
      links: this.links.map((l) => [l.id, l.muscle, index.get(l.a), index.get(l.b), l.restLength, l.amplitude, l.phase]),
    };
  }

  restore(s) {
    this.world = { ...s.world };
    this.masses = s.masses.map(([id, x, y, vx, vy]) => ({ id, x, y, vx, vy }));
    this.nodes = s.nodes.map((n) => ({ ...n }));
    this.links = s.links.map(([id, muscle, a, b, restLength, amplitude, phase]) =>
      ({ id, muscle, a: this.masses[a], b: this.masses[b], restLength, amplitude, phase }));
  }

  /** From parseModelXml's full reading (model-xml.js, `full: true`). */
  static fromParsed(p) {
    const d = new ModelDoc();
    const w = d.world;
    for (const k of Object.keys(w)) if (p.world && p.world[k] !== undefined) w[k] = p.world[k];
    d.masses = p.masses.map((m) => ({ id: m.n, x: m.x, y: m.y, vx: m.vx ?? 0, vy: m.vy ?? 0 }));
    d.nodes = (p.nodes || []).map((n) => ({ id: n.n, x: n.x, y: n.y }));
    const all = [...p.springs.map((l) => ({ ...l, muscle: false })), ...p.muscles.map((l) => ({ ...l, muscle: true }))];
    d.links = all.map((l) => ({ id: l.n, muscle: l.muscle, a: d.masses[l.a], b: d.masses[l.b],
      restLength: l.restLength, amplitude: l.muscle ? l.amplitude : 0, phase: l.muscle ? l.phase : 0 }));
    return d;
  }

  /**
   * The XML, exactly as soda::export_model writes it. Returns {xml, lines}: lines maps an element
   * key ("Mass#3", "Spring#2", "Model", "Wave#1", "world:friction") to its first line, so an error
   * "line N" from the loader finds its element.
   */
  toXml() {
    const out = [];
    const lines = new Map();
    let depth = 0;
    const line = (s) => { out.push("  ".repeat(depth) + s); };
    const open = (s) => { line(s); depth++; };
    const close = (s) => { depth--; line(s); };
    const mark = (key) => { if (!lines.has(key)) lines.set(key, out.length + 1); };
    const value = (name, type, v, key) => {
      if (key) mark(key);
      open(`<field name="${name}">`); line(`<${type}>${v}</${type}>`); close("</field>");
    };
    const dbl = (name, v, key) => value(name, "double", formatDouble(v), key);
    const str = (name, s, key) => {
      if (key) mark(key);
      open(`<field name="${name}">`); line(s ? `<string>${escapeText(s)}</string>` : "<string />"); close("</field>");
    };
    const ref = (name, id) => { open(`<field name="${name}">`); line(`<ref refid="Mass#${id}" />`); close("</field>"); };
    const obj = (id, type) => { mark(id); open(`<object id="${id}" type="${TYPE_PREFIX}${type}">`); };
    const w = this.world;
    line('<?xml version="1.0" encoding="UTF-8"?>');
    open(`<object id="ConstructorApplication#1" type="${APP_TYPE}">`);
    open('<field name="model">');
    obj("Model#1", "Model"); lines.set("Model", lines.get("Model#1"));
    value("autoReverse", "boolean", w.autoReverse ? "true" : "false", "world:autoReverse");
    str("comment", w.comment, "world:comment");
    dbl("friction", w.friction, "world:friction");
    dbl("gravity", w.gravity, "world:gravity");
    value("gravityDirection", "int", String(w.gravityDirection | 0), "world:gravityDirection");
    value("height", "int", String(w.height | 0), "world:height");
    open('<field name="metadata">');
    obj("Metadata#1", "Metadata");
    open('<field name="pairs">'); line('<list class="java.util.Vector" />'); close("</field>");
    close("</object>");
    close("</field>");
    str("name", w.name, "world:name");
    mark("nodes");
    open('<field name="nodes">');
    open('<list class="java.util.Vector">');
    for (const m of [...this.masses].sort((p, q) => p.id - q.id)) {
      obj(`Mass#${m.id}`, "Mass");
      dbl("vx", m.vx); dbl("vy", m.vy); dbl("x", m.x); dbl("y", m.y);
      close("</object>");
    }
    for (const n of [...this.nodes].sort((p, q) => p.id - q.id)) {
      obj(`Node#${n.id}`, "Node");
      dbl("x", n.x); dbl("y", n.y);
      close("</object>");
    }
    close("</list>");
    close("</field>");
    open('<field name="springs">');
    open('<list class="java.util.Vector">');
    const byId = (p, q) => p.id - q.id;
    for (const l of this.links.filter((x) => !x.muscle).sort(byId)) {
      obj(`Spring#${l.id}`, "Spring");
      ref("a", l.a.id); ref("b", l.b.id); dbl("restLength", l.restLength);
      close("</object>");
    }
    for (const l of this.links.filter((x) => x.muscle).sort(byId)) {
      obj(`Muscle#${l.id}`, "Muscle");
      ref("a", l.a.id); dbl("amplitude", l.amplitude); ref("b", l.b.id); dbl("phase", l.phase); dbl("restLength", l.restLength);
      close("</object>");
    }
    close("</list>");
    close("</field>");
    dbl("springyness", w.springyness, "world:springyness");
    dbl("surfaceFriction", w.surfaceFriction, "world:surfaceFriction");
    dbl("surfaceReflection", w.surfaceReflection, "world:surfaceReflection");
    open('<field name="wave">');
    obj("Wave#1", "Wave");
    dbl("amplitude", w.waveAmplitude, "world:waveAmplitude");
    str("direction", w.waveDirection, "world:waveDirection");
    dbl("phase", w.wavePhase, "world:wavePhase");
    dbl("speed", w.waveSpeed, "world:waveSpeed");
    close("</object>");
    close("</field>");
    value("width", "int", String(w.width | 0), "world:width");
    close("</object>");
    close("</field>");
    close("</object>");
    return { xml: out.join("\n") + "\n", lines };
  }
}

const APP_TYPE = "com.sodaplay.soda.constructor2.ConstructorApplication";
const TYPE_PREFIX = "com.sodaplay.soda.constructor2.model.";

export function dist(a, b) { return Math.hypot(a.x - b.x, a.y - b.y); }

/**
 * A double as std::to_chars writes it (the shortest text that reads back as the same double,
 * fixed or scientific, whichever is shorter, fixed on a tie; exponent with a sign and at least two
 * digits), then ".0" when it has no point or exponent, as soda's format_double does.
 */
export function formatDouble(v) {
  let s;
  if (Number.isNaN(v)) s = "nan";
  else if (!Number.isFinite(v)) s = v > 0 ? "inf" : "-inf";
  else if (v === 0) s = Object.is(v, -0) ? "-0" : "0";
  else {
    const neg = v < 0;
    const [mant, expText] = Math.abs(v).toExponential().split("e");
    const digits = mant.replace(".", "");
    const e = Number(expText);
    const sci = digits[0] + (digits.length > 1 ? "." + digits.slice(1) : "") + "e" + (e < 0 ? "-" : "+") + String(Math.abs(e)).padStart(2, "0");
    let fixed;
    if (e >= 0) fixed = digits.length <= e + 1 ? digits + "0".repeat(e + 1 - digits.length) : digits.slice(0, e + 1) + "." + digits.slice(e + 1);
    else fixed = "0." + "0".repeat(-e - 1) + digits;
    s = (neg ? "-" : "") + (fixed.length <= sci.length ? fixed : sci);
  }
  if (!/[.en]/.test(s)) s += ".0";
  return s;
}

/** Text as soda's exporter escapes it (a leading blank and every CR as a character reference). */
export function escapeText(s) {
  let out = "";
  for (let i = 0; i < s.length; i++) {
    const c = s[i];
    if (c === "&") out += "&amp;";
    else if (c === "<") out += "&lt;";
    else if (c === ">") out += "&gt;";
    else if (c === '"') out += "&quot;";
    else if (c === "\r") out += "&#13;";
    else if ((c === " " || c === "\t" || c === "\n") && i === 0) out += `&#${c.charCodeAt(0)};`;
    else out += c;
  }
  return out;
}
