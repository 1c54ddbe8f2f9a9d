/**
 * `npm run bench:page`: page weight, time to first text, formula and frame, idle draw calls
 * and frame time of the built site, in headless Chromium, against budgets. See the README's
 * "Performance" section for what each figure means.
 *
 * It builds the production site and the bare three.js baseline (./bare-three.ts) into
 * node_modules/.cache/bench-site (never dist/), serves that folder itself (./server.ts, on a
 * free port, closed on the way out whatever happens), measures, and prints Markdown tables and
 * one PASS/MISS line per budget. Ratios are against baselines measured in the same run.
 * `--quick` (or BENCH_QUICK=1): one load per page and short frame-time runs, for CI. A missed
 * budget is printed, not fatal: this is a measurement.
 */
import { availableParallelism, loadavg } from "node:os";
import type { Browser } from "playwright-core";
import { FRAME_TIME_ARGS, launch, openPage, WEAK_NETWORK } from "./browser";
import { BARE_PATH, buildAll, SITE_DIR } from "./build";
import { type FrameResult, type FrameStats, measureFrames } from "./frames";
import { IDLE_MS, type IdleResult, idleDraws, scrollToEnd } from "./idle";
import { type Bytes, type LoadResult, loadBare, loadEmbed, loadLesson } from "./load";
import { type Budget, budgets, kB, median, ms, ms1, ratio, table } from "./report";
import { serveStatic } from "./server";

const QUICK = process.argv.includes("--quick") || process.env.BENCH_QUICK === "1";
/** Cold loads per page; timings are medians over them (bytes do not vary). */
const LOADS = QUICK ? 1 : 3;
const FRAMES = QUICK ? { rounds: 4, roundMs: 1000 } : { rounds: 12, roundMs: 1500 };

const LESSON_JS_BUDGET = 40_000;
/** A language's page: its HTML, CSS and JS before its first text and formula. */
const LESSON_PAGE_BUDGET = 60_000;
const EMBED_JS_RATIO = 1.25;
const FRAME_RATIO = 1.5;

type Motion = "no-preference" | "reduce";

interface PageRow {
  name: string;
  loads: LoadResult[];
}

const problems: string[] = [];

function collect(page: string, list: string[]): void {
  for (const problem of list) problems.push(`${page}: ${problem}`);
}

/** Median over the loads of one timing. */
function timing(loads: LoadResult[], pick: (load: LoadResult) => number): number {
  return median(loads.map(pick));
}

interface IdleRow {
  name: string;
  motion: Motion;
  result: IdleResult;
}

/**
 * The lesson in one language: cold loads for weight and timing; with `idle`, the first load
 * also counts idle draw calls at the top of the page (before any scrolling) and, after
 * scrolling through every figure to the end, again there.
 */
async function lessonLoads(
  browser: Browser,
  origin: string,
  lang: string,
  idle: IdleRow[] | undefined,
  figures = true,
): Promise<PageRow> {
  const loads: LoadResult[] = [];
  const name = `lesson ${lang}/`;
  for (let n = 0; n < LOADS; n += 1) {
    const open = await openPage(browser);
    try {
      const first = n === 0 && idle !== undefined;
      const atTop = async (): Promise<void> => {
        if (first)
          idle.push({ name: `${name}, top`, motion: "no-preference", result: await idleDraws(open.page) });
      };
      loads.push(await loadLesson(open, `${origin}/${lang}/`, { atTop, figures }));
      if (first) {
        await scrollToEnd(open.page);
        idle.push({ name: `${name}, end`, motion: "no-preference", result: await idleDraws(open.page) });
      }
      collect(name, open.problems);
    } finally {
      await open.close();
    }
  }
  return { name, loads };
}

/** The lesson's idle draw calls, top and end, with prefers-reduced-motion: reduce. */
async function lessonIdleReduced(
  browser: Browser,
  origin: string,
  lang: string,
  idle: IdleRow[],
): Promise<void> {
  const open = await openPage(browser, { reducedMotion: "reduce" });
  const name = `lesson ${lang}/`;
  try {
    const atTop = async (): Promise<void> => {
      idle.push({ name: `${name}, top`, motion: "reduce", result: await idleDraws(open.page) });
    };
    await loadLesson(open, `${origin}/${lang}/`, { atTop });
    await scrollToEnd(open.page);
    idle.push({ name: `${name}, end`, motion: "reduce", result: await idleDraws(open.page) });
    collect(`${name} (reduced motion)`, open.problems);
  } finally {
    await open.close();
  }
}

