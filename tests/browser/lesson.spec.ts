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
  const quaternion = figure.locator(".quaternion-input").first();
  if (await quaternion.count()) {
    await quaternion.fill("[1, 2i + 3j + 4k]");
    return;
  }
  const entry = figure.locator(".entry-input").first();
  if (await entry.count()) {
    await entry.fill("2");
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
      await page.goto(`./${lang}/`);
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

    test("a phone never scrolls sideways, nor before the exercises replace their printed first problems", async ({
      page,
      problems,
    }) => {
      await page.setViewportSize({ width: 320, height: 700 });
      await page.reload();
      await expect(
        page.locator(".lesson-exercise:not(.exercise) .exercise-statement").first(),
      ).toBeAttached();
      const printed = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      expect(printed, "before the exercises mount").toBeLessThanOrEqual(0);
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

test("the language switch goes to the other page, keeping every figure's state and the reader's place", async ({
  page,
  problems,
}) => {
  await page.goto("./en/");
  // Another problem than the one printed in the page; the switch takes it along too.
  const norm = page.locator('[data-exercise="norm"]');
  await norm.scrollIntoViewIfNeeded();
  await expect(norm).toHaveAttribute("data-seed", /\d+/);
  await norm.locator(".exercise-new").click();
  await expect(norm).not.toHaveAttribute("data-seed", "1");
  const seed = (await norm.getAttribute("data-seed")) ?? "";
  // Two figures changed: the address holds only the later one; the switch takes both along.
  const product = page.locator('[data-scene="product"]');
  await product.scrollIntoViewIfNeeded();
  await expect(product).toHaveAttribute("data-mounted", "true");
  await product.locator('input[type="text"]').first().fill("[3, 1i + 0j + 0k]");
  const rotation = page.locator('[data-scene="rotation"]');
  await rotation.scrollIntoViewIfNeeded();
  await expect(rotation).toHaveAttribute("data-mounted", "true");
  const slider = rotation.locator('input[type="range"]').first();
  await slider.focus();
  for (let n = 0; n < 4; n++) await slider.press("ArrowRight");
  const angle = await slider.inputValue();
  await expect(page).toHaveURL(/scene=rotation/);
  // Reading 40% of the way into the section on the norm: the place is that section, the
  // block of it (paragraph, formula, figure) at the foot of the header, and how far into it.
  const readingAt = () =>
    page.evaluate(() => {
      const line = document.querySelector(".lesson-header")?.getBoundingClientRect().bottom ?? 0;
      const above = (elements: Iterable<Element>) =>
        [...elements]
          .filter((e) => e.getBoundingClientRect().height > 0 && e.getBoundingClientRect().top <= line + 1)
          .at(-1) as HTMLElement;
      const section = above(document.querySelectorAll("section[id]"));
      const block = above(section.children);
      const box = block.getBoundingClientRect();
      return {
        id: section.id,
        block: [...section.children].indexOf(block),
        depth: (line - box.top) / box.height,
      };
    });
  // Once the exercises have mounted (all at once), so the page no longer grows around the place.
  await expect(page.locator('[data-exercise="norm"]')).toHaveAttribute("data-seed", /\d+/);
  await page.evaluate(() => {
    const section = document.getElementById("norm") as HTMLElement;
    section.scrollIntoView({ behavior: "instant" });
    window.scrollBy({ top: section.getBoundingClientRect().height * 0.4, behavior: "instant" });
  });
  const before = await readingAt();
  expect(before.id).toBe("norm");

  // Clicked where it is, at the top of the window (Playwright's own click would first scroll
  // the page to where the header sits in the flow).
  const box = await page.locator('.lesson-header a[hreflang="pl"]').boundingBox();
  expect(box?.y).toBeGreaterThanOrEqual(0);
  await page.mouse.click((box?.x ?? 0) + (box?.width ?? 0) / 2, (box?.y ?? 0) + (box?.height ?? 0) / 2);
  await expect(page).toHaveURL(/\/pl\/\?scene=rotation&.*#norm$/);
  await expect(page.locator("html")).toHaveAttribute("lang", "pl");
  await expect(page.locator("h1")).toHaveText("Kwaterniony i obroty w 3D");
  // Held there while the figures and exercises above grow into their mounted height.
  await expect(page.locator('[data-exercise="norm"]')).toHaveAttribute("data-seed", seed);
  await expect.poll(async () => (await readingAt()).id).toBe("norm");
  await page.waitForTimeout(1000);
  const after = await readingAt();
  expect(after.id).toBe("norm");
  expect(after.block).toBe(before.block);
  expect(Math.abs(after.depth - before.depth)).toBeLessThan(0.1);

  const again = page.locator('[data-scene="product"]');
  await again.scrollIntoViewIfNeeded();
  await expect(again).toHaveAttribute("data-mounted", "true");
  await expect(again.locator('input[type="text"]').first()).toHaveValue("[3, i + 0j + 0k]");
  const turned = page.locator('[data-scene="rotation"]');
  await turned.scrollIntoViewIfNeeded();
  await expect(turned).toHaveAttribute("data-mounted", "true");
  await expect(turned.locator('input[type="range"]').first()).toHaveValue(angle);
  // The choice is remembered: the site's root now sends this reader to the Polish page.
  await page.goto("./");
  await expect(page).toHaveURL(/\/pl\/$/);
  expect(problems.list).toEqual([]);
});

test("a section a link has just scrolled to goes along as that section, at the same place", async ({
  page,
  problems,
}) => {
  await page.goto("./pl/#between");
  const sectionTop = () =>
    page.locator("#between").evaluate((section) => Math.round(section.getBoundingClientRect().top));
  // Held under the header (with the section's scroll margin) while the page grows above it.
  let last = "";
  for (let round = 0; round < 30; round++) {
    await page.waitForTimeout(700);
    const now = `${await page.evaluate(() => document.body.scrollHeight)} ${await sectionTop()}`;
    if (now === last) break;
    last = now;
  }
  const before = await sectionTop();
  const box = await page.locator('.lesson-header a[hreflang="en"]').boundingBox();
  await page.mouse.click((box?.x ?? 0) + (box?.width ?? 0) / 2, (box?.y ?? 0) + (box?.height ?? 0) / 2);
  await expect(page).toHaveURL(/\/en\/#between$/);
  await expect(page.locator("html")).toHaveAttribute("lang", "en");
  await expect.poll(sectionTop).toBe(before);
  expect(problems.list).toEqual([]);
});

test("a link in Contents lands on its section, though figures and exercises grow the page on the way", async ({
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  // Smooth scrolling allowed: the reader's default, and the case that went wrong.
  await page.emulateMedia({ reducedMotion: "no-preference" });
  await page.goto("./en/");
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
    // Just under the header, which stays at the top of the window and must not cover it.
    const top = await page
      .locator(`#${id}`)
      .evaluate(
        (section) =>
          section.getBoundingClientRect().top -
          (document.querySelector(".lesson-header")?.getBoundingClientRect().bottom ?? 0),
      );
    expect(top, `#${id} from the foot of the header`).toBeGreaterThanOrEqual(0);
    expect(top, `#${id} from the foot of the header`).toBeLessThan(40);
  }
  expect(problems.list).toEqual([]);
});

test("Tab from the top of the lesson reaches every figure, in the page's order", async ({
  page,
  problems,
}) => {
  await page.goto("./pl/");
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
