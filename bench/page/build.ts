/**
 * Builds what the bench serves, never touching dist/ (the browser tests serve that at the
 * same time): the production site with its own config into SITE_DIR, then the bare three.js
 * baseline page (./bare.config.ts) into a folder inside it, so one server serves both from
 * one origin.
 */
import { resolve } from "node:path";
import { build } from "vite";

export const SITE_DIR = resolve("node_modules/.cache/bench-site");
/** The baseline's folder inside SITE_DIR: `${origin}/${BARE_PATH}`. */
export const BARE_PATH = "bench-bare/bare-three.html";

export async function buildAll(): Promise<void> {
  // The site's config is loaded as `vite build` loads it; the notice about a future config
  // loader is for whoever edits that config, not part of this measurement's output.
  process.env.VITE_CONFIG_NATIVE_IGNORE_WARNING ??= "true";
  await build({
    configFile: resolve("vite.config.ts"),
    // `npm run build` shows the build's warnings; here they would only bury the measurement.
    logLevel: "error",
    build: { outDir: SITE_DIR, emptyOutDir: true, chunkSizeWarningLimit: 1000 },
  });
  await build({
    configFile: resolve("bench/page/bare.config.ts"),
    build: { outDir: resolve(SITE_DIR, "bench-bare"), emptyOutDir: true, chunkSizeWarningLimit: 1000 },
  });
}
