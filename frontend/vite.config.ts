import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";

const here = fileURLToPath(new URL(".", import.meta.url));

type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

/** Every mode's create-request schema (the body of POST /api/sessions, by its discriminator),
 *  $refs inlined: what the start forms are built from. Only these few schemas go into the
 *  bundle, not the whole OpenAPI document. */
function sessionCreateSchemas(): Record<string, Json> {
  const doc = JSON.parse(readFileSync(new URL("./src/api/openapi.json", import.meta.url), "utf8"));
  const schemas = doc.components.schemas as Record<string, Json>;
  const inline = (v: Json): Json => {
    if (Array.isArray(v)) return v.map(inline);
    if (v === null || typeof v !== "object") return v;
    if (typeof v.$ref === "string") return inline(schemas[v.$ref.split("/").pop() as string]);
    return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, inline(x)]));
  };
  const body = doc.paths["/api/sessions"].post.requestBody.content["application/json"].schema;
  const mapping = body.discriminator.mapping as Record<string, string>;
  return Object.fromEntries(Object.entries(mapping).map(([mode, ref]) => [mode, inline({ $ref: ref })]));
}

export default defineConfig({
  root: here,
  base: "/",
  define: { __SESSION_CREATE_SCHEMAS__: JSON.stringify(sessionCreateSchemas()) },
  build: {
    outDir: fileURLToPath(new URL("../backend/swarmatlas/static", import.meta.url)),
    emptyOutDir: true,
  },
  server: {
    proxy: { "/api": { target: "http://127.0.0.1:8000", ws: true } },
  },
  test: {
    root: here,
    include: ["src/**/*.test.ts"],
    environment: "node",
  },
});
