/**
 * Frame time while each animated figure plays, beside the bare three.js page at the same
 * canvas size.
 *
 * Chromium draws at the display's rate (60 Hz, as a reader's browser does) with the
 * compositor in software (./browser.ts FRAME_TIME_ARGS). Every animated figure's embed page
 * and the bare page stay open side by side, and short rounds take turns: in its round a
 * figure's Play button is pressed (and pressed again whenever the animation has ended) while
 * every other page draws nothing: the other figures are scrolled far off screen, where the
 * site's views sleep and pause their animations (a figure's own off-screen rule, see
 * three/view.ts), and the bare page is paused (window.benchPause). Only frames the page drew
 * count (a figure's data-frames went up). Per page and round:
 *
 * - CPU time per drawn frame: the CPU time all the browser's processes used in the round
 *   (CDP SystemInfo.getProcessInfo: renderer, the GPU process where SwiftShader rasterises
 *   WebGL on the CPU, browser and compositor) divided by the frames drawn: the work behind a
 *   frame, whatever the display's rate. The budget compares the median over rounds; the 95th
 *   percentile and the best round are printed too.
 * - rAF intervals over all rounds, median and 95th percentile: wall-clock time from one drawn
 *   frame to the next, 16.7 ms while a page keeps up with 60 Hz, more when it drops frames.
 *
 * Why at 60 Hz rather than with the frame-rate limit off: uncapped, both cores are saturated,
 * SwiftShader's worker threads spin while they wait for each other, and the same page's CPU
 * per frame moved 5 to 60 ms between identical rounds (ratios of 1.2× to 2.8× in five runs
 * of the same build). At 60 Hz the median and best rounds agree within a few per cent.
 *
 * Rounds alternate figures and baseline in the same order every cycle, so a disturbance in
 * the middle of the run falls on all of them.
 */
import type { Browser, CDPSession } from "playwright-core";
import { type OpenPage, openPage } from "./browser";
import { median } from "./report";

export interface FrameStats {
  /** Median over rounds of CPU ms per drawn frame. */
  cpu: number;
  /** 95th percentile over rounds of CPU ms per drawn frame. */
  cpuP95: number;
  /** The lowest round's CPU ms per drawn frame: the round least disturbed by other work. */
  cpuBest: number;
  /** rAF interval median and 95th percentile, ms, over every round's drawn frames. */
  median: number;
  p95: number;
  frames: number;
  /** WebGL draw calls per drawn frame. */
  drawCalls: number;
}

export interface FrameResult {
  /** Every animated three.js figure. */
  scenes: Record<string, FrameStats>;
  /** Three.js figures without a Play button: they never animate on their own. */
  still: string[];
  /** The figure with the highest CPU time per frame. */
  heaviest: string;
  canvas: { width: number; height: number };
  bare: FrameStats;
  rounds: number;
}

const WARMUP_MS = 400;
/** After a page's rest, before its round's measurement starts. */
const WAKE_MS = 300;

export function percentile(samples: number[], fraction: number): number {
  const sorted = [...samples].sort((a, b) => a - b);
  return sorted.length === 0
    ? Number.NaN
    : sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(fraction * sorted.length) - 1))];
}

interface InPage {
  intervals: number[];
  drawn: number;
  drawCalls: number;
}

interface Round extends InPage {
  cpuMs: number;
}

function combine(rounds: Round[]): FrameStats {
  const intervals = rounds.flatMap((round) => round.intervals);
  const drawn = rounds.reduce((total, round) => total + round.drawn, 0);
  const perFrame = rounds.filter((round) => round.drawn > 0).map((round) => round.cpuMs / round.drawn);
  return {
    cpu: median(perFrame),
    cpuP95: percentile(perFrame, 0.95),
    cpuBest: perFrame.length > 0 ? Math.min(...perFrame) : Number.NaN,
    median: percentile(intervals, 0.5),
    p95: percentile(intervals, 0.95),
    frames: drawn,
    drawCalls: drawn > 0 ? rounds.reduce((total, round) => total + round.drawCalls, 0) / drawn : Number.NaN,
  };
}

/**
 * In the page, for `durationMs`: rAF intervals of the frames the figure (or the bare page)
 * drew, how many it drew and its draw calls. Null for a figure without a Play button.
 */
function measureInPage({
  sceneId,
  durationMs,
}: {
  sceneId: string | null;
  durationMs: number;
}): Promise<InPage | null> {
  return new Promise((resolve, reject) => {
    let frames: () => number;
    let play: HTMLButtonElement | undefined;
    if (sceneId) {
      const figure = document.querySelector(`[data-scene="${sceneId}"]`);
      const canvas = figure?.querySelector<HTMLCanvasElement>("canvas");
      play = [...(figure?.querySelectorAll("button") ?? [])].find((button) =>
        /\bplay\b/i.test(button.textContent ?? ""),
      );
      if (!canvas) {
        reject(new Error(`${sceneId}: no canvas`));
        return;
      }
      if (!play) {
        resolve(null);
        return;
      }
      frames = () => Number(canvas.dataset.frames);
    } else {
      frames = () => (window as unknown as { benchFrames: number }).benchFrames;
    }
    const total = (): number => window.__bench.draws().reduce((sum, draw) => sum + draw.calls, 0);
    const intervals: number[] = [];
    const firstFrames = frames();
    const firstCalls = total();
    let start: number | undefined;
    let last: number | undefined;
    let lastFrames = firstFrames;
    let still = 0;
    play?.click();
    const tick = (now: number): void => {
      start ??= now;
      const drawn = frames();
      if (last !== undefined && drawn !== lastFrames) intervals.push(now - last);
      still = drawn === lastFrames ? still + 1 : 0;
      // The animation has ended: start it again.
      if (still >= 3 && play) {
        play.click();
        still = 0;
      }
      last = now;
      lastFrames = drawn;
      if (now - start < durationMs) requestAnimationFrame(tick);
      else resolve({ intervals, drawn: frames() - firstFrames, drawCalls: total() - firstCalls });
    };
    requestAnimationFrame(tick);
  });
}

