/**
 * The lesson as a student meets it, in real Chromium with WebGL (SwiftShader), in both
 * languages: every figure mounts, every 3D canvas draws, controls change the picture and the
 * numbers, nothing is redrawn while nothing changes, no console errors, no axe violations.
 */
import AxeBuilder from "@axe-core/playwright";
import type { Locator, Page } from "@playwright/test";
import { SCENE_IDS } from "../../src/scenes/registry";
import { expect, test } from "./fixtures";
import { screenshotStats } from "./pixels";

const LANGS = ["pl", "en"] as const;
/** The figures drawn with three.js; the others are HTML and KaTeX only. */
const WEBGL_SCENES = ["noncommutative", "rotation", "matrix", "composition", "slerp"] as const;

async function mountAll(page: Page): Promise<void> {
  for (const id of SCENE_IDS) {
    const figure = page.locator(`[data-scene="${id}"]`);
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute("data-mounted", "true");
  }
}

/** Waits until a canvas has drawn and then stops drawing: render on demand. */
async function settledFrames(canvas: Locator): Promise<number> {
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  let last = -1;
  for (;;) {
    const now = Number(await canvas.getAttribute("data-frames"));
    if (now === last) return now;
    last = now;
    await canvas.page().waitForTimeout(400);
  }
}

/** Changes the figure's first control the way a keyboard or mouse user would. */
async function moveFirstControl(figure: Locator): Promise<void> {
  const range = figure.locator('input[type="range"]').first();
  if (await range.count()) {
    await range.focus();
    for (let n = 0; n < 15; n++) await range.press("ArrowRight");
    return;
  }
  const text = figure.locator('input[type="text"]').first();
  if (await text.count()) {
    await text.fill("[1, 2i + 3j + 4k]");
    return;
  }
  const radio = figure.locator('input[type="radio"]:not(:checked)').first();
  if (await radio.count()) {
    await radio.check();
    return;
  }
  await figure.locator("button").first().click();
}

