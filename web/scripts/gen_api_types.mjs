// Writes src/api_types.gen.ts, the dashboard's REST types, from the server's OpenAPI document
// (server/openapi.json) with openapi-typescript. `--check` only compares (tests/api_types.test.ts
// does the same), so the types cannot drift from the contract.
import { readFileSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import openapiTS, { astToString } from "openapi-typescript";

const here = (p) => fileURLToPath(new URL(p, import.meta.url));
export const typesFile = here("../src/api_types.gen.ts");

// silent: openapi-typescript warns that POST /api/v1/tasks's discriminator (kind) maps to
// ExperimentTaskRequest, itself a oneOf (by experiment name); the types it writes are right.
export async function generateApiTypes({ silent = false } = {}) {
  const spec = JSON.parse(readFileSync(here("../../server/openapi.json"), "utf8"));
  const ast = await openapiTS(spec, { emptyObjectsUnknown: true, silent });
  return "// Generated from server/openapi.json by scripts/gen_api_types.mjs (npm run gen:api). Do not edit.\n" + astToString(ast);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const text = await generateApiTypes();
  if (process.argv.includes("--check")) {
    if (readFileSync(typesFile, "utf8") !== text) {
      console.error("src/api_types.gen.ts differs from server/openapi.json: run npm run gen:api");
      process.exit(1);
    }
  } else {
    writeFileSync(typesFile, text);
  }
}
