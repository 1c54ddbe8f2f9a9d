/**
 * Every figure in the iframes instructors use: 380×520 (a phone-sized column), 640×480 and
 * 1000×600. In each, the figure's view is on screen without scrolling, nothing is drawn cut
 * off at its edges, the page does not scroll sideways, and every control can be reached and
 * is not covered by anything.
 */
import { SCENE_IDS } from "../../src/scenes/registry";
import { expect, test } from "./fixtures";
import { edgePixels } from "./pixels";

const FRAMES = [
  { width: 380, height: 520 },
  { width: 640, height: 480 },
  { width: 1000, height: 600 },
] as const;

test("a tall frame shows the formulas and no Show formulas button", async ({ page, problems }) => {
  await page.setViewportSize({ width: 1000, height: 900 });
  await page.goto("./embed.html?scene=rotation&lang=en");
  await expect(page.locator('[data-scene="rotation"]')).toHaveAttribute("data-mounted", "true");
  await expect(page.locator(".fig-numbers").first()).toBeVisible();
  await expect(page.getByRole("button", { name: "Show formulas" })).toBeHidden();
  expect(problems.list).toEqual([]);
});

test("in a short frame convert folds its formulas, but not its lines for engines nor its table", async ({
  page,
  problems,
}) => {
  await page.setViewportSize({ width: 700, height: 520 });
  await page.goto("./embed.html?scene=convert&lang=pl");
  const figure = page.locator('[data-scene="convert"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  await expect(page.getByRole("button", { name: "Pokaż wzory" })).toBeVisible();
  await expect(figure.locator(".fig-numbers").first()).toBeHidden();
  await expect(figure.getByRole("heading", { name: "Skopiuj do swojego silnika" })).toBeVisible();
  await expect(figure.getByRole("button", { name: /three\.js/ })).toBeVisible();
  await expect(figure.locator(".cv-conventions table")).toBeVisible();
  expect(problems.list).toEqual([]);
});

for (const frame of FRAMES) {
  test.describe(`a ${frame.width}×${frame.height} frame`, () => {
    for (const id of SCENE_IDS) {
      test(`${id}: visible without scrolling, nothing clipped, every control reachable`, async ({
        page,
        problems,
      }) => {
        await page.setViewportSize(frame);
        await page.emulateMedia({ reducedMotion: "reduce" });
        await page.goto(`./embed.html?scene=${id}&lang=pl`);
        const figure = page.locator(`[data-scene="${id}"]`);
        await expect(figure).toHaveAttribute("data-mounted", "true");
        const stage = figure.locator(".three-stage");
        // A 3D figure's view, or an HTML figure's first field.
        const shown = (await stage.count()) > 0 ? stage : figure.locator("input, textarea").first();
        if ((await stage.count()) > 0)
          await expect.poll(() => stage.locator("canvas").getAttribute("data-frames")).not.toBe("0");
        const box = await shown.boundingBox();
        expect(box, "the figure has a box").not.toBeNull();
        expect(box?.y ?? -1).toBeGreaterThanOrEqual(0);
        expect((box?.y ?? 0) + (box?.height ?? 0)).toBeLessThanOrEqual(frame.height);
        expect(
          await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth),
        ).toBeLessThanOrEqual(0);
        if ((await stage.count()) > 0) {
          // A split figure's two views each have edges: along the divider too.
          const split = figure.locator(".split-overlay");
          const stacked =
            (await split.count()) > 0 && (await split.getAttribute("class"))?.includes("split-stacked");
          const regions =
            (await split.count()) === 0
              ? undefined
              : stacked
                ? ([
                    [0, 0, 1, 0.5],
                    [0, 0.5, 1, 0.5],
                  ] as const)
                : ([
                    [0, 0, 0.5, 1],
                    [0.5, 0, 0.5, 1],
                  ] as const);
          expect(await edgePixels(page, stage, regions), "pixels drawn at the view's edges").toBe(0);
        }
        const unreachable = await page.evaluate(() => {
          const bad: string[] = [];
          for (const control of document.querySelectorAll<HTMLElement>(
            "#embed input, #embed button, #embed select, #embed textarea, #embed a",
          )) {
            if (control.closest("[hidden]") || control.getClientRects().length === 0) continue;
            if (getComputedStyle(control).visibility === "hidden") continue;
            control.scrollIntoView({ block: "center", inline: "center" });
            const r = control.getBoundingClientRect();
            const x = Math.min(Math.max(r.left + r.width / 2, 0), window.innerWidth - 1);
            const y = Math.min(Math.max(r.top + r.height / 2, 0), window.innerHeight - 1);
            const hit = document.elementFromPoint(x, y);
            const label = control.id ? document.querySelector(`label[for="${control.id}"]`) : null;
            const ok =
              r.width > 0 &&
              r.height > 0 &&
              r.left >= -1 &&
              r.right <= window.innerWidth + 1 &&
              hit !== null &&
              (control.contains(hit) || hit.contains(control) || (label?.contains(hit) ?? false));
            if (!ok)
              bad.push(
                `${control.tagName.toLowerCase()} ${control.getAttribute("aria-label") ?? control.textContent?.trim().slice(0, 30) ?? ""}`,
              );
          }
          return bad;
        });
        expect(unreachable, "controls that cannot be reached or are covered").toEqual([]);
        expect(problems.list).toEqual([]);
      });
    }

    test("the layout of a short frame: formulas folded, views stacked when narrow, controls beside when wide", async ({
      page,
      problems,
    }) => {
      await page.setViewportSize(frame);
      await page.goto("./embed.html?scene=noncommutative&lang=en");
      const figure = page.locator('[data-scene="noncommutative"]');
      await expect(figure).toHaveAttribute("data-mounted", "true");
      const overlay = figure.locator(".split-overlay");
      if (frame.width < 560) await expect(overlay).toHaveClass(/split-stacked/);
      else await expect(overlay).not.toHaveClass(/split-stacked/);
      const stage = await figure.locator(".three-stage").boundingBox();
      const controls = await figure.locator(".fig-controls").first().boundingBox();
      if (frame.width >= 760)
        expect(controls?.x ?? 0).toBeGreaterThanOrEqual((stage?.x ?? 0) + (stage?.width ?? 0));
      else expect(controls?.y ?? 0).toBeGreaterThanOrEqual((stage?.y ?? 0) + (stage?.height ?? 0));
      const numbers = figure.locator(".fig-numbers").first();
      const toggle = page.getByRole("button", { name: "Show formulas" });
      await expect(numbers).toBeHidden();
      await expect(toggle).toHaveAttribute("aria-expanded", "false");
      await toggle.click();
      await expect(numbers).toBeVisible();
      await expect(page.getByRole("button", { name: "Hide formulas" })).toHaveAttribute(
        "aria-expanded",
        "true",
      );
      expect(problems.list).toEqual([]);
    });
  });
}