/** One figure's embed page: cold loads; the first also counts idle draw calls if it is 3D. */
async function embedLoads(browser: Browser, origin: string, id: string, idle: IdleRow[]): Promise<PageRow> {
  const loads: LoadResult[] = [];
  const name = `embed ${id}`;
  for (let n = 0; n < LOADS; n += 1) {
    const open = await openPage(browser);
    try {
      const load = await loadEmbed(open, `${origin}/embed.html?scene=${id}&lang=en`, id);
      loads.push(load);
      if (n === 0 && load.scenes[0].webgl) {
        idle.push({ name, motion: "no-preference", result: await idleDraws(open.page) });
      }
      collect(name, open.problems);
    } finally {
      await open.close();
    }
  }
  return { name, loads };
}

async function embedIdleReduced(
  browser: Browser,
  origin: string,
  id: string,
  idle: IdleRow[],
): Promise<void> {
  const open = await openPage(browser, { reducedMotion: "reduce" });
  try {
    await loadEmbed(open, `${origin}/embed.html?scene=${id}&lang=en`, id);
    idle.push({ name: `embed ${id}`, motion: "reduce", result: await idleDraws(open.page) });
    collect(`embed ${id} (reduced motion)`, open.problems);
  } finally {
    await open.close();
  }
}

async function weakLoad(browser: Browser, name: string, url: string, id?: string): Promise<PageRow> {
  const open = await openPage(browser, { weakNetwork: true });
  try {
    // Quick runs skip the lesson's figures here: over this connection they take a while.
    const load = id ? await loadEmbed(open, url, id) : await loadLesson(open, url, { figures: !QUICK });
    collect(name, open.problems);
    return { name, loads: [load] };
  } finally {
    await open.close();
  }
}

/** Idle rows in a stable order (some are measured side by side and finish in any order). */
function byPage(a: IdleRow, b: IdleRow): number {
  const lessonFirst = Number(b.name.startsWith("lesson")) - Number(a.name.startsWith("lesson"));
  return lessonFirst || a.motion.localeCompare(b.motion) || a.name.localeCompare(b.name);
}

function bytesCells(bytes: Bytes): string[] {
  return [kB(bytes.html), kB(bytes.js), kB(bytes.css), kB(bytes.fonts)];
}

const loadAtStart = loadavg()[0];

/**
 * Timings mean little on a machine busy with other work (the browser tests, a build): say how
 * busy it was. Byte counts and draw calls do not depend on it.
 */
function machineNote(): string {
  const cores = availableParallelism();
  // Only the load before the bench began says whether other work was running: the bench's own
  // browsers keep both cores busy (SwiftShader draws on several threads).
  const busy = loadAtStart > cores / 2;
  return `Machine: ${cores} cores, load average ${loadAtStart.toFixed(1)} when the bench started${busy ? " (other work was running: timings and frame times vary more than usual, rerun on a quiet machine)" : ""}.\n`;
}

/** One frame-time table: every animated figure and the bare page, CPU per frame and rAF intervals. */
function frameTable(frames: FrameResult, compositing: string): string {
  const row = (name: string, stats: FrameStats): string[] => [
    name,
    String(stats.frames),
    stats.drawCalls.toFixed(0),
    ms1(stats.cpu),
    ratio(stats.cpu / frames.bare.cpu),
    ms1(stats.cpuP95),
    ratio(stats.cpuP95 / frames.bare.cpuP95),
    ms1(stats.cpuBest),
    ms1(stats.median),
    ms1(stats.p95),
  ];
  return table(
    `Frame time while animating (canvas ${frames.canvas.width}×${frames.canvas.height} CSS px, 60 Hz, ${compositing}, ${frames.rounds} alternating rounds)`,
    [
      "page",
      "frames",
      "draw calls / frame",
      "CPU ms / frame (median round)",
      "÷ bare",
      "p95 round",
      "÷ bare",
      "best round",
      "rAF median ms",
      "rAF p95 ms",
    ],
    [
      ...Object.entries(frames.scenes).map(([id, stats]) =>
        row(`embed ${id}${id === frames.heaviest ? " (heaviest)" : ""}`, stats),
      ),
      row("bare three.js", frames.bare),
    ],
  );
}

