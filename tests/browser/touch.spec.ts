/**
 * A 3D view on a touch screen: most of a phone's width, so one finger up or down on it must
 * scroll the page as anywhere else, while a finger on a handle drags the point it holds.
 */
import type { CDPSession, Locator, Page } from "@playwright/test";
import { expect, test } from "./fixtures";

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

/** One finger from (x, y) by (dx, dy), in twelve moves, as Chromium's touch input. */
async function swipe(
  cdp: CDPSession,
  page: Page,
  x: number,
  y: number,
  dx: number,
  dy: number,
): Promise<void> {
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y }] });
  for (let n = 1; n <= 12; n += 1) {
    await cdp.send("Input.dispatchTouchEvent", {
      type: "touchMove",
      touchPoints: [{ x: x + (dx * n) / 12, y: y + (dy * n) / 12 }],
    });
    await page.waitForTimeout(16);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
}

/** The Polish lesson scrolled to a figure (rotation unless told), once its view has drawn. */
async function lessonFigure(page: Page, scene = "rotation") {
  await page.goto("./pl/");
  const figure = page.locator(`[data-scene="${scene}"]`);
  await figure.scrollIntoViewIfNeeded();
  const canvas = figure.locator("canvas");
  await expect(canvas).toBeVisible();
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  return { figure, canvas };
}

test("one finger up a 3D view scrolls the page; on p's handle it drags p, and the page stays", async ({
  page,
  problems,
}) => {
  const { figure, canvas } = await lessonFigure(page);
  const box = await canvas.boundingBox();
  if (!box) throw new Error("no canvas box");
  const cdp = await page.context().newCDPSession(page);

  // Near the bottom-left corner, away from the vector and its handle.
  const before = await page.evaluate(() => window.scrollY);
  // Once the figure's first animation and framing are over, nothing draws but a change.
  let frames = -1;
  await expect
    .poll(
      async () => {
        const now = Number(await canvas.getAttribute("data-frames"));
        const still = now === frames;
        frames = now;
        return still;
      },
      { intervals: [600] },
    )
    .toBe(true);
  await swipe(cdp, page, box.x + box.width * 0.12, box.y + box.height * 0.88, 0, -200);
  await expect
    .poll(() => page.evaluate(() => window.scrollY), "the page scrolled")
    .toBeGreaterThan(before + 100);
  // The first moves of a scroll reach the view before the browser takes them: it must not tilt.
  expect(Number(await canvas.getAttribute("data-frames")), "the view was not redrawn").toBe(frames);

  // Find p's handle as a mouse finds it (the stage marks it grabbable), then drag it upwards.
  await figure.scrollIntoViewIfNeeded();
  const stage = figure.locator(".three-stage");
  const at = await canvas.boundingBox();
  if (!at) throw new Error("no canvas box");
  let handle: { x: number; y: number } | undefined;
  for (let row = 1; row < 14 && !handle; row += 1) {
    for (let column = 1; column < 14 && !handle; column += 1) {
      const point = { x: at.x + (at.width * column) / 14, y: at.y + (at.height * row) / 14 };
      await page.mouse.move(point.x, point.y);
      if (await stage.evaluate((element) => element.classList.contains("three-grabbable"))) handle = point;
    }
  }
  if (!handle) throw new Error("p's handle was not found");
  const readout = figure.locator('[role="status"]').first();
  const said = await readout.textContent();
  // Figures and exercises that the first swipe brought near have mounted by now; the page
  // grows around them no more (a touch scroll would move it by the swipe's 60 px).
  await page.waitForTimeout(500);
  const scrolled = await page.evaluate(() => window.scrollY);
  await swipe(cdp, page, handle.x, handle.y, 0, -60);
  await expect(readout, "p moved").not.toHaveText(said ?? "");
  const now = await page.evaluate(() => window.scrollY);
  expect(Math.abs(now - scrolled), "the page did not scroll").toBeLessThan(10);
  expect(problems.list).toEqual([]);
});

