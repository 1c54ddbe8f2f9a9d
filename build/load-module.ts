/**
 * Loads a source module (TypeScript, with its imports) at build time through Vite's module
 * runner, so the build plugins render with the site's own code, and the dev server sees edits
 * without a restart. A stylesheet a module imports is for the browser: here it is empty.
 */
import { type Plugin, runnerImport } from "vite";

const NO_STYLESHEET = "\0kwaterniony:no-stylesheet";

const withoutStylesheets: Plugin = {
  name: "kwaterniony:without-stylesheets",
  enforce: "pre",
  resolveId: (source) => (/\.css($|\?)/.test(source) ? NO_STYLESHEET : undefined),
  load: (id) => (id === NO_STYLESHEET ? "export {};" : undefined),
};

export async function loadModule<T>(file: string): Promise<T> {
  const { module } = await runnerImport<T>(file, {
    configFile: false,
    logLevel: "error",
    plugins: [withoutStylesheets],
  });
  return module;
}
