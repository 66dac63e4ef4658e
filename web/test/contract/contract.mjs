// Checks recorded exchanges (see record.mjs and tests/server/contract_recorder.cpp) against
// docs/openapi.yaml: each request is matched to its templated route, its status must be one the
// route documents, a JSON answer must match that status's schema, and a JSON request body the
// server accepted (2xx) must match the route's request schema. WebSocket text messages must match
// components/schemas/LiveMessage. The OpenAPI 3.0 schemas are translated to JSON Schema
// (`nullable` becomes a null type) and compiled by ajv with its string formats.

import SwaggerParser from "@apidevtools/swagger-parser";
import Ajv from "ajv";
import addFormats from "ajv-formats";

const METHODS = ["get", "put", "post", "delete", "patch", "head", "options"];
// OpenAPI-only keywords that JSON Schema does not know.
const OPENAPI_ONLY = new Set(["nullable", "discriminator", "example", "xml", "externalDocs", "deprecated"]);

/** An OpenAPI 3.0 schema object (dereferenced) as a JSON Schema; shared sub-schemas once. */
function toJsonSchema(schema, memo = new Map()) {
  if (Array.isArray(schema)) return schema.map((s) => toJsonSchema(s, memo));
  if (schema === null || typeof schema !== "object") return schema;
  if (memo.has(schema)) return memo.get(schema);
  const out = {};
  memo.set(schema, out);
  for (const [k, v] of Object.entries(schema)) {
    if (OPENAPI_ONLY.has(k)) continue;
    if (k === "properties") out.properties = Object.fromEntries(Object.entries(v).map(([n, s]) => [n, toJsonSchema(s, memo)]));
    else if (k === "enum" || k === "required" || k === "default") out[k] = v;
    else out[k] = toJsonSchema(v, memo);
  }
  if (schema.nullable === true && typeof schema.type === "string") out.type = [schema.type, "null"];
  return out;
}

const mediaType = (header) => (header || "").split(";")[0].trim().toLowerCase();
const isJson = (type) => type === "application/json" || type.endsWith("+json");

/** A route template as a matcher; literal segments rank above captures ("/api/models/validate" beats "/{id}"). */
function compileTemplate(template) {
  const parts = template.split("/");
  const regex = new RegExp("^" + parts.map((p) => (/^\{[^}]+\}$/.test(p) ? "[^/]+" : p.replace(/[.*+?^${}()|[\]\\]/g, "\\$&"))).join("/") + "$");
  return { template, regex, literals: parts.filter((p) => p && !p.startsWith("{")).length };
}

export async function loadContract(file) {
  const api = await SwaggerParser.dereference(file);
  const ajv = new Ajv({ allErrors: true, strict: false });
  addFormats(ajv);
  const memo = new Map();
  const compile = (schema) => ajv.compile(toJsonSchema(schema, memo));
  const routes = [];   // {template, regex, literals, operations: {GET: {responses, request}}}
  const documented = [];   // "GET /path 200"
  for (const [template, item] of Object.entries(api.paths)) {
    const route = { ...compileTemplate(template), operations: {} };
    for (const m of METHODS) {
      const op = item[m];
      if (!op) continue;
      const responses = {};
      for (const [status, res] of Object.entries(op.responses || {})) {
        const content = {};
        for (const [type, media] of Object.entries(res.content || {})) {
          content[type] = media.schema ? compile(media.schema) : null;
        }
        responses[status] = { content, hasContent: Object.keys(content).length > 0 };
        documented.push(`${m.toUpperCase()} ${template} ${status}`);
      }
      const json = op.requestBody?.content?.["application/json"]?.schema;
      route.operations[m.toUpperCase()] = { responses, request: json ? compile(json) : null };
    }
    routes.push(route);
  }
  routes.sort((a, b) => b.literals - a.literals);
  const error = compile(api.components.schemas.Error);
  // A live message is checked against the one schema its `type` names (the discriminator), so a
  // failure says what is wrong with it rather than why it is none of the six.
  const live = new Map(api.components.schemas.LiveMessage.oneOf.map((s) => [s.properties.type.enum[0], compile(s)]));
  const liveTypes = [...live.keys()];
  return { api, routes, documented, error, live, liveTypes };
}

