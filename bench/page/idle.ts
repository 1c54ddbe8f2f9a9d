/**
 * Draw calls while nothing changes: once the page has settled (the network quiet, and no draw
 * call for a whole second, so a figure's one-off opening animation has ended), the probe's
 * counters are cleared and read again 3 s later. Nothing was touched in between, so every call
 * counted is a frame drawn for nothing; calls from a canvas off screen are reported apart. A
 * page that never stops drawing is measured after SETTLE_LIMIT_MS all the same, and shows it.
 */
import type { Page } from "playwright-core";
import type { DrawCount } from "./probes";

export const IDLE_MS = 3000;
const QUIET_MS = 1000;
const SETTLE_LIMIT_MS = 20_000;

export interface IdleResult {
  /** Calls counted from the page's start up to the quiet window: shows that the counter works. */
  before: number;
  total: number;
  offScreen: number;
  /** Scene id → calls, for every canvas that drew. */
  byScene: Record<string, number>;
}

export async function idleDraws(page: Page): Promise<IdleResult> {
  await page.waitForLoadState("networkidle");
  const calls = (): Promise<number> =>
    page.evaluate(() => window.__bench.draws().reduce((total, draw) => total + draw.calls, 0));
  const started = Date.now();
  let before = await calls();
  let quietSince = Date.now();
  while (Date.now() - quietSince < QUIET_MS && Date.now() - started < SETTLE_LIMIT_MS) {
    await page.waitForTimeout(200);
    const now = await calls();
    if (now !== before) {
      before = now;
      quietSince = Date.now();
    }
  }
  await page.evaluate(() => window.__bench.resetDraws());
  await page.waitForTimeout(IDLE_MS);
  const draws: DrawCount[] = await page.evaluate(() => window.__bench.draws());
  const byScene: Record<string, number> = {};
  for (const draw of draws) byScene[draw.scene] = (byScene[draw.scene] ?? 0) + draw.calls;
  return {
    before,
    total: draws.reduce((total, draw) => total + draw.calls, 0),
    offScreen: draws.filter((draw) => !draw.onScreen).reduce((total, draw) => total + draw.calls, 0),
    byScene,
  };
}

/** Scrolls the page to its very end (after the lesson has scrolled through every figure). */
export async function scrollToEnd(page: Page): Promise<void> {
  await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
  await page.waitForTimeout(300);
}
