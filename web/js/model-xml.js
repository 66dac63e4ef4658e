// Reads a SodaConstructor v2 model (docs/models.md) with DOMParser, for drawing and for showing its
// parameters. The server is the judge of validity; this reader is lenient and only needs what it
// draws: masses (sorted by id, as the engine orders them), springs and muscles as mass indices.

function idNumber(id, prefix) {
  const m = id && id.startsWith(prefix) ? /^\w+#(\d+)$/.exec(id) : null;
  return m ? Number(m[1]) : null;
}

/** The direct child <field name=...> of an element. */
function field(el, name) {
  for (const c of el.children) if (c.tagName === "field" && c.getAttribute("name") === name) return c;
  return null;
}

function num(el, name, fallback = NaN) {
  const f = el && field(el, name);
  if (!f) return fallback;
  const v = f.firstElementChild;
  if (!v) return fallback;
  const x = Number(v.textContent.trim());
  return Number.isFinite(x) ? x : fallback;
}

function str(el, name) {
  const f = el && field(el, name);
  const v = f && f.firstElementChild;
  return v ? v.textContent : "";
}

function ref(el, name) {
  const f = field(el, name);
  const r = f && f.querySelector("ref");
  return r ? r.getAttribute("refid") : null;
}

export function parseModelXml(text) {
  const doc = new DOMParser().parseFromString(text, "application/xml");
  const err = doc.querySelector("parsererror");
  if (err) throw new Error("not well-formed XML");
  const modelEl = [...doc.getElementsByTagName("object")].find((o) => (o.getAttribute("id") || "").startsWith("Model#"));
  if (!modelEl) throw new Error("not a SodaConstructor model");
  const masses = [], links = [], nodes = [];
  for (const o of doc.getElementsByTagName("object")) {
    const id = o.getAttribute("id") || "";
    let n;
    if ((n = idNumber(id, "Mass#")) !== null) {
      masses.push({ id, n, x: num(o, "x", 0), y: num(o, "y", 0), vx: num(o, "vx", 0), vy: num(o, "vy", 0) });
    } else if ((n = idNumber(id, "Node#")) !== null) {
      nodes.push({ id, n, x: num(o, "x", 0), y: num(o, "y", 0) });
    } else if ((n = idNumber(id, "Spring#")) !== null || (n = idNumber(id, "Muscle#")) !== null) {
      const muscle = id.startsWith("Muscle#");
      links.push({ id, n, muscle, a: ref(o, "a"), b: ref(o, "b"), restLength: num(o, "restLength"),
        amplitude: muscle ? num(o, "amplitude") : 0, phase: muscle ? num(o, "phase") : 0 });
    }
  }
  masses.sort((p, q) => p.n - q.n);
  const index = new Map(masses.map((m, i) => [m.id, i]));
  const springs = [], muscles = [];
  links.sort((p, q) => p.n - q.n);
  for (const l of links) {
    const a = index.get(l.a), b = index.get(l.b);
    if (a === undefined || b === undefined) continue;
    (l.muscle ? muscles : springs).push({ n: l.n, a, b, restLength: l.restLength, amplitude: l.amplitude, phase: l.phase });
  }
  const waveObj = field(modelEl, "wave")?.firstElementChild || null;
  const int = (name, fallback) => { const v = num(modelEl, name, fallback); return Number.isFinite(v) ? Math.trunc(v) : fallback; };
  const bool = field(modelEl, "autoReverse")?.firstElementChild?.textContent.trim();
  // Every field the C++ loader reads, with its defaults, for the editor (js/editor/doc.js).
  const world = {
    name: str(modelEl, "name"), comment: str(modelEl, "comment"),
    friction: num(modelEl, "friction", 0.05), gravity: num(modelEl, "gravity", 0.1), springyness: num(modelEl, "springyness", 0.3),
    surfaceFriction: num(modelEl, "surfaceFriction", 0.1), surfaceReflection: num(modelEl, "surfaceReflection", -0.75),
    waveAmplitude: num(waveObj, "amplitude", 0.5), wavePhase: num(waveObj, "phase", 0), waveSpeed: num(waveObj, "speed", 0.02),
    waveDirection: str(waveObj, "direction"),
    autoReverse: bool === undefined ? true : bool === "true" || bool === "1",
    gravityDirection: int("gravityDirection", 1), width: int("width", 0), height: int("height", 0),
  };
  return {
    world, nodes,
    name: str(modelEl, "name"),
    comment: str(modelEl, "comment"),
    friction: num(modelEl, "friction"),
    gravity: num(modelEl, "gravity"),
    springyness: num(modelEl, "springyness"),
    wave: {
      amplitude: num(waveObj, "amplitude"),
      phase: num(waveObj, "phase"),
      speed: num(waveObj, "speed"),
      direction: str(waveObj, "direction"),
    },
    masses, springs, muscles,
  };
}

export function bounds(model) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const m of model.masses) {
    if (m.x < x0) x0 = m.x; if (m.x > x1) x1 = m.x;
    if (m.y < y0) y0 = m.y; if (m.y > y1) y1 = m.y;
  }
  if (!isFinite(x0)) return { x0: 0, y0: 0, x1: 1, y1: 1 };
  return { x0, y0, x1, y1 };
}
