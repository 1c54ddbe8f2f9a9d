/**
 * Light and dark: the lesson follows the system setting until the reader presses the switch,
 * keeps the choice across a reload and the other language's page, and makes its figures again
 * in the same state with the dark palette; embeds take `theme=`; axe finds no contrast
 * problems in the dark theme (the light one is checked by the lesson's and embeds' own tests).
 */
import type { Page } from "@playwright/test";
import { SCENE_IDS } from "../../src/scenes/registry";
import { CHOSEN_THEME_KEY } from "../../src/ui/theme";
import { axeViolations, expect, test } from "./fixtures";
import { meanLightness } from "./pixels";

const DARK_PAPER = "rgb(21, 24, 28)";
const LIGHT_PAPER = "rgb(255, 255, 255)";
const paper = (page: Page): Promise<string> =>
  page.evaluate(() => getComputedStyle(document.body).backgroundColor);

/** The elements of `scope` whose text is in `ink`. */
function inInk(page: Page, scope: string, ink: string): Promise<string[]> {
  return page.evaluate(
    ({ scope, ink }) =>
      [...document.querySelectorAll(`${scope}, ${scope} *`)]
        .filter((element) => getComputedStyle(element).color === ink)
        .map((element) => `${element.tagName.toLowerCase()}.${element.getAttribute("class") ?? ""}`)
        .slice(0, 10),
    { scope, ink },
  );
}

test("the switch turns the lesson dark, figures included, and the choice is kept", async ({
  page,
  problems,
}) => {
  await page.emulateMedia({ colorScheme: "light" });
  await page.goto("./pl/?scene=rotation&angle=60#scene-rotation");
  const figure = page.locator('[data-scene="rotation"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const stage = figure.locator(".three-view").first();
  await expect(stage).toHaveAttribute("data-status", "live");
  await page.waitForTimeout(500);
  const lightView = await meanLightness(page, stage);
  expect(lightView).toBeGreaterThan(0.8);

  const toggle = page.getByRole("button", { name: "Ciemny motyw" });
  await expect(toggle).toHaveAttribute("aria-pressed", "false");
  const lightStage = await stage.elementHandle();
  await toggle.click();
  await expect(toggle).toHaveAttribute("aria-pressed", "true");
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  expect(await meanLightness(page, page.locator(".lesson-title"))).toBeLessThan(0.35);
  // The figure is made again: same state, drawn on a dark page with the dark palette.
  await expect.poll(() => lightStage?.evaluate((element) => element.isConnected)).toBe(false);
  await expect(figure.locator(".three-view").first()).toHaveAttribute("data-status", "live");
  await expect(figure.locator('[role="status"]').first()).toContainText("60");
  await page.waitForTimeout(500);
  expect(await meanLightness(page, figure.locator(".three-view").first())).toBeLessThan(0.3);

  // Kept across a reload, on the worksheet and on the other language's page, though the
  // system says light.
  await page.goto("./worksheet.html?kinds=product&count=1&seed=3&lang=pl");
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  expect(await paper(page)).toBe(DARK_PAPER);
  await page.goBack();
  await page.reload();
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  await page.getByRole("link", { name: "English" }).click();
  await expect(page).toHaveURL(/\/en\//);
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  const english = page.getByRole("button", { name: "Dark theme" });
  await expect(english).toHaveAttribute("aria-pressed", "true");
  await english.click();
  await expect(page.locator("html")).toHaveAttribute("data-theme", "light");
  expect(await meanLightness(page, page.locator(".lesson-title"))).toBeGreaterThan(0.8);
  expect(problems.list).toEqual([]);
});

test("with reduced motion too, the switch leaves no text of a figure in the other theme’s ink", async ({
  page,
  problems,
}) => {
  // Reduced motion, so no animation restyles the figure each frame and hides what is left over.
  await page.emulateMedia({ colorScheme: "light", reducedMotion: "reduce" });
  await page.goto("./pl/?scene=noncommutative#scene-noncommutative");
  const figure = '[data-scene="noncommutative"]';
  await expect(page.locator(figure)).toHaveAttribute("data-mounted", "true");
  const lightInk = await page.evaluate(() => getComputedStyle(document.body).color);
  await page.getByRole("button", { name: "Ciemny motyw" }).click();
  // A figure made again in the same task as the change kept the light theme's ink on the
  // dark page for most of a second. Read only at these times: reading styles while the page
  // changes theme changes what Chromium does.
  for (const wait of [300, 700]) {
    await page.waitForTimeout(wait);
    expect(await inInk(page, figure, lightInk)).toEqual([]);
  }
  expect(problems.list).toEqual([]);
});

test("without a choice the lesson follows the system's dark setting, and prints light", async ({
  page,
  problems,
}) => {
  await page.emulateMedia({ colorScheme: "dark" });
  await page.goto("./en/");
  await expect(page.getByRole("button", { name: "Dark theme" })).toHaveAttribute("aria-pressed", "true");
  expect(await page.locator("html").getAttribute("data-theme")).toBeNull();
  expect(await meanLightness(page, page.locator(".lesson-title"))).toBeLessThan(0.35);
  await page.emulateMedia({ colorScheme: "dark", media: "print" });
  expect(await paper(page)).toBe(LIGHT_PAPER);
  expect(problems.list).toEqual([]);
});

test("an embed takes theme=dark or theme=light over the system's setting, and says so of a bad value", async ({
  page,
  problems,
}) => {
  await page.emulateMedia({ colorScheme: "light" });
  await page.goto("./embed.html?scene=matrix&theme=dark&lang=en");
  await expect(page.locator('[data-scene="matrix"]')).toHaveAttribute("data-mounted", "true");
  expect(await paper(page)).toBe(DARK_PAPER);

  await page.emulateMedia({ colorScheme: "dark" });
  await page.goto("./embed.html?scene=matrix&theme=light&lang=en");
  await expect(page.locator('[data-scene="matrix"]')).toHaveAttribute("data-mounted", "true");
  expect(await paper(page)).toBe(LIGHT_PAPER);

  await page.goto("./embed.html?scene=matrix&theme=<b>purple</b>&lang=pl");
  const message = page.locator(".scene-error");
  await expect(message).toContainText("„theme”");
  await expect(message).toContainText("<b>purple</b>");
  expect(await page.locator(".scene-error b").count()).toBe(0);
  expect(await paper(page)).toBe(DARK_PAPER);
  expect(problems.list).toEqual([]);
});

/** Where public/theme.js runs in the page's <head>: "first" is a plain script before any style. */
const themeScriptPlace = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const head = [...document.head.children];
    const at = head.findIndex((e) => e.matches('script[src$="theme.js"]'));
    if (at < 0) return "missing";
    const script = head[at] as HTMLScriptElement;
    if (script.async || script.defer || script.type !== "") return "deferred";
    const styled = head.findIndex((e) => e.matches('link[rel="stylesheet"], style, script[type="module"]'));
    return styled >= 0 && styled < at ? "after a style or a module" : "first";
  });

