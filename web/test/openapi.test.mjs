// docs/openapi.yaml is valid OpenAPI under two independent validators, as a client author would
// check it: @apidevtools/swagger-parser (the OpenAPI JSON Schema plus its own rules, with every
// $ref resolved) and @seriousme/openapi-schema-validator (the official schemas, on ajv). And no
// plain YAML scalar in it hides a comma or colon that a flow mapping would split.

import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import path from "node:path";
import SwaggerParser from "@apidevtools/swagger-parser";
import { Validator } from "@seriousme/openapi-schema-validator";
import { REPO } from "./helpers.mjs";

const DOC = path.join(REPO, "docs/openapi.yaml");

test("swagger-parser validates docs/openapi.yaml", async () => {
  const api = await SwaggerParser.validate(DOC);
  assert.match(api.openapi, /^3\.0\./);
});

test("openapi-schema-validator validates docs/openapi.yaml", async () => {
  const validator = new Validator();
  const res = await validator.validate(DOC);
  assert.equal(res.valid, true, JSON.stringify(res.errors, null, 2));
});

test("every summary and description with a comma or colon is quoted or a block", () => {
  const bad = readFileSync(DOC, "utf8").split("\n")
    .map((line, i) => [i + 1, line])
    .filter(([, line]) => /(^|[\s{,])(summary|description): [^"'>|\s]/.test(line))
    .filter(([, line]) => /(summary|description): [^"'>|]((?!, [a-z_]+: ).)*?[,:]/.test(line.replace(/\}\s*$/, "")))
    .map(([n, line]) => `${n}: ${line.trim()}`);
  assert.deepEqual(bad, []);
});