async function cpuSeconds(cdp: CDPSession): Promise<number> {
  const { processInfo } = (await cdp.send("SystemInfo.getProcessInfo")) as {
    processInfo: { cpuTime: number }[];
  };
  return processInfo.reduce((total, process) => total + process.cpuTime, 0);
}

interface Contender {
  id: string | null;
  open: OpenPage;
  rounds: Round[];
}

/**
 * Puts a page to rest between its rounds: a figure is scrolled far below its view (a spacer
 * makes room), where the view sleeps and its animation pauses; the bare page is paused.
 */
async function setResting(contender: Contender, resting: boolean): Promise<void> {
  await contender.open.page.evaluate(
    ({ figure, rest }) => {
      if (!figure) {
        (window as unknown as { benchPause(paused: boolean): void }).benchPause(rest);
        return;
      }
      document.body.style.paddingBottom = "6000px";
      window.scrollTo(0, rest ? document.documentElement.scrollHeight : 0);
    },
    { figure: contender.id !== null, rest: resting },
  );
  // The IntersectionObserver reports on its next run: give it a frame or two.
  await contender.open.page.waitForTimeout(100);
}

/** Waits for the page's first drawn frame. */
async function ready(contender: Contender): Promise<void> {
  const { page } = contender.open;
  await page.waitForFunction(
    (id) =>
      id
        ? Number(document.querySelector(`[data-scene="${id}"] canvas`)?.getAttribute("data-frames")) > 0
        : (window as unknown as { benchFrames: number }).benchFrames > 0,
    contender.id,
    { timeout: 60_000 },
  );
}

export async function measureFrames(
  browser: Browser,
  origin: string,
  bareUrl: string,
  webglScenes: string[],
  options: { rounds: number; roundMs: number },
): Promise<FrameResult> {
  const cdp = await browser.newBrowserCDPSession();
  const contenders: Contender[] = [];
  try {
    let canvas = { width: 0, height: 0 };
    const still: string[] = [];
    for (const id of webglScenes) {
      const contender: Contender = { id, open: await openPage(browser), rounds: [] };
      contenders.push(contender);
      await contender.open.page.goto(`${origin}/embed.html?scene=${id}&lang=en`);
      await ready(contender);
      canvas = await contender.open.page.evaluate((sceneId) => {
        const box = document.querySelector(`[data-scene="${sceneId}"] canvas`)?.getBoundingClientRect();
        return { width: Math.round(box?.width ?? 0), height: Math.round(box?.height ?? 0) };
      }, id);
      // Warm-up (shader variants, JIT), which also tells a figure without a Play button.
      if (
        (await contender.open.page.evaluate(measureInPage, { sceneId: id, durationMs: WARMUP_MS })) === null
      ) {
        still.push(id);
        contenders.pop();
        await contender.open.close();
      } else {
        await setResting(contender, true);
      }
    }
    if (contenders.length === 0) throw new Error("no three.js figure has a Play button");
    // Every figure's canvas has the same size here (the stage's aspect at the same width).
    const bare: Contender = { id: null, open: await openPage(browser), rounds: [] };
    contenders.push(bare);
    await bare.open.page.goto(`${bareUrl}?w=${canvas.width}&h=${canvas.height}`);
    await ready(bare);
    await bare.open.page.evaluate(measureInPage, { sceneId: null, durationMs: WARMUP_MS });
    await setResting(bare, true);

    for (let n = 0; n < options.rounds; n += 1) {
      for (const contender of contenders) {
        await setResting(contender, false);
        // Scrolling back repaints the page's text and controls: not part of a frame's cost.
        await contender.open.page.waitForTimeout(WAKE_MS);
        const before = await cpuSeconds(cdp);
        const measured = await contender.open.page.evaluate(measureInPage, {
          sceneId: contender.id,
          durationMs: options.roundMs,
        });
        const cpuMs = ((await cpuSeconds(cdp)) - before) * 1000;
        await setResting(contender, true);
        if (measured) contender.rounds.push({ ...measured, cpuMs });
      }
    }
    const scenes: Record<string, FrameStats> = {};
    for (const contender of contenders) if (contender.id) scenes[contender.id] = combine(contender.rounds);
    const heaviest = Object.keys(scenes).reduce((a, b) => (scenes[b].cpu > scenes[a].cpu ? b : a));
    return { scenes, still, heaviest, canvas, bare: combine(bare.rounds), rounds: options.rounds };
  } finally {
    for (const contender of contenders) await contender.open.close().catch(() => {});
    await cdp.detach().catch(() => {});
  }
}
