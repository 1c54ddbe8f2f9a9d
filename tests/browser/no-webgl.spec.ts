/**
 * Run in a Chromium started with --disable-gpu --disable-software-rasterizer (the "no-webgl"
 * project in playwright.config.ts), which can create no WebGL context at all.
 */
import { SCENE_IDS } from "../../src/scenes/registry";
import { expect, test } from "./fixtures";

for (const lang of ["pl", "en"] as const) {
  test(`without WebGL (${lang}) the text, formulas, calculators and readouts still work`, async ({
    page,
    problems,
  }) => {
    await page.goto(`./${lang}/`);
    expect(await page.evaluate(() => !!document.createElement("canvas").getContext("webgl2"))).toBe(false);
    await expect(page.locator(".katex").first()).toBeVisible();
    for (const id of SCENE_IDS) {
      const figure = page.locator(`[data-scene="${id}"]`);
      await figure.scrollIntoViewIfNeeded();
      await expect(figure).toHaveAttribute("data-mounted", "true");
      await expect(figure.locator('[role="status"]').first()).not.toBeEmpty();
      await expect(figure.locator("canvas")).toHaveCount(0);
    }
    const fallbacks = page.locator(".three-fallback");
    expect(await fallbacks.count()).toBeGreaterThanOrEqual(5);
    await expect(fallbacks.first()).toBeVisible();
    const product = page.locator('[data-scene="product"]');
    const readout = product.locator('[role="status"]').first();
    const before = await readout.textContent();
    await product.locator('input[type="text"]').first().fill("[1, 1i + 0j + 0k]");
    await expect(readout).not.toHaveText(before ?? "");
    expect(problems.list).toEqual([]);
  });
}
