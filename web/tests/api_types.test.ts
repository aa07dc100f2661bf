import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
// @ts-expect-error: a plain ES module script, without type declarations
import { generateApiTypes, typesFile } from "../scripts/gen_api_types.mjs";

describe("the dashboard's REST types", () => {
  it("are what openapi-typescript writes from server/openapi.json today (npm run gen:api)", async () => {
    expect(readFileSync(typesFile, "utf8")).toBe(await generateApiTypes({ silent: true }));
  });
});
