// Takes the README's screenshots from the real built page: `npm run build && node scripts/readme-screenshot.mjs`.
// Serves dist/ with vite preview on its own port, photographs the lesson at the rotation
// figure in a desktop window, in the light and the dark theme, and stops the server it started.
import { spawn } from "node:child_process";
import { setTimeout as sleep } from "node:timers/promises";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "../tests/browser/chromium.mjs";

const PORT = 4321;
const server = spawn(
  "node_modules/.bin/vite",
  ["preview", "--port", String(PORT), "--strictPort", "--host", "127.0.0.1", "--bypass-lock"],
  {
    stdio: "ignore",
  },
);
try {
  for (let n = 0; n < 50; n++) {
    const up = await fetch(`http://127.0.0.1:${PORT}/`).then(
      (r) => r.ok,
      () => false,
    );
    if (up) break;
    await sleep(200);
  }
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  for (const [colorScheme, file] of [
    ["light", "docs/screenshot.png"],
    ["dark", "docs/screenshot-dark.png"],
  ]) {
    const page = await browser.newPage({
      viewport: { width: 1280, height: 1000 },
      reducedMotion: "reduce",
      colorScheme,
    });
    await page.goto(
      `http://127.0.0.1:${PORT}/en/?scene=rotation&axis=1,1,1&angle=120&p=1,0,0#scene-rotation`,
    );
    const figure = page.locator('[data-scene="rotation"]');
    await figure.scrollIntoViewIfNeeded();
    await figure.locator("canvas").waitFor();
    await page.waitForTimeout(1500);
    const box = await figure.boundingBox();
    await page.evaluate((y) => window.scrollBy(0, y - 120), box?.y ?? 0);
    await page.waitForTimeout(1000);
    await page.screenshot({ path: file });
    await page.close();
    console.log(`wrote ${file}`);
  }
  await browser.close();
} finally {
  server.kill();
}
