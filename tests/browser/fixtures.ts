/**
 * A page fixture that records what a reader would never want to see: console errors,
 * uncaught exceptions and failed requests. Every browser test ends by asserting that the
 * record is empty, so no test can pass while the page logs an error.
 */
import AxeBuilder from "@axe-core/playwright";
import { test as base, expect, type Page } from "@playwright/test";

export interface PageProblems {
  readonly list: string[];
}

function watch(page: Page, scripts: boolean): PageProblems {
  const list: string[] = [];
  page.on("console", (message) => {
    if (message.type() === "error") list.push(`console.error: ${message.text()}`);
  });
  page.on("pageerror", (error) => list.push(`uncaught: ${error.message}`));
  page.on("requestfailed", (request) => {
    const reason = request.failure()?.errorText ?? "";
    // ERR_ABORTED is the browser cancelling a request itself, as a reload does with a favicon
    // fetch still in flight. A missing file still shows up below as an HTTP error status.
    if (reason === "net::ERR_ABORTED") return;
    // With JavaScript off, Playwright blocks the page's scripts by a policy of its own.
    if (!scripts && reason === "csp" && request.resourceType() === "script") return;
    list.push(`request failed: ${request.url()} ${reason}`);
  });
  // The site must need no other host: no CDN, no web fonts from elsewhere, no analytics.
  page.on("request", (request) => {
    const url = new URL(request.url());
    if (url.protocol.startsWith("http") && url.hostname !== "127.0.0.1" && url.hostname !== "localhost") {
      list.push(`request to another host: ${request.url()}`);
    }
  });
  page.on("response", (response) => {
    if (response.status() >= 400) list.push(`HTTP ${response.status()}: ${response.url()}`);
  });
  return { list };
}

export const test = base.extend<{ problems: PageProblems; endRoutes: undefined }>({
  // A route handler still fetching when a test ends (a frame's late request) would otherwise
  // fail that test with "Fetch response has been disposed": stop the routes first.
  endRoutes: [
    async ({ page }, use) => {
      await use(undefined);
      await page.unrouteAll({ behavior: "ignoreErrors" });
    },
    { auto: true },
  ],
  problems: async ({ page, javaScriptEnabled }, use) => {
    const problems = watch(page, javaScriptEnabled !== false);
    await use(problems);
    expect(problems.list, "the page logged errors or made failed requests").toEqual([]);
  },
});

/**
 * axe's violations on the page, each as "rule: the elements (axe's reason)", so a failure names
 * them and says what axe measured. It waits for a settled page first (two frames, the fonts
 * the layout asked for, one more frame), as axe lays out its own map of the elements once.
 */
export async function axeViolations(page: Page, exclude?: string): Promise<string[]> {
  await page.evaluate(async () => {
    const frame = (): Promise<unknown> => new Promise((done) => requestAnimationFrame(done));
    await frame();
    await frame();
    await document.fonts.ready;
    await frame();
  });
  const axe = new AxeBuilder({ page });
  const results = await (exclude ? axe.exclude(exclude) : axe).analyze();
  return results.violations.map(
    (v) => `${v.id}: ${v.nodes.map((n) => `${n.target.join(" ")} (${n.failureSummary ?? ""})`).join(", ")}`,
  );
}

export { expect };
