import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";

const here = fileURLToPath(new URL(".", import.meta.url));

export default defineConfig({
  root: here,
  base: "/",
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
