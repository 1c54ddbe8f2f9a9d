import { defineConfig } from "vite";

// The benchmark's own build, independent of the site's config and plugins: bundle the bench
// (and the TypeScript module it measures) for Node 20, which cannot run .ts files itself.
// three.js and gl-matrix stay external and load from node_modules as published.
export default defineConfig({
  publicDir: false,
  logLevel: "warn",
  build: {
    ssr: "bench/quaternion.bench.ts",
    outDir: "node_modules/.cache/bench",
    emptyOutDir: true,
    target: "node20",
    minify: false,
  },
});
