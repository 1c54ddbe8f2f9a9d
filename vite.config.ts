import { resolve } from "node:path";
import { defineConfig } from "vite";
import { lessonPages } from "./build/lesson-pages.ts";
import { liveFormulas } from "./build/live-formulas.ts";

// base "./" makes every URL in the build relative, so the site works from any sub-path
// (a course server's /course/quaternions/) and from a plain static file server.
export default defineConfig({
  base: "./",
  plugins: [lessonPages(), liveFormulas()],
  build: {
    target: "es2022",
    // Fonts stay files: an inlined data: font would need font-src data: in the CSP.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf)$/.test(file) ? false : undefined),
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, "index.html"),
        embed: resolve(import.meta.dirname, "embed.html"),
      },
    },
  },
});
