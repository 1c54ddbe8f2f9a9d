/**
 * One page per language: readable with JavaScript off, named to search engines as a pair,
 * reached from the site's root and from every older address.
 */
import type { Page } from "@playwright/test";
import { LESSON_TEXT } from "../../src/lesson/render";
import { SECTIONS } from "../../src/lesson/sections";
import { expect, test } from "./fixtures";

/** KaTeX's visible text, with its minus signs and spaces made plain. */
const plainMath = (text: string): string => text.replace(/\u2212/g, "-").replace(/[\s\u200b]+/g, "");

async function visibleFormulas(page: Page): Promise<string[]> {
  return page.locator(".katex-html").evaluateAll((elements) =>
    elements
      .filter((element) => {
        const box = element.getBoundingClientRect();
        return box.width > 0 && box.height > 0 && getComputedStyle(element).visibility !== "hidden";
      })
      .map((element) => element.textContent ?? ""),
  );
}

for (const lang of ["pl", "en"] as const) {
  test.describe(`with JavaScript off (${lang})`, () => {
    test.use({ javaScriptEnabled: false });

    test("the whole lesson reads: every heading, the formulas, the lecture's worked example", async ({
      page,
      problems,
    }) => {
      await page.goto(`./${lang}/`);
      await expect(page.locator("html")).toHaveAttribute("lang", lang);
      await expect(page).toHaveTitle(LESSON_TEXT[lang].chrome.pageTitle);
      for (const section of SECTIONS) {
        const heading = page.locator(`#${section.id} h2`);
        await heading.scrollIntoViewIfNeeded();
        await expect(heading).toBeVisible();
        await expect(heading).toHaveText(LESSON_TEXT[lang].sections[section.id].title);
      }
      const formulas = await visibleFormulas(page);
      expect(formulas.length).toBeGreaterThanOrEqual(20);
      // q_a q_b = [-41, -4i + 9j - 20k], the last row of an aligned formula: KaTeX lays out its
      // columns one after the other, so the "[" comes before the row's right-hand column.
      const example = formulas
        .map(plainMath)
        .find((f) => f.startsWith("qaqb=") && f.endsWith("-41,-4i+9j-20k]"));
      expect(example, "the worked example q_a q_b").toBeDefined();
      expect(example).toContain("[");
      // Each figure says why it is not there; each exercise shows its problem, to do on paper.
      await expect(page.locator(".lesson-figure-note:not(.lesson-figure-waiting)").first()).toBeVisible();
      await expect(page.locator(".lesson-figure-waiting").first()).toBeHidden();
      const exercise = page.locator("[data-exercise]").first();
      await exercise.scrollIntoViewIfNeeded();
      await expect(exercise.locator("h3")).toBeVisible();
      await expect(exercise.locator("math").first()).toBeVisible();
      expect(problems.list).toEqual([]);
    });
  });
}

test.describe("the site's root with JavaScript off", () => {
  test.use({ javaScriptEnabled: false });
  test("shows the Polish lesson, with a plain link to the English one", async ({ page, problems }) => {
    await page.goto("./");
    await expect(page.locator("h1")).toHaveText("Kwaterniony i obroty w 3D");
    const english = page.locator('a[hreflang="en"]');
    await expect(english).toBeVisible();
    await english.click();
    await expect(page).toHaveURL(/\/en\/$/);
    await expect(page.locator("html")).toHaveAttribute("lang", "en");
    expect(problems.list).toEqual([]);
  });
});

test("each page names itself as canonical and the other as its alternate; x-default is the root", async ({
  page,
  baseURL,
  problems,
}) => {
  const root = new URL("/", baseURL).toString();
  const links: Record<string, Record<string, string>> = {};
  for (const lang of ["pl", "en"]) {
    await page.goto(`./${lang}/`);
    links[lang] = await page.evaluate(() => {
      const found: Record<string, string> = {};
      for (const link of document.querySelectorAll<HTMLLinkElement>(
        'link[rel="canonical"], link[rel="alternate"]',
      ))
        found[link.rel === "canonical" ? "canonical" : link.hreflang] = link.href;
      return found;
    });
  }
  for (const lang of ["pl", "en"]) {
    expect(links[lang].canonical).toBe(`${root}${lang}/`);
    expect(links[lang].pl).toBe(`${root}pl/`);
    expect(links[lang].en).toBe(`${root}en/`);
    expect(links[lang]["x-default"]).toBe(root);
  }
  expect(problems.list).toEqual([]);
});

test.describe("the site's root picks the reader's language", () => {
  test.use({ locale: "pl-PL" });
  test("Polish for a Polish browser, keeping an exercise link's problem", async ({ page, problems }) => {
    await page.goto("./?exercise=norm&seed=7");
    await expect(page).toHaveURL(/\/pl\/\?exercise=norm&seed=7$/);
    await expect(page.locator('[data-exercise="norm"]').first()).toHaveAttribute("data-seed", "7");
    expect(problems.list).toEqual([]);
  });
});

test("a fragment that names no id, or cannot be decoded, is only ignored", async ({ page, problems }) => {
  for (const fragment of ["#%", "#%E0%A4%A", "#no-such-section"]) {
    await page.goto(`./en/${fragment}`);
    await expect(page.locator("h1")).toHaveText(LESSON_TEXT.en.chrome.heading);
    await page.evaluate(() => window.dispatchEvent(new HashChangeEvent("hashchange")));
  }
  await page.waitForTimeout(500);
  expect(problems.list).toEqual([]);
});

test.describe("older addresses", () => {
  test.use({ locale: "en-GB" });
  for (const [what, address, lang] of [
    ["the lesson's own", "./index.html?lang=pl&scene=rotation&angle=45#scene-rotation", "pl"],
    ["a Link to this view", "./index.html?scene=rotation&angle=45&lang=en#scene-rotation", "en"],
    ["a page in the other language", "./pl/?lang=en&scene=rotation&angle=45#scene-rotation", "en"],
  ] as const) {
    test(`${what} lands on the ${lang} page with the same state`, async ({ page, problems }) => {
      await page.goto(address);
      await expect(page).toHaveURL(new RegExp(`/${lang}/\\?scene=rotation&angle=45#scene-rotation$`));
      await expect(page.locator("html")).toHaveAttribute("lang", lang);
      const figure = page.locator('[data-scene="rotation"]');
      await expect(figure).toHaveAttribute("data-mounted", "true");
      await expect(figure.locator('input[type="range"]').first()).toHaveValue("45");
      await expect(figure).toBeInViewport();
      expect(problems.list).toEqual([]);
    });
  }

  test("an exercise link with lang lands on that problem", async ({ page, problems }) => {
    await page.goto("./index.html?exercise=inverse&seed=123&lang=pl");
    await expect(page).toHaveURL(/\/pl\/\?exercise=inverse&seed=123$/);
    const box = page.locator('[data-exercise="inverse"]').first();
    await expect(box).toHaveAttribute("data-seed", "123");
    await expect(box).toBeInViewport();
    expect(problems.list).toEqual([]);
  });
});
