/**
 * `import html from "./formulas/NAME.ts?prerendered"` gives the module's live-formula
 * templates (src/scenes/live-tex.ts) as HTML rendered by KaTeX now, at build time, so the
 * figures fill in numbers without shipping KaTeX to the browser.
 *
 * Like build/lesson-pages.ts, the modules are loaded through Vite's module runner, and the
 * dev server re-renders a template module when it changes.
 */
import { resolve } from "node:path";
import type { Plugin } from "vite";
import type { LiveTemplate } from "../src/scenes/live-tex";
import { loadModule } from "./load-module.ts";

type Formulas = typeof import("../src/ui/tex");

const SUFFIX = "?prerendered";
const FORMULAS = resolve(import.meta.dirname, "../src/ui/tex.ts");

/** Every template of `file`'s default export, rendered: { key: html }. */
async function prerender(file: string, formulas: Promise<Formulas>): Promise<Record<string, string>> {
  const [{ default: templates }, { templateToHtml }] = await Promise.all([
    loadModule<{ default: Record<string, LiveTemplate> }>(file),
    formulas,
  ]);
  return Object.fromEntries(
    Object.entries(templates).map(([key, template]) => [key, templateToHtml(template.tex, template.display)]),
  );
}

export function liveFormulas(): Plugin {
  // The KaTeX wrapper is loaded once per build for all the figures' templates, and again
  // when it changes under the dev server.
  let formulas: Promise<Formulas> | undefined;
  return {
    name: "kwaterniony:live-formulas",
    buildStart() {
      formulas = undefined;
    },
    watchChange(id) {
      if (id === FORMULAS) formulas = undefined;
    },
    async load(id) {
      if (!id.endsWith(SUFFIX)) return null;
      const file = id.slice(0, -SUFFIX.length);
      this.addWatchFile(file);
      this.addWatchFile(FORMULAS);
      formulas ??= loadModule<Formulas>(FORMULAS);
      return `export default ${JSON.stringify(await prerender(file, formulas))};`;
    },
  };
}