for (const lang of LANGS) {
  test.describe(`lesson in ${lang}`, () => {
    test.beforeEach(async ({ page }) => {
      await page.emulateMedia({ reducedMotion: "reduce" });
      await page.goto(`./?lang=${lang}`);
    });

    test("the page is in the requested language and every scene mounts", async ({ page, problems }) => {
      test.setTimeout(120_000);
      await expect(page.locator("html")).toHaveAttribute("lang", lang);
      await expect(page.locator("h1")).toBeVisible();
      await mountAll(page);
      for (const id of SCENE_IDS) {
        const readout = page.locator(`[data-scene="${id}"] [role="status"]`).first();
        await expect(readout, `${id} has a readout`).not.toBeEmpty();
      }
      expect(problems.list).toEqual([]);
    });

    for (const id of WEBGL_SCENES) {
      test(`the three.js canvas of "${id}" draws something and then stops drawing`, async ({
        page,
        problems,
      }) => {
        const figure = page.locator(`[data-scene="${id}"]`);
        await figure.scrollIntoViewIfNeeded();
        await expect(figure).toHaveAttribute("data-mounted", "true");
        const canvas = figure.locator("canvas").first();
        await expect(canvas).toBeVisible();
        const frames = await settledFrames(canvas);
        const stats = await screenshotStats(page, canvas);
        expect(stats.colours, "more than a flat fill").toBeGreaterThan(8);
        expect(stats.drawn, "a visible share of the canvas is drawn").toBeGreaterThan(0.01);
        await page.waitForTimeout(1000);
        expect(Number(await canvas.getAttribute("data-frames")), "no frames while nothing changes").toBe(
          frames,
        );
        expect(problems.list).toEqual([]);
      });
    }

    for (const id of SCENE_IDS) {
      test(`moving a control in "${id}" changes the numbers and the picture`, async ({ page, problems }) => {
        const figure = page.locator(`[data-scene="${id}"]`);
        await figure.scrollIntoViewIfNeeded();
        await expect(figure).toHaveAttribute("data-mounted", "true");
        const readout = figure.locator('[role="status"]').first();
        const before = await readout.textContent();
        const canvas = figure.locator("canvas").first();
        const hasCanvas = (await canvas.count()) > 0;
        let picture: Buffer | undefined;
        if (hasCanvas) {
          await settledFrames(canvas);
          picture = await canvas.screenshot();
        }
        await moveFirstControl(figure);
        await expect(readout).not.toHaveText(before ?? "");
        if (hasCanvas && picture) {
          await settledFrames(canvas);
          expect((await canvas.screenshot()).equals(picture), "the picture changed").toBe(false);
        }
        expect(problems.list).toEqual([]);
      });
    }

    test("axe finds no accessibility violations", async ({ page, problems }) => {
      // axe over the whole lesson is slow (thousands of KaTeX nodes): give it room.
      test.setTimeout(240_000);
      await mountAll(page);
      // KaTeX's own output is left out here, because checking its ~13 000 nodes per language
      // takes minutes; the embed tests run axe on the formula-heavy figures with KaTeX included.
      const results = await new AxeBuilder({ page }).exclude(".katex").analyze();
      expect(
        results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`),
      ).toEqual([]);
      expect(problems.list).toEqual([]);
    });

    test("a phone never scrolls sideways", async ({ page, problems }) => {
      test.setTimeout(120_000);
      await page.setViewportSize({ width: 320, height: 700 });
      await mountAll(page);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      expect(overflow).toBeLessThanOrEqual(0);
      expect(problems.list).toEqual([]);
    });
  });
}

test("the language switch changes the text and <html lang>, keeping the figures' state", async ({
  page,
  problems,
}) => {
  await page.goto("./?lang=en");
  const figure = page.locator('[data-scene="product"]');
  await figure.scrollIntoViewIfNeeded();
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const field = figure.locator('input[type="text"]').first();
  await field.fill("[3, 1i + 0j + 0k]");
  await page.locator('a[hreflang="pl"]').first().click();
  await expect(page.locator("html")).toHaveAttribute("lang", "pl");
  await expect(page).toHaveURL(/lang=pl/);
  const again = page.locator('[data-scene="product"]');
  await again.scrollIntoViewIfNeeded();
  await expect(again).toHaveAttribute("data-mounted", "true");
  await expect(again.locator('input[type="text"]').first()).toHaveValue("[3, i + 0j + 0k]");
  expect(problems.list).toEqual([]);
});

test("a link in Contents lands on its section, though figures and exercises grow the page on the way", async ({
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  // Smooth scrolling allowed: the reader's default, and the case that went wrong.
  await page.emulateMedia({ reducedMotion: "no-preference" });
  await page.goto("./?lang=en");
  for (const id of ["rotation", "slerp"]) {
    await page.locator(`.lesson-toc a[href="#${id}"]`).click();
    // Until the page has stopped growing and scrolling: what was passed has mounted by then.
    let last = "";
    for (;;) {
      await page.waitForTimeout(700);
      const now = await page.evaluate(() => `${document.body.scrollHeight} ${window.scrollY}`);
      if (now === last) break;
      last = now;
    }
    const top = await page.locator(`#${id}`).evaluate((section) => section.getBoundingClientRect().top);
    expect(top, `#${id} from the top of the window`).toBeGreaterThanOrEqual(0);
    expect(top, `#${id} from the top of the window`).toBeLessThan(40);
  }
  expect(problems.list).toEqual([]);
});

test("Tab from the top of the lesson reaches every figure, in the page's order", async ({
  page,
  problems,
}) => {
  await page.goto("./?lang=pl");
  const order = await page
    .locator("#lesson [data-scene]")
    .evaluateAll((elements) => elements.map((element) => (element as HTMLElement).dataset.scene));
  const reached: string[] = [];
  // At a steady pace, without waiting for anything to load: a figure that mounts only after
  // the focus has passed it would be skipped.
  for (let n = 0; n < 1500 && reached.length < order.length; n++) {
    await page.keyboard.press("Tab");
    const scene = await page.evaluate(
      () => document.activeElement?.closest<HTMLElement>("[data-scene]")?.dataset.scene ?? null,
    );
    if (scene && !reached.includes(scene)) reached.push(scene);
  }
  expect(reached).toEqual(order);
  expect(problems.list).toEqual([]);
});