test("a chosen theme is on the page before any module runs, so nothing is styled in the other", async ({
  page,
}) => {
  // Every module answers with nothing: what is left is public/theme.js and the stylesheets.
  await page.route("**/assets/*.js", (route) =>
    route.fulfill({ status: 200, contentType: "text/javascript", body: "" }),
  );
  await page.emulateMedia({ colorScheme: "light" });
  await page.goto("./embed.html?scene=rotation&theme=dark&lang=pl");
  expect(await themeScriptPlace(page)).toBe("first");
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  expect(await paper(page)).toBe(DARK_PAPER);
  await page.goto("./embed.html?scene=rotation&theme=sepia&lang=pl");
  expect(await page.locator("html").getAttribute("data-theme")).toBeNull();
  expect(await paper(page)).toBe(LIGHT_PAPER);

  await page.evaluate((key) => localStorage.setItem(key, "dark"), CHOSEN_THEME_KEY);
  for (const address of ["./pl/", "./en/", "./worksheet.html?kinds=product&count=1&seed=3&lang=pl"]) {
    await page.goto(address);
    expect(await themeScriptPlace(page), address).toBe("first");
    await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
    expect(await paper(page)).toBe(DARK_PAPER);
  }
});

for (const id of SCENE_IDS) {
  test(`embed ${id} in the dark theme passes axe`, async ({ page, problems }) => {
    await page.emulateMedia({ reducedMotion: "reduce" });
    await page.goto(`./embed.html?scene=${id}&theme=dark&lang=pl`);
    await expect(page.locator(`[data-scene="${id}"]`)).toHaveAttribute("data-mounted", "true");
    expect(await axeViolations(page)).toEqual([]);
    expect(problems.list).toEqual([]);
  });
}

test("the lesson in the dark theme passes axe", async ({ page, problems }) => {
  test.setTimeout(240_000);
  await page.emulateMedia({ colorScheme: "dark" });
  await page.goto("./pl/");
  const figures = page.locator("#lesson [data-scene]");
  for (const figure of await figures.all()) {
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute("data-mounted", "true");
  }
  for (const exercise of await page.locator("#lesson [data-exercise]").all()) {
    await exercise.scrollIntoViewIfNeeded();
  }
  expect(await axeViolations(page, ".katex")).toEqual([]);
  expect(problems.list).toEqual([]);
});