function report(
  lessons: PageRow[],
  embeds: PageRow[],
  weak: PageRow[],
  bare: Bytes,
  idle: IdleRow[],
  frames: FrameResult,
  framesSwiftShader: FrameResult | undefined,
): void {
  const out: string[] = [];
  out.push(
    table(
      "Weight before the first text and formula are visible (kB transferred, gzip -9)",
      [
        "page",
        "HTML",
        "JS",
        "CSS",
        "fonts",
        "three.js before",
        "all JS, settled",
        "of it three.js",
        "of it KaTeX",
        "JS ÷ bare three.js",
      ],
      [...lessons, ...embeds].map(({ name, loads: [load] }) => [
        name,
        ...bytesCells(load.before),
        load.threeBeforeVisible ? "yes" : "no",
        kB(load.total.js),
        kB(load.libraries["three.js"]),
        kB(load.libraries.KaTeX),
        ratio(load.total.js / bare.js),
      ]),
    ),
  );
  out.push(`Bare three.js page (${BARE_PATH}): ${kB(bare.js)} kB of JS.\n`);
  out.push(
    table(
      `Embeds: time from navigation (ms, median of ${LOADS} cold load${LOADS > 1 ? "s" : ""})`,
      ["page", "first text", "first formula", "figure ready"],
      [...embeds, ...weak.filter((row) => row.name.startsWith("embed"))].map(({ name, loads }) => [
        name,
        ms(timing(loads, (load) => load.firstText)),
        ms(timing(loads, (load) => load.firstFormula)),
        loads[0].scenes.length === 1
          ? `${ms(timing(loads, (load) => load.scenes[0].ms))}${loads[0].scenes[0].webgl ? " (first frame)" : " (mounted)"}`
          : "–",
      ]),
    ),
  );
  const figures = lessons[1].loads[0].scenes;
  out.push(
    table(
      `Lesson: first text and formula from navigation, then each figure from being scrolled into view (ms, median of ${LOADS} cold load${LOADS > 1 ? "s" : ""})`,
      [
        "page",
        "first text",
        "first formula",
        ...figures.map((scene) => `${scene.id}${scene.webgl ? " (3D)" : ""}`),
      ],
      [...lessons, ...weak.filter((row) => !row.name.startsWith("embed"))].map(({ name, loads }) => [
        name,
        ms(timing(loads, (load) => load.firstText)),
        ms(timing(loads, (load) => load.firstFormula)),
        ...figures.map((_, index) => ms(timing(loads, (load) => load.scenes[index]?.ms ?? Number.NaN))),
      ]),
    ),
  );
  out.push(
    table(
      `WebGL draw calls in ${IDLE_MS / 1000} s without interaction`,
      [
        "page",
        "prefers-reduced-motion",
        "calls while loading",
        "calls when idle",
        "of them off screen",
        "by figure",
      ],
      [...idle].sort(byPage).map(({ name, motion, result }) => [
        name,
        motion,
        String(result.before),
        String(result.total),
        String(result.offScreen),
        Object.entries(result.byScene)
          .map(([scene, calls]) => `${scene} ${calls}`)
          .join(", ") || "–",
      ]),
    ),
  );
  out.push(frameTable(frames, "compositor in software"));
  if (framesSwiftShader) {
    out.push(
      frameTable(
        framesSwiftShader,
        "Chromium's default here: the compositor on SwiftShader too, redrawing the whole window every frame; for reference, no budget",
      ),
    );
  }
  if (frames.still.length > 0) {
    out.push(
      `Not animated (no Play button, they draw only when the reader changes something): ${frames.still.join(", ")}.\n`,
    );
  }

  const lines: Budget[] = [];
  for (const { name, loads } of lessons) {
    const load = loads[0];
    lines.push({
      name: `${name}: no three.js requested before the first text and formula`,
      measured:
        load.threeRequestedAt === undefined
          ? "three.js not requested on the first view"
          : `three.js requested at ${ms(load.threeRequestedAt)} ms, text and formula visible at ${ms(Math.max(load.firstText, load.firstFormula))} ms`,
      pass: !load.threeBeforeVisible,
    });
    lines.push({
      name: `${name}: ≤ ${kB(LESSON_JS_BUDGET)} kB of JS before the first text and formula`,
      measured: `${kB(load.before.js)} kB`,
      pass: load.before.js <= LESSON_JS_BUDGET,
    });
    const page = load.before.html + load.before.css + load.before.js;
    lines.push({
      name: `${name}: ≤ ${kB(LESSON_PAGE_BUDGET)} kB of HTML, CSS and JS before the first text and formula`,
      measured: `${kB(page)} kB (HTML ${kB(load.before.html)}, CSS ${kB(load.before.css)}, JS ${kB(load.before.js)})`,
      pass: page <= LESSON_PAGE_BUDGET,
    });
  }
  for (const { name, loads } of embeds) {
    const js = loads[0].total.js;
    lines.push({
      name: `${name}: JS ≤ ${EMBED_JS_RATIO}× the bare three.js page`,
      measured: `${kB(js)} kB = ${ratio(js / bare.js)}`,
      pass: js <= EMBED_JS_RATIO * bare.js,
    });
  }
  for (const { name, motion, result } of idle) {
    lines.push({
      name: `${name} (${motion}): no draw calls while nothing changes`,
      measured: `${result.total} in ${IDLE_MS / 1000} s, ${result.offScreen} off screen`,
      pass: result.total === 0,
    });
  }
  const heaviest = frames.scenes[frames.heaviest];
  const frameRatio = heaviest.cpu / frames.bare.cpu;
  lines.push({
    name: `heaviest figure (${frames.heaviest}): median frame time (CPU per frame) ≤ ${FRAME_RATIO}× the bare three.js page`,
    measured: `${ms1(heaviest.cpu)} ms vs ${ms1(frames.bare.cpu)} ms = ${ratio(frameRatio)} (95th percentiles ${ratio(heaviest.cpuP95 / frames.bare.cpuP95)}, best rounds ${ratio(heaviest.cpuBest / frames.bare.cpuBest)}; rAF medians ${ms1(heaviest.median)} and ${ms1(frames.bare.median)} ms)`,
    pass: frameRatio <= FRAME_RATIO,
  });
  out.push(budgets(lines));
  out.push(machineNote());
  if (problems.length > 0)
    out.push(`Problems the pages reported:\n${problems.map((p) => `- ${p}`).join("\n")}\n`);
  console.log(out.join("\n"));
}