test("one finger sideways turns the view, two fingers moving apart zoom it, and the page stays", async ({
  page,
  problems,
}) => {
  const { canvas } = await lessonFigure(page);
  const box = await canvas.boundingBox();
  if (!box) throw new Error("no canvas box");
  const cdp = await page.context().newCDPSession(page);
  // Figures that came near have mounted by now; the page grows around them no more.
  await page.waitForTimeout(500);
  const scrolled = await page.evaluate(() => window.scrollY);
  const picture = async () => canvas.screenshot();
  const settled = async (frames: number) =>
    expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(frames);

  let before = await picture();
  let frames = Number(await canvas.getAttribute("data-frames"));
  await swipe(cdp, page, box.x + box.width * 0.15, box.y + box.height * 0.85, 120, 0);
  await settled(frames);
  expect((await picture()).equals(before), "one finger sideways turned the view").toBe(false);

  before = await picture();
  frames = Number(await canvas.getAttribute("data-frames"));
  const y = box.y + box.height * 0.85;
  const left = box.x + box.width * 0.35;
  const right = box.x + box.width * 0.65;
  await cdp.send("Input.dispatchTouchEvent", {
    type: "touchStart",
    touchPoints: [
      { x: left, y, id: 1 },
      { x: right, y, id: 2 },
    ],
  });
  for (let n = 1; n <= 12; n += 1) {
    await cdp.send("Input.dispatchTouchEvent", {
      type: "touchMove",
      touchPoints: [
        { x: left - 4 * n, y, id: 1 },
        { x: right + 4 * n, y, id: 2 },
      ],
    });
    await page.waitForTimeout(16);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await settled(frames);
  expect((await picture()).equals(before), "two fingers zoomed the view").toBe(false);
  const now = await page.evaluate(() => window.scrollY);
  expect(Math.abs(now - scrolled), "the page did not scroll").toBeLessThan(10);
  expect(await page.evaluate(() => window.visualViewport?.scale), "nor did the browser zoom it").toBe(1);
  expect(problems.list).toEqual([]);
});

test("a touch screen is not told of keys: the play keys' hint is hidden, and shown to a mouse", async ({
  page,
  browser,
  problems,
}) => {
  const { figure } = await lessonFigure(page);
  const hint = figure.locator(".key-hint");
  await expect(hint).toHaveCount(1);
  await expect(hint).toBeHidden();
  expect(problems.list).toEqual([]);

  // A new page in this file inherits its touch screen unless told otherwise.
  const desktop = await browser.newPage({
    viewport: { width: 1280, height: 900 },
    hasTouch: false,
    isMobile: false,
  });
  await desktop.goto(page.url());
  await desktop.locator('[data-scene="rotation"]').scrollIntoViewIfNeeded();
  await expect(desktop.locator('[data-scene="rotation"] .key-hint')).toBeVisible();
  await desktop.close();
});

/** The view just under the lesson's header and wholly above `control`, both on the screen. */
async function expectViewAbove(page: Page, canvas: Locator, control: Locator): Promise<void> {
  const header = await page.locator(".lesson-header").boundingBox();
  const view = await canvas.boundingBox();
  const below = await control.boundingBox();
  if (!header || !view || !below) throw new Error("no box");
  expect(view.y, "the view under the header").toBeGreaterThanOrEqual(header.y + header.height - 1);
  expect(view.y + view.height, "the view on the screen with the control").toBeLessThan(below.y);
}

test("on a phone a figure of two views keeps both at the top, side by side, while its t slider is moved far below", async ({
  page,
  problems,
}) => {
  const { figure, canvas } = await lessonFigure(page, "slerp");
  // t, the figure's last slider: well over a screen below the top of the views.
  const t = figure.locator('input[type="range"]').last();
  await t.evaluate((element) => element.scrollIntoView({ block: "end" }));
  await expect(figure.locator(".split-overlay")).not.toHaveClass(/split-stacked/);
  await expectViewAbove(page, canvas, t);
  // The slider moves the figure the reader sees: the views are redrawn.
  const frames = Number(await canvas.getAttribute("data-frames"));
  await t.focus();
  await t.press("ArrowRight");
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(frames);
  expect(problems.list).toEqual([]);
});

test("on a phone the view stays at the top while its controls scroll beneath, and a control that takes the focus is never under it", async ({
  page,
  problems,
}) => {
  const { figure, canvas } = await lessonFigure(page);
  // The angle slider, some 800 px below the top of the view, at the bottom of the screen.
  const slider = figure.locator('input[type="range"]');
  await slider.evaluate((element) => element.scrollIntoView({ block: "end" }));
  await expectViewAbove(page, canvas, slider);

  // The axis's first field, scrolled to where the view covers it, then focused.
  const field = figure.locator("fieldset input").first();
  await field.evaluate((element) => {
    const box = element.getBoundingClientRect();
    window.scrollBy(0, box.top - 200);
  });
  await field.focus();
  await expect
    .poll(() =>
      field.evaluate((element) => {
        const box = element.getBoundingClientRect();
        return document.elementFromPoint(box.left + box.width / 2, box.top + box.height / 2) === element;
      }),
    )
    .toBe(true);
  expect(problems.list).toEqual([]);
});