const describe = (validate) => ajvErrors(validate.errors);
function ajvErrors(errors) {
  return (errors || []).slice(0, 5).map((e) => `${e.instancePath || "/"} ${e.message}${e.params?.additionalProperty ? ` (${e.params.additionalProperty})` : ""}`).join("; ");
}

/** Whether `target` is the API's at all: the web client's static files are not in the contract. */
export function isApiTarget(pathname) {
  return pathname.startsWith("/api/") || pathname === "/healthz" || pathname === "/metrics";
}

/**
 * Checks one recorded exchange. Returns {key, problems[]}: `key` is "METHOD /template STATUS"
 * (or null when the request names no route), problems are plain sentences.
 */
export function checkExchange(contract, ex) {
  if (ex.kind === "ws") return checkWs(contract, ex);
  const problems = [];
  const pathname = ex.target.split("?")[0];
  const route = contract.routes.find((r) => r.regex.test(pathname));
  const method = ex.method === "HEAD" ? "GET" : ex.method;
  const op = route?.operations[method];
  const type = mediaType(ex.response_type);
  const body = ex.response ?? "";
  const truncated = ex.response_size !== undefined;
  if (!op) {
    // No such route (404) or not this method (405): the generic JSON error, and nothing else.
    const expected = route ? [405, 404] : [404, 400, 413, 431, 429, 503];
    if (!expected.includes(ex.status)) problems.push(`${ex.method} ${pathname} has no documented route, yet answered ${ex.status}`);
    if (ex.method !== "HEAD") checkJson(contract.error, type, body, truncated, problems);
    return { key: null, problems };
  }
  const key = `${method} ${route.template} ${ex.status}`;
  const res = op.responses[String(ex.status)] || op.responses.default;
  if (!res) {
    problems.push(`${ex.method} ${route.template} answered ${ex.status}, which docs/openapi.yaml does not list`);
    return { key, problems };
  }
  if (res.hasContent && ex.method !== "HEAD") {
    if (!(type in res.content)) {
      problems.push(`${key}: content type ${ex.response_type || "(none)"}, documented ${Object.keys(res.content).join(", ")}`);
    } else if (isJson(type)) {
      checkJson(res.content[type], type, body, truncated, problems);
    }
  }
  if (op.request && ex.status >= 200 && ex.status < 300 && ex.request_size === undefined && ex.request) {
    let sent;
    try { sent = JSON.parse(ex.request); } catch { problems.push(`${key}: the server accepted a request body that is not JSON`); }
    if (sent !== undefined && !op.request(sent)) problems.push(`${key}: the request body the server accepted does not match its schema: ${describe(op.request)}`);
  }
  return { key, problems: problems.map((p) => (p.startsWith(key) ? p : `${key}: ${p}`)) };
}

function checkJson(validate, type, body, truncated, problems) {
  if (!isJson(type)) { problems.push(`the answer is ${type || "untyped"}, not JSON`); return; }
  if (truncated) return;   // too large to record; its shape is checked on smaller answers
  let value;
  try { value = JSON.parse(body); } catch { problems.push("the answer is not valid JSON"); return; }
  if (validate && !validate(value)) problems.push(`the answer does not match its schema: ${describe(validate)}`);
}

function checkWs(contract, ex) {
  const problems = [];
  let value;
  try { value = JSON.parse(ex.message); } catch { return { key: "WS (not JSON)", problems: ["a WebSocket text message is not JSON"] }; }
  const key = `WS ${value?.type}`;
  const validate = contract.live.get(value?.type);
  if (!validate) problems.push(`${key} on ${ex.target}: LiveMessage has no type "${value?.type}"`);
  else if (!validate(value)) problems.push(`${key} on ${ex.target}: does not match its schema: ${describe(validate)}`);
  return { key, problems };
}
