import { defineConfig } from "vite";

// `npm run bench:page`, like `npm run bench`: bundle the TypeScript runner for Node 20, then
// run it with node. Vite and playwright-core stay external and load from node_modules.
export default defineConfig({
  publicDir: false,
  logLevel: "warn",
  build: {
    ssr: "bench/page/run.ts",
    outDir: "node_modules/.cache/bench-page",
    emptyOutDir: true,
    target: "node20",
    minify: false,
  },
});
