import { resolve } from "node:path";
import { defineConfig } from "vite";
import { katexStylesheet } from "./build/katex-stylesheet.ts";
import { lessonPages } from "./build/lesson-pages.ts";
import { liveFormulas } from "./build/live-formulas.ts";

// base "./" makes every URL in the build relative, so the site works from any sub-path
// (a course server's /course/quaternions/) and from a plain static file server.
export default defineConfig({
  base: "./",
  plugins: [lessonPages(), liveFormulas(), katexStylesheet()],
  build: {
    target: "es2022",
    // Fonts stay files: an inlined data: font would need font-src data: in the CSP.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf)$/.test(file) ? false : undefined),
    // Every browser the site supports has <link rel="modulepreload">.
    modulePreload: { polyfill: false },
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, "index.html"),
        pl: resolve(import.meta.dirname, "pl/index.html"),
        en: resolve(import.meta.dirname, "en/index.html"),
        embed: resolve(import.meta.dirname, "embed.html"),
        worksheet: resolve(import.meta.dirname, "worksheet.html"),
      },
      output: {
        // Two shared chunks instead of a dozen small ones: an embed loaded 17 to 20 files, and
        // each file compresses on its own, so the split cost 3 to 4 kB of gzip per figure.
        // Nothing in `figure` or `shared` is in the lesson's first view (its entry, the
        // registry, dom.ts and lang.ts), and only what a figure needs is matched: not the lazy
        // parts (the composition's timing), nor the reader of typed quaternions, which only
        // the figures with a quaternion field load, nor KaTeX.
        codeSplitting: {
          includeDependenciesRecursively: false,
          groups: [
            {
              name: "figure",
              test: /node_modules\/three\/build\/|src\/scenes\/three\/(?!split-views|drag)|src\/scenes\/(live-tex|palette|text\/common)\.ts/,
              priority: 2,
            },
            // The first view's chunks as they would be without the reader's own chunk, which
            // imports lang.ts and, loaded by the URL layer, needs the preload helper: otherwise
            // both become chunks of their own, two more files before the first text. The theme
            // and dom.ts, which the lesson, the embed and the worksheet load first too, join
            // `choice`: each file compresses on its own, so three small ones cost more than one.
            { name: "choice", test: /src\/ui\/(choice|theme|dom)\.ts|src\/i18n\/lang\.ts/, priority: 3 },
            { name: "mount", test: /src\/scenes\/(mount|registry)\.ts|vite\/preload-helper/, priority: 3 },
            // The conversions between forms and their fields, which only `convert`, `interpolation`
            // and the exercises beyond the lecture use: one file for them rather than three.
            {
              name: "forms",
              test: /src\/math\/(euler-angles|rotation-matrix)\.ts|src\/ui\/rotation-fields\.ts/,
              priority: 1,
            },
            {
              name: "shared",
              test: /src\/math\/(?!engines|euler-angles|rotation-matrix|parse)|src\/input\/(domain|rotation|load-reader)\.ts|src\/url\/(links|scene-params)\.ts|src\/embed\/protocol\.ts|src\/ui\/(controls|math-boxes)\.ts|src\/i18n\/describe|src\/lazy\.ts|src\/scenes\/(titles|axis-angle|rotation-state)\.ts/,
              priority: 1,
            },
          ],
        },
      },
    },
  },
});
