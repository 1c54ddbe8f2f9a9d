/**
 * One cold page load: what it transferred before its first text and formula were visible,
 * what it transferred in all once it settled, and how long it took to show the text, the
 * formula and (lesson: after scrolling to each; embed: from navigation) each figure's first
 * drawn frame.
 *
 * Bytes are the response bodies as sent (Resource Timing's encodedBodySize: gzip level 9 from
 * ./server.ts for HTML, JS and CSS; fonts as their woff2 files). "Before visible" counts the
 * responses that had finished by the moment both the first text and the first formula were
 * on screen.
 */
import type { Page } from "playwright-core";
import type { Library, OpenPage } from "./browser";

export interface Bytes {
  html: number;
  js: number;
  css: number;
  fonts: number;
}

export interface SceneTiming {
  id: string;
  /** A three.js figure (waits for its first drawn frame) or an HTML one (waits for data-mounted). */
  webgl: boolean;
  /** ms: embed: from navigation; lesson: from scrolling it into view. */
  ms: number;
}

export interface LoadResult {
  firstText: number;
  firstFormula: number;
  before: Bytes;
  total: Bytes;
  /** Of the JS in `total`: the bytes of the chunks holding three.js and KaTeX. */
  libraries: Record<Library, number>;
  /** three.js was requested before the first text and formula were visible. */
  threeBeforeVisible: boolean;
  /** When three.js was first requested (ms after navigation), if at all. */
  threeRequestedAt: number | undefined;
  scenes: SceneTiming[];
}

interface Resource {
  url: string;
  start: number;
  end: number;
  bytes: number;
}

const TIMEOUT = 60_000;

function kind(url: string): keyof Bytes | undefined {
  const path = new URL(url).pathname;
  if (path.endsWith(".js")) return "js";
  if (path.endsWith(".css")) return "css";
  if (/\.(woff2?|ttf|otf)$/.test(path)) return "fonts";
  if (path.endsWith(".html") || path.endsWith("/")) return "html";
  return undefined;
}

function sum(resources: Resource[]): Bytes {
  const bytes: Bytes = { html: 0, js: 0, css: 0, fonts: 0 };
  for (const resource of resources) {
    const type = kind(resource.url);
    if (type) bytes[type] += resource.bytes;
  }
  return bytes;
}

async function resources(page: Page): Promise<Resource[]> {
  return page.evaluate(() =>
    [...performance.getEntriesByType("navigation"), ...performance.getEntriesByType("resource")].map(
      (entry) => {
        const timing = entry as PerformanceResourceTiming;
        return {
          url: timing.name,
          start: timing.startTime,
          end: timing.responseEnd,
          bytes: timing.encodedBodySize,
        };
      },
    ),
  );
}

/** Resolves with performance.now() in the page at the first animation frame where `id` is ready. */
async function sceneReadyAt(page: Page, id: string): Promise<{ at: number; webgl: boolean }> {
  const handle = await page.waitForFunction(
    (sceneId) => {
      const figure = document.querySelector<HTMLElement>(`[data-scene="${sceneId}"]`);
      if (figure?.dataset.mounted !== "true") return false;
      const view = figure.querySelector<HTMLElement>(".three-view");
      if (!view) return { at: performance.now(), webgl: false };
      if (view.dataset.status === "unavailable") throw new Error(`${sceneId}: no WebGL in this browser`);
      const canvas = view.querySelector<HTMLCanvasElement>("canvas");
      return Number(canvas?.dataset.frames ?? 0) > 0 ? { at: performance.now(), webgl: true } : false;
    },
    id,
    { polling: "raf", timeout: TIMEOUT },
  );
  return (await handle.jsonValue()) as { at: number; webgl: boolean };
}

