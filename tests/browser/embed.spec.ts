/**
 * Embedding, as an instructor does it: one figure per iframe, its state in the query, a
 * message to the course page on every change, and a clear word for every bad parameter.
 */
import { SCENE_IDS } from "../../src/scenes/registry";
import { axeViolations, expect, test } from "./fixtures";

for (const lang of ["pl", "en"] as const) {
  for (const id of SCENE_IDS) {
    test(`embed ${id} (${lang}) mounts, fits a small iframe and passes axe`, async ({ page, problems }) => {
      await page.setViewportSize({ width: 360, height: 560 });
      await page.emulateMedia({ reducedMotion: "reduce" });
      await page.goto(`./embed.html?scene=${id}&lang=${lang}`);
      await expect(page.locator("html")).toHaveAttribute("lang", lang);
      const figure = page.locator(`[data-scene="${id}"]`);
      await expect(figure).toHaveAttribute("data-mounted", "true");
      await expect(figure.locator('[role="status"]').first()).not.toBeEmpty();
      const link = page.locator("#embed-lesson-link");
      await expect(link).toHaveAttribute("href", new RegExp(`/${lang}/\\?scene=${id}.*#scene-${id}$`));
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      expect(overflow, "no sideways scrolling in a 360px iframe").toBeLessThanOrEqual(0);
      expect(await axeViolations(page)).toEqual([]);
      expect(problems.list).toEqual([]);
    });
  }
}

test("the documented rotation example gives (0, 1, 0)", async ({ page, problems }) => {
  await page.goto("./embed.html?scene=rotation&axis=0,0,1&angle=90&p=1,0,0&lang=en");
  await expect(page.locator('[data-scene="rotation"] [role="status"]').first()).toContainText("(0, 1, 0)");
  expect(problems.list).toEqual([]);
});

test("the documented product example reads the lecture's notation, typed by hand", async ({
  page,
  problems,
}) => {
  await page.goto("./embed.html?scene=product&a=[2,-2i+3j-4k]&b=[1,-2i+5j-6k]&lang=en");
  const figure = page.locator('[data-scene="product"]');
  await expect(figure.locator('[role="status"]').first()).toContainText("-41");
  await expect(page.locator("#embed-messages")).toBeEmpty();
  expect(problems.list).toEqual([]);
});

test("an unknown scene id lists the valid ones", async ({ page, problems }) => {
  await page.goto("./embed.html?scene=nope&lang=en");
  const alert = page.locator('[role="alert"]').filter({ hasText: "nope" });
  await expect(alert).toBeVisible();
  for (const id of SCENE_IDS) await expect(alert).toContainText(id);
  expect(problems.list).toEqual([]);
});

test("a figure whose code cannot be loaded says so, in the page's language", async ({ page, problems }) => {
  // As a dropped connection would: the figure's own file never arrives.
  await page.route(/\/assets\/between-[^/]*\.js$/, (route) => route.abort("aborted"));
  await page.goto("./embed.html?scene=between&lang=pl");
  await expect(page.locator("#embed-messages .scene-error")).toHaveText(
    "Nie udało się wczytać ilustracji. Sprawdź połączenie i odśwież stronę.",
  );
  await expect(page.locator('[data-scene="between"]')).not.toHaveAttribute("data-mounted", "true");
  expect(problems.list).toEqual([]);
});

