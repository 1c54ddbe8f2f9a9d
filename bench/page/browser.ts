/**
 * Chromium for the bench, as the browser tests use it: Debian's binary (CHROMIUM_PATH
 * overrides), SwiftShader for WebGL on the CPU, a fresh context per page load (so nothing is
 * cached between loads) and the probe from ./probes.ts in every page.
 */
import { type Browser, type BrowserContext, chromium, type Page } from "playwright-core";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "../../tests/browser/chromium.mjs";
import { installProbe } from "./probes";

/**
 * For frame times: the compositor in software, drawing only the part of the window that
 * changed, as a compositor on a real GPU effectively costs. Without it, this GPU-less
 * machine composites on SwiftShader and redraws the whole window on the CPU every frame, so
 * every frame pays for the static text and controls around a figure (measured: a third of the
 * slerp page's frame), a cost the bare page, with nothing around its canvas, escapes. WebGL
 * still draws on SwiftShader either way.
 */
export const FRAME_TIME_ARGS = ["--disable-gpu-compositing"];

export const VIEWPORT = { width: 1280, height: 900 };

/** A weak mobile connection: 1.6 Mbit/s down, 750 kbit/s up, 150 ms round trip. */
export const WEAK_NETWORK = { latency: 150, download: 1.6e6 / 8, upload: 750e3 / 8 };

export function launch(extraArgs: string[] = []): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: [...CHROMIUM_ARGS, ...extraArgs] });
}

export interface OpenOptions {
  reducedMotion?: "reduce" | "no-preference";
  weakNetwork?: boolean;
  viewport?: { width: number; height: number };
}

export type Library = "three.js" | "KaTeX";

/**
 * How a chunk is recognised: three.js marks the page with window.__THREE__ (three.core.js);
 * KaTeX's parser names itself in its error messages. Minification keeps both strings.
 */
const MARKERS: [Library, string][] = [
  ["three.js", "__THREE__"],
  ["KaTeX", "KaTeX parse error"],
];

export interface OpenPage {
  context: BrowserContext;
  page: Page;
  /** Problems the page reported (console errors, uncaught exceptions, failed requests). */
  problems: string[];
  /** Resolves to the URL of every JavaScript response that holds three.js or KaTeX, and which. */
  libraries(): Promise<Map<string, Library>>;
  close(): Promise<void>;
}

/** A new context and page, with the probe installed, not yet navigated. */
export async function openPage(browser: Browser, options: OpenOptions = {}): Promise<OpenPage> {
  const context = await browser.newContext({
    viewport: options.viewport ?? VIEWPORT,
    reducedMotion: options.reducedMotion ?? "no-preference",
  });
  const page = await context.newPage();
  await page.addInitScript(installProbe);
  if (options.weakNetwork) {
    const cdp = await context.newCDPSession(page);
    await cdp.send("Network.enable");
    await cdp.send("Network.emulateNetworkConditions", {
      offline: false,
      latency: WEAK_NETWORK.latency,
      downloadThroughput: WEAK_NETWORK.download,
      uploadThroughput: WEAK_NETWORK.upload,
    });
  }
  const problems: string[] = [];
  page.on("console", (message) => {
    if (message.type() === "error") problems.push(`console.error: ${message.text()}`);
  });
  page.on("pageerror", (error) => problems.push(`uncaught: ${error.message}`));
  page.on("requestfailed", (request) => problems.push(`failed: ${request.url()}`));
  const scripts: Promise<[string, Library] | undefined>[] = [];
  page.on("response", (response) => {
    if (!new URL(response.url()).pathname.endsWith(".js")) return;
    scripts.push(
      response.text().then(
        (body) => {
          const found = MARKERS.find(([, marker]) => body.includes(marker));
          return found ? [response.url(), found[0]] : undefined;
        },
        () => undefined,
      ),
    );
  });
  return {
    context,
    page,
    problems,
    libraries: async () => new Map((await Promise.all(scripts)).filter((entry) => entry !== undefined)),
    close: () => context.close(),
  };
}
