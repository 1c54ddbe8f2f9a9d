import { resolve } from "node:path";
import { defineConfig } from "vite";

// The bare three.js baseline page, built with the site's settings (target, base "./",
// default minification) so that its gzip JS compares fairly with an embed page's. The bench
// (./build.ts) gives the output folder.
export default defineConfig({
  root: import.meta.dirname,
  base: "./",
  publicDir: false,
  logLevel: "warn",
  build: {
    target: "es2022",
    rolldownOptions: { input: { bare: resolve(import.meta.dirname, "bare-three.html") } },
  },
});