async function visible(page: Page): Promise<{ firstText: number; firstFormula: number }> {
  const handle = await page.waitForFunction(
    () => {
      const probe = window.__bench;
      return probe.firstText !== undefined && probe.firstFormula !== undefined
        ? { firstText: probe.firstText, firstFormula: probe.firstFormula }
        : false;
    },
    undefined,
    { polling: 100, timeout: TIMEOUT },
  );
  return (await handle.jsonValue()) as { firstText: number; firstFormula: number };
}

async function settle(page: Page): Promise<void> {
  await page.waitForLoadState("networkidle", { timeout: TIMEOUT });
}

function result(
  seen: { firstText: number; firstFormula: number },
  loaded: Resource[],
  chunks: Map<string, Library>,
  scenes: SceneTiming[],
): LoadResult {
  const shown = Math.max(seen.firstText, seen.firstFormula);
  const libraries: Record<Library, number> = { "three.js": 0, KaTeX: 0 };
  for (const resource of loaded) {
    const library = chunks.get(resource.url);
    if (library) libraries[library] += resource.bytes;
  }
  const threeStarts = loaded
    .filter((resource) => chunks.get(resource.url) === "three.js")
    .map((resource) => resource.start);
  const threeRequestedAt = threeStarts.length > 0 ? Math.min(...threeStarts) : undefined;
  return {
    ...seen,
    before: sum(loaded.filter((resource) => resource.end <= shown)),
    total: sum(loaded),
    libraries,
    threeBeforeVisible: threeRequestedAt !== undefined && threeRequestedAt < shown,
    threeRequestedAt,
    scenes,
  };
}

export interface LessonOptions {
  /** Runs at the top of the page before any scrolling (e.g. an idle measurement). */
  atTop?: () => Promise<void>;
  /** Scroll to each figure and time it (default true). */
  figures?: boolean;
}

/**
 * The lesson: load, wait for the first text and formula, then (after `atTop`) scroll each
 * figure into view in turn and time it until it is ready. Leaves the page scrolled to the
 * last figure.
 */
export async function loadLesson(
  open: OpenPage,
  url: string,
  options: LessonOptions = {},
): Promise<LoadResult> {
  const { page } = open;
  await page.goto(url, { waitUntil: "commit" });
  const seen = await visible(page);
  await settle(page);
  const early = await resources(page);
  await options.atTop?.();
  const ids =
    options.figures === false
      ? []
      : await page.evaluate(() =>
          [...document.querySelectorAll<HTMLElement>("#lesson [data-scene]")].map(
            (figure) => figure.dataset.scene ?? "",
          ),
        );
  const scenes: SceneTiming[] = [];
  for (const id of ids) {
    const from = await page.evaluate((sceneId) => {
      document.querySelector(`[data-scene="${sceneId}"]`)?.scrollIntoView({ block: "center" });
      return performance.now();
    }, id);
    const ready = await sceneReadyAt(page, id);
    scenes.push({ id, webgl: ready.webgl, ms: ready.at - from });
  }
  // Bytes and the three.js check are about the first view: the loads before any scrolling.
  return result(seen, early, await open.libraries(), scenes);
}

/** An embed page: load and wait until its figure is ready; all times from navigation. */
export async function loadEmbed(open: OpenPage, url: string, id: string): Promise<LoadResult> {
  const { page } = open;
  await page.goto(url, { waitUntil: "commit" });
  const [seen, ready] = await Promise.all([visible(page), sceneReadyAt(page, id)]);
  await settle(page);
  return result(seen, await resources(page), await open.libraries(), [
    { id, webgl: ready.webgl, ms: ready.at },
  ]);
}

/** The bare three.js page: every byte it loads once it has drawn a frame. */
export async function loadBare(open: OpenPage, url: string): Promise<Bytes> {
  const { page } = open;
  await page.goto(url, { waitUntil: "commit" });
  await page.waitForFunction(() => (window as unknown as { benchFrames?: number }).benchFrames, undefined, {
    timeout: TIMEOUT,
  });
  await settle(page);
  return sum(await resources(page));
}