test.describe("long vectors stay in view", () => {
  for (const query of [
    "scene=rotation&axis=0,1,1&angle=60&p=1,2,3",
    "scene=rotation&p=10,0,0",
    "scene=matrix&p=10,0,0",
  ]) {
    for (const size of [
      { width: 360, height: 740 },
      { width: 1000, height: 900 },
    ]) {
      test(`${query} at ${size.width}×${size.height}: nothing drawn at the view's edges`, async ({
        page,
        problems,
      }) => {
        await page.setViewportSize(size);
        await page.emulateMedia({ reducedMotion: "reduce" });
        await page.goto(`./embed.html?${query}&lang=en`);
        const id = /scene=(\w+)/.exec(query)?.[1] ?? "";
        const figure = page.locator(`[data-scene="${id}"]`);
        await expect(figure).toHaveAttribute("data-mounted", "true");
        const stage = figure.locator(".three-stage");
        await expect.poll(() => stage.locator("canvas").getAttribute("data-frames")).not.toBe("0");
        expect(await edgePixels(page, stage), "pixels drawn at the view's edges").toBe(0);
        expect(problems.list).toEqual([]);
      });
    }
  }
});

test("in a wide, short frame a control beside the view takes the focus without the frame scrolling", async ({
  page,
  problems,
}) => {
  await page.setViewportSize({ width: 1000, height: 520 });
  await page.goto("./embed.html?scene=rotation&lang=en");
  const figure = page.locator('[data-scene="rotation"]');
  await expect(figure.locator("canvas")).toBeVisible();
  // The reader has scrolled the column of controls; the view stays beside it.
  await page.evaluate(() => window.scrollBy(0, 150));
  const scrolled = await page.evaluate(() => window.scrollY);
  expect(scrolled).toBeGreaterThan(0);
  const field = figure.locator("fieldset input").last();
  const view = await figure.locator(".fig-view").boundingBox();
  const box = await field.boundingBox();
  expect((box?.x ?? 0) >= (view?.x ?? 0) + (view?.width ?? 0), "the field is beside the view").toBe(true);
  expect((box?.y ?? 0) > 0 && (box?.y ?? 0) + (box?.height ?? 0) < 520, "the field is in the frame").toBe(
    true,
  );
  await field.focus();
  await page.waitForTimeout(100);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
  expect(problems.list).toEqual([]);
});
