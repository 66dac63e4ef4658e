// The REST API (docs/openapi.yaml) and the account token kept in localStorage.

const TOKEN_KEY = "sodasumo.token";
const NAME_KEY = "sodasumo.account";

export class ApiError extends Error {
  constructor(status, body, fallback) {
    const e = (body && body.error) || {};
    super(e.message || fallback || `HTTP ${status}`);
    this.name = "ApiError";
    this.status = status;
    this.code = e.code || `http_${status}`;
    this.where = e.where || null;
    this.existingId = e.existing_id ?? null;
    this.retryAfter = e.retry_after ?? null;
    this.body = body;
  }
}

export const account = {
  get token() { try { return localStorage.getItem(TOKEN_KEY); } catch { return null; } },
  get name() { try { return localStorage.getItem(NAME_KEY); } catch { return null; } },
  save(name, token) {
    localStorage.setItem(TOKEN_KEY, token);
    localStorage.setItem(NAME_KEY, name);
  },
  forget() { localStorage.removeItem(TOKEN_KEY); localStorage.removeItem(NAME_KEY); },
};

/**
 * request("/api/ladder?limit=5") -> parsed JSON. Options: method, json (a body to send as JSON),
 * body + type (raw body and its Content-Type), auth (send the bearer token), as ("json" | "text" |
 * "arraybuffer"), signal. Throws ApiError with the server's error code, message and where.
 */
export async function request(path, opts = {}) {
  const headers = { Accept: opts.as === "arraybuffer" ? "*/*" : "application/json" };
  let body = opts.body;
  if (opts.json !== undefined) { body = JSON.stringify(opts.json); headers["Content-Type"] = "application/json"; }
  else if (opts.type) headers["Content-Type"] = opts.type;
  if (opts.auth) {
    const t = account.token;
    if (t) headers.Authorization = `Bearer ${t}`;
  }
  const res = await fetch(path, { method: opts.method || (body !== undefined ? "POST" : "GET"), headers, body, signal: opts.signal });
  if (!res.ok) {
    let parsed = null;
    try { parsed = await res.json(); } catch { /* not JSON */ }
    throw new ApiError(res.status, parsed, `${res.status} ${res.statusText}`);
  }
  if (opts.as === "arraybuffer") return res.arrayBuffer();
  if (opts.as === "text") return res.text();
  if (res.status === 204) return null;
  return res.json();
}

export const api = {
  ladder: (offset = 0, limit = 50, q = "") => request(`/api/ladder?offset=${offset}&limit=${limit}${q ? `&q=${encodeURIComponent(q)}` : ""}`),
  matrix: (top = 16) => request(`/api/ladder/matrix?top=${top}`),
  model: (id) => request(`/api/models/${id}`),
  facts: (id) => request(`/api/models/${id}/facts`),
  modelXml: (id) => request(`/api/models/${id}/xml`, { as: "text" }),
  models: (offset = 0, limit = 200) => request(`/api/models?offset=${offset}&limit=${limit}`),
  bout: (id) => request(`/api/bouts/${id}`),
  bouts: (params = {}) => request(`/api/bouts?${new URLSearchParams(params)}`),
  replay: (id) => request(`/api/bouts/${id}/replay`, { as: "arraybuffer" }),
  register: (name) => request("/api/accounts", { json: { name } }),
  me: () => request("/api/accounts/me", { auth: true }),
  upload: (xml, name) => request(`/api/models${name ? `?name=${encodeURIComponent(name)}` : ""}`,
    { method: "POST", body: xml, type: "application/xml", auth: true }),
  challenge: (spec) => request("/api/bouts", { json: spec, auth: true }),
  leagues: () => request("/api/leagues"),
  league: (id) => request(`/api/leagues/${id}`),
};

/** ws://host/path for a path on this server. */
export function wsUrl(path) {
  const u = new URL(path, location.href);
  u.protocol = u.protocol === "https:" ? "wss:" : "ws:";
  return u.toString();
}
