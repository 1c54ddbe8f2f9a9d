/**
 * `import html from "./formulas/NAME.ts?prerendered"` gives the module's live-formula
 * templates (src/scenes/live-tex.ts) as HTML rendered by KaTeX now, at build time, so the
 * figures fill in numbers without shipping KaTeX to the browser.
 *
 * Like build/lesson-pages.ts, the modules are loaded through Vite's module runner, and the
 * dev server re-renders a template module when it changes.
 */
import { resolve } from "node:path";
import { type Plugin, runnerImport } from "vite";
import type { LiveTemplate } from "../src/scenes/live-tex";

type Formulas = typeof import("../src/lesson/formulas");

const SUFFIX = "?prerendered";
const FORMULAS = resolve(import.meta.dirname, "../src/lesson/formulas.ts");

async function load<T>(file: string): Promise<T> {
  const { module } = await runnerImport<T>(file, { configFile: false, logLevel: "error" });
  return module;
}

/** Every template of `file`'s default export, rendered: { key: html }. */
export async function prerender(file: string): Promise<Record<string, string>> {
  const [{ default: templates }, { templateToHtml }] = await Promise.all([
    load<{ default: Record<string, LiveTemplate> }>(file),
    load<Formulas>(FORMULAS),
  ]);
  return Object.fromEntries(
    Object.entries(templates).map(([key, template]) => [key, templateToHtml(template.tex, template.display)]),
  );
}

export function liveFormulas(): Plugin {
  return {
    name: "kwaterniony:live-formulas",
    async load(id) {
      if (!id.endsWith(SUFFIX)) return null;
      const file = id.slice(0, -SUFFIX.length);
      this.addWatchFile(file);
      return `export default ${JSON.stringify(await prerender(file))};`;
    },
  };
}