async function main(): Promise<void> {
  const started = Date.now();
  console.log(`bench:page${QUICK ? " --quick" : ""}: building the site and the baseline into ${SITE_DIR}`);
  await buildAll();
  const server = await serveStatic(SITE_DIR);
  const browsers: Browser[] = [];
  try {
    const origin = server.origin;
    const browser = await launch();
    browsers.push(browser);
    const step = (what: string): void =>
      console.log(`  ${((Date.now() - started) / 1000).toFixed(0)} s: ${what}`);

    const idle: IdleRow[] = [];
    step("lesson: cold loads, idle draw calls at the top and at the end");
    // Both languages run the same code: a quick run scrolls through the figures and counts
    // idle draw calls in one of them.
    const lessons = [
      await lessonLoads(browser, origin, "pl", QUICK ? undefined : idle, !QUICK),
      await lessonLoads(browser, origin, "en", idle),
    ];
    const ids = lessons[1].loads[0].scenes.map((scene) => scene.id);
    step("embeds: cold loads and idle draw calls");
    const embeds: PageRow[] = [];
    for (const id of ids) embeds.push(await embedLoads(browser, origin, id, idle));
    const webgl = embeds
      .filter((row) => row.loads[0].scenes[0].webgl)
      .map((row) => row.loads[0].scenes[0].id);
    // Counting draw calls does not depend on timing: these pages run side by side.
    step("lesson and embeds with reduced motion, side by side");
    await Promise.all([
      lessonIdleReduced(browser, origin, "en", idle),
      ...webgl.map((id) => embedIdleReduced(browser, origin, id, idle)),
    ]);
    step("bare three.js page");
    const bareOpen = await openPage(browser);
    const bare = await loadBare(bareOpen, `${origin}/${BARE_PATH}`).finally(() => bareOpen.close());
    step(`weak network (${(WEAK_NETWORK.download * 8e-6).toFixed(1)} Mbit/s, ${WEAK_NETWORK.latency} ms)`);
    const weak = [
      await weakLoad(browser, "lesson en/, weak network", `${origin}/en/`),
      await weakLoad(
        browser,
        `embed ${webgl[0]}, weak network`,
        `${origin}/embed.html?scene=${webgl[0]}&lang=en`,
        webgl[0],
      ),
    ];

    step("frame times, compositor in software");
    const software = await launch(FRAME_TIME_ARGS);
    browsers.push(software);
    const frames = await measureFrames(software, origin, `${origin}/${BARE_PATH}`, webgl, FRAMES);
    let framesSwiftShader: FrameResult | undefined;
    if (!QUICK) {
      step("frame times, compositor on SwiftShader (for reference)");
      framesSwiftShader = await measureFrames(browser, origin, `${origin}/${BARE_PATH}`, webgl, FRAMES);
    }
    step("done");
    console.log("");
    report(lessons, embeds, weak, bare, idle, frames, framesSwiftShader);
  } finally {
    for (const browser of browsers) await browser.close().catch(() => {});
    await server.close();
  }
}

main().catch((error: unknown) => {
  console.error(error);
  process.exitCode = 1;
});
