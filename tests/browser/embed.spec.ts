/**
 * Embedding, as an instructor does it: one figure per iframe, its state in the query, a
 * message to the course page on every change, and a clear word for every bad parameter.
 */
import AxeBuilder from "@axe-core/playwright";
import { SCENE_IDS } from "../../src/scenes/registry";
import { expect, test } from "./fixtures";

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
      await expect(link).toHaveAttribute("href", new RegExp(`index\\.html\\?scene=${id}.*#scene-${id}$`));
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      expect(overflow, "no sideways scrolling in a 360px iframe").toBeLessThanOrEqual(0);
      const results = await new AxeBuilder({ page }).analyze();
      expect(results.violations.map((v) => v.id)).toEqual([]);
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
