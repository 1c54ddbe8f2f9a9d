/**
 * A page fixture that records what a reader would never want to see: console errors,
 * uncaught exceptions and failed requests. Every browser test ends by asserting that the
 * record is empty, so no test can pass while the page logs an error.
 */
import { test as base, expect, type Page } from "@playwright/test";

export interface PageProblems {
  readonly list: string[];
}

function watch(page: Page): PageProblems {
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

export const test = base.extend<{ problems: PageProblems }>({
  problems: async ({ page }, use) => {
    const problems = watch(page);
    await use(problems);
    expect(problems.list, "the page logged errors or made failed requests").toEqual([]);
  },
});

export { expect };
