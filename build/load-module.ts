/**
 * Loads a source module (TypeScript, with its imports) at build time through Vite's module
 * runner, so the build plugins render with the site's own code, and the dev server sees edits
 * without a restart.
 */
import { runnerImport } from "vite";

export async function loadModule<T>(file: string): Promise<T> {
  const { module } = await runnerImport<T>(file, { configFile: false, logLevel: "error" });
  return module;
}