test("bad parameters: a message in the page's language, defaults kept, nothing inserted as HTML", async ({
  page,
  problems,
}) => {
  const payload = encodeURIComponent("<img src=x onerror=alert(1)><script>alert(2)</script>");
  await page.goto(`./embed.html?scene=rotation&axis=0,0,0&angle=NaN&p=${payload}&lang=pl`);
  const messages = page.locator("#embed-messages");
  await expect(messages.locator(".scene-error")).toHaveCount(3);
  await expect(messages).toContainText("Parametr");
  await expect(page.locator("img[src=x], #embed script")).toHaveCount(0);
  const figure = page.locator('[data-scene="rotation"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  await expect(figure.locator('[role="status"]').first()).not.toBeEmpty();
  expect(problems.list).toEqual([]);
});

test("a lang= the site does not speak is said, in the language the page chose, on embeds and worksheets", async ({
  page,
  problems,
}) => {
  for (const path of [
    "embed.html?scene=rotation&",
    "embed.html?exercise=product&seed=5&",
    "worksheet.html?kinds=product&",
  ]) {
    await page.goto(`./${path}lang=${encodeURIComponent("<b>de</b>")}`);
    const message = page.locator(".scene-error").filter({ hasText: "“lang”" });
    await expect(message, path).toContainText("“<b>de</b>” is neither, so the page is in English.");
    await expect(page.locator(".scene-error b")).toHaveCount(0);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe("en");
  }
  expect(problems.list).toEqual([]);
});

test("the embed posts its state to the course page on every change", async ({ page, baseURL, problems }) => {
  await page.setContent(
    `<iframe id="f" title="figure" style="width:800px;height:700px" src="${baseURL}/embed.html?scene=rotation&lang=en"></iframe>`,
  );
  await page.evaluate(() => {
    const w = window as unknown as { received: unknown[] };
    w.received = [];
    window.addEventListener("message", (event) => w.received.push(event.data));
  });
  const frame = page.frameLocator("#f");
  await expect(frame.locator('[data-scene="rotation"]')).toHaveAttribute("data-mounted", "true");
  const slider = frame.locator('[data-scene="rotation"] input[type="range"]').first();
  await slider.focus();
  await slider.press("ArrowRight");
  await expect
    .poll(() =>
      page.evaluate(() =>
        (window as unknown as { received: { type: string; scene: string }[] }).received.filter(
          (m) => m.type === "quaternion-explainer:state" && m.scene === "rotation",
        ),
      ),
    )
    .not.toHaveLength(0);
  expect(problems.list).toEqual([]);
});

test("slerp's t slider follows Play at most 30 times a second and ends at 1", async ({ page, problems }) => {
  // A fake clock: frames come at 60 Hz whatever this machine manages, and performance.now()
  // is the frames' time.
  await page.clock.install();
  await page.goto("./embed.html?scene=slerp&lang=en&t=0.3");
  const canvas = page.locator('[data-scene="slerp"] canvas');
  await expect(async () => {
    await page.clock.runFor(100);
    expect(Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  }).toPass();
  // From here on the clock stands still but for runFor below, so performance.now() is exactly
  // the time of the frame that moved the slider.
  // A second ahead, not less: the page's clock runs on while this is sent, and on a busy
  // machine 100 ms had already passed ("Cannot fast-forward to the past").
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
  // Every value the slider shows from the click on, and when (its aria-valuetext follows it).
  await page.evaluate(() => {
    const slider = document.querySelector<HTMLInputElement>('.slerp-t input[type="range"]');
    const moves: [number, number][] = [];
    (window as unknown as { moves: typeof moves }).moves = moves;
    if (slider)
      new MutationObserver(() => moves.push([Number(slider.value), performance.now()])).observe(slider, {
        attributeFilter: ["aria-valuetext"],
      });
    (window as unknown as { framesBefore: number }).framesBefore = Number(
      document.querySelector("canvas")?.dataset.frames,
    );
    document.querySelector<HTMLButtonElement>('[data-action="play"]')?.click();
  });
  await page.clock.runFor(3000); // the playback takes 2.4 s
  const { moves, frames } = await page.evaluate(() => {
    const w = window as unknown as { moves: [number, number][]; framesBefore: number };
    return {
      moves: w.moves,
      frames: Number(document.querySelector("canvas")?.dataset.frames) - w.framesBefore,
    };
  });
  const values = moves.map(([value]) => value);
  expect(values.at(-1)).toBe(1);
  // It moves along the whole way, never backwards...
  expect(values.length).toBeGreaterThan(30);
  for (let n = 1; n < values.length; n++) expect(values[n]).toBeGreaterThan(values[n - 1]);
  // ...but at most every other frame (30 a second) while the figure draws every frame; only
  // the last move, onto 1, may come sooner.
  expect(frames).toBeGreaterThan(130);
  // (Following every frame, the moves came 16 ms apart.)
  for (let n = 1; n < moves.length - 1; n++) expect(moves[n][1] - moves[n - 1][1]).toBeGreaterThan(29);
  expect(problems.list).toEqual([]);
});

test("a keyboard user reaches the 3D view with Tab and turns it with the arrow keys", async ({
  page,
  problems,
}) => {
  await page.emulateMedia({ reducedMotion: "reduce" });
  await page.goto("./embed.html?scene=rotation&lang=en");
  const canvas = page.locator('[data-scene="rotation"] canvas');
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(0);
  // Tab from the top of the page until the view has the focus.
  for (let n = 0; n < 10; n++) {
    await page.keyboard.press("Tab");
    if (await page.locator(".three-stage").evaluate((stage) => stage === document.activeElement)) break;
  }
  await expect(page.locator(".three-stage")).toBeFocused();
  const before = await canvas.screenshot();
  const frames = Number(await canvas.getAttribute("data-frames"));
  const scrolled = await page.evaluate(() => window.scrollY);
  for (let n = 0; n < 3; n++) await page.keyboard.press("ArrowRight");
  await expect.poll(async () => Number(await canvas.getAttribute("data-frames"))).toBeGreaterThan(frames);
  expect(Buffer.compare(before, await canvas.screenshot()), "the picture turned").not.toBe(0);
  expect(await page.evaluate(() => window.scrollY), "the arrows did not scroll the page").toBe(scrolled);
  expect(problems.list).toEqual([]);
});
