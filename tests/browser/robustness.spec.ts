/**
 * What a course server and a keyboard user put the site through: a sub-path, keys instead of
 * a mouse, and a WebGL context that the browser takes away and gives back.
 */
import { expect, test } from "./fixtures";

test("the built site works from a sub-path, every request staying under it", async ({
  page,
  baseURL,
  problems,
}) => {
  const origin = new URL(baseURL ?? "").origin;
  const prefix = "/course/quaternions";
  const outside: string[] = [];
  await page.route(`${origin}/**`, (route) => {
    const url = new URL(route.request().url());
    if (!url.pathname.startsWith(`${prefix}/`)) {
      outside.push(url.pathname);
      return route.abort();
    }
    url.pathname = url.pathname.slice(prefix.length);
    return route.continue({ url: url.toString() });
  });
  await page.goto(`${origin}${prefix}/en/`);
  const figure = page.locator('[data-scene="rotation"]');
  await figure.scrollIntoViewIfNeeded();
  await expect(figure).toHaveAttribute("data-mounted", "true");
  await expect(figure.locator("canvas")).toBeVisible();
  await page.goto(`${origin}${prefix}/embed.html?scene=product&lang=pl`);
  await expect(page.locator('[data-scene="product"]')).toHaveAttribute("data-mounted", "true");
  await expect(page.locator("#embed-lesson-link")).toHaveAttribute(
    "href",
    new RegExp(`${prefix}/pl/\\?scene=product`),
  );
  expect(outside, "requests outside the sub-path").toEqual([]);
  expect(problems.list).toEqual([]);
});

test("K plays, pauses and resumes an animation; . steps", async ({ page, problems }) => {
  await page.goto("./embed.html?scene=rotation&lang=en");
  const figure = page.locator('[data-scene="rotation"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const canvas = figure.locator("canvas");
  await expect(canvas).toBeVisible();
  const frames = async () => Number(await canvas.getAttribute("data-frames"));
  const slider = figure.locator('input[type="range"]').first();
  await slider.focus();
  // Let the figure's opening animation finish: the count stops growing.
  let idle = -1;
  await expect
    .poll(async () => {
      const before = await frames();
      await page.waitForTimeout(500);
      idle = await frames();
      return idle > 0 && idle === before;
    })
    .toBe(true);

  await page.keyboard.press("k");
  await expect.poll(frames, { timeout: 5000 }).toBeGreaterThan(idle + 2);
  await page.keyboard.press("k"); // pause
  await page.waitForTimeout(300);
  const paused = await frames();
  await page.waitForTimeout(700);
  expect(await frames(), "no frames while paused").toBe(paused);
  await page.keyboard.press("k"); // resume
  await expect.poll(frames, { timeout: 5000 }).toBeGreaterThan(paused);

  const readout = figure.locator(".fig-progress, [role='status']").first();
  const before = await readout.textContent();
  await page.keyboard.press(",");
  await expect(readout).not.toHaveText(before ?? "");
  expect(problems.list).toEqual([]);
});

test("a lost WebGL context is waited out and the figure draws again when it is restored", async ({
  page,
  problems,
}) => {
  await page.goto("./embed.html?scene=matrix&lang=en");
  const canvas = page.locator('[data-scene="matrix"] canvas');
  await expect(canvas).toBeVisible();
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  await canvas.evaluate((element) => {
    const gl = (element as HTMLCanvasElement).getContext("webgl2");
    const lose = gl?.getExtension("WEBGL_lose_context");
    (window as unknown as { lose: unknown }).lose = lose;
    lose?.loseContext();
  });
  await expect(page.locator('[data-scene="matrix"] [data-status="lost"]')).toHaveCount(1);
  const before = Number(await canvas.getAttribute("data-frames"));
  await page.evaluate(() =>
    (window as unknown as { lose: { restoreContext(): void } }).lose.restoreContext(),
  );
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(before);
  await expect(page.locator('[data-scene="matrix"] [data-status="live"]')).toHaveCount(1);
  expect(problems.list).toEqual([]);
});

test("dragging on a figure turns the view from the first press, with no more script to load", async ({
  page,
  problems,
}) => {
  const scripts: string[] = [];
  page.on("request", (request) => {
    if (request.resourceType() === "script") scripts.push(new URL(request.url()).pathname);
  });
  await page.goto("./embed.html?scene=matrix&lang=en");
  const canvas = page.locator('[data-scene="matrix"] canvas');
  await expect(canvas).toBeVisible();
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  const loadedBefore = scripts.length;
  const before = await canvas.screenshot();
  const drawn = Number(await canvas.getAttribute("data-frames"));

  // From near the left edge, away from p's drag handle, a slow horizontal drag.
  const box = await canvas.boundingBox();
  if (!box) throw new Error("no canvas box");
  const y = box.y + box.height * 0.8;
  await page.mouse.move(box.x + 20, y);
  await page.mouse.down();
  for (let step = 1; step <= 10; step += 1) {
    await page.mouse.move(box.x + 20 + step * 15, y);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();

  expect(scripts.length, "no script loaded for the drag").toBe(loadedBefore);
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(drawn);
  expect((await canvas.screenshot()).equals(before), "the picture turned").toBe(false);
  expect(problems.list).toEqual([]);
});
