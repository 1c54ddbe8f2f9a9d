/**
 * Printing the lesson: what is for the screen (controls, buttons, hints, answer fields) stays
 * off the paper; each 3D figure that has loaded prints a picture in place of its canvas (which
 * prints blank), taken on beforeprint; "Print with the figures" loads every figure first; the
 * exercises print their problems.
 */

import { LESSON_TEXT } from "../../src/lesson/render";
import { SECTIONS } from "../../src/lesson/sections";
import { expect, test } from "./fixtures";

/** The titles of a PDF's outline (Chromium writes one entry per heading), decoded. */
function outlineTitles(pdf: Buffer): string[] {
  const text = pdf.toString("latin1");
  const titles: string[] = [];
  for (const match of text.matchAll(/\/Title\s*(<[0-9A-Fa-f\s]*>|\((?:\\.|[^\\)])*\))/g)) {
    const raw = match[1];
    if (raw.startsWith("<")) {
      const hex = raw.slice(1, -1).replace(/\s/g, "");
      const bytes = Buffer.from(hex, "hex");
      // UTF-16BE with a byte-order mark.
      const units: number[] = [];
      for (let n = 2; n + 1 < bytes.length; n += 2) units.push(bytes.readUInt16BE(n));
      titles.push(String.fromCharCode(...units));
    } else {
      titles.push(raw.slice(1, -1).replace(/\\(.)/g, "$1"));
    }
  }
  return titles;
}

test("the printed lesson holds every section's heading, the figures' pictures and the problems, and no controls", async ({
  page,
  problems,
}) => {
  test.setTimeout(180_000);
  await page.goto("./en/");
  // The 3D figures the reader has scrolled past, each mounted with a view of its own.
  const figures = page.locator("#lesson [data-scene]");
  for (const figure of await figures.all()) {
    await figure.scrollIntoViewIfNeeded();
    await expect(figure).toHaveAttribute("data-mounted", "true");
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  const openBefore = () =>
    page
      .locator("#lesson details:not(.exercise-solution)")
      .evaluateAll((all) => all.map((d) => (d as HTMLDetailsElement).open));
  const before = await openBefore();
  expect(before.includes(false)).toBe(true);
  // As a browser prints: beforeprint, then the print layout.
  await page.evaluate(() => window.dispatchEvent(new Event("beforeprint")));
  await page.emulateMedia({ media: "print" });

  // Every view prints, with its context or without one (given up to a figure nearer the top).
  const stills = page.locator(".three-still");
  const live = await page.locator(".three-view").count();
  expect(await page.locator(".three-view[data-status='waiting']").count()).toBeGreaterThan(0);
  await expect(stills).toHaveCount(live);
  for (const still of await stills.all()) {
    await expect(still).toBeVisible();
    // A picture with something drawn: a PNG larger than an empty canvas's.
    expect((await still.getAttribute("src"))?.length ?? 0).toBeGreaterThan(5_000);
  }
  // Nothing to press on paper; the problems are there, without their fields.
  // The multiplication table's cells are buttons on the screen and the table itself on paper.
  for (const selector of [
    "input",
    "button:not(.units-cell)",
    ".fig-hint",
    ".key-hint",
    ".calc-hint",
    ".share-tools",
    ".exercise-form",
  ]) {
    const shown = await page
      .locator(`#lesson ${selector}`)
      .evaluateAll((elements) => elements.filter((e) => (e as HTMLElement).offsetParent !== null).length);
    expect(shown, `${selector} printed`).toBe(0);
  }
  await expect(page.locator(".exercise-statement").first()).toBeVisible();
  const cells = page.locator(".units-cell");
  expect(await cells.count()).toBe(16);
  for (const cell of await cells.all()) await expect(cell).not.toBeEmpty();
  await expect(cells.first()).toBeVisible();
  // Folded explanations print open, and fold again after printing.
  expect(await openBefore()).toEqual(before.map(() => true));

  const pdf = await page.pdf({ format: "A4", outline: true, tagged: true, printBackground: true });
  const titles = outlineTitles(pdf).map((title) => title.replace(/\s+/g, " ").trim());
  for (const section of SECTIONS) {
    expect(titles, section.id).toContain(LESSON_TEXT.en.sections[section.id].title);
  }
  const images = pdf.toString("latin1").match(/\/Subtype\s*\/Image/g)?.length ?? 0;
  expect(images, "pictures in the PDF").toBeGreaterThanOrEqual(live);

  await page.evaluate(() => window.dispatchEvent(new Event("afterprint")));
  await expect(stills).toHaveCount(0);
  expect(await openBefore()).toEqual(before);
  expect(problems.list).toEqual([]);
});

for (const lang of ["pl", "en"] as const) {
  test(`"Print with the figures" loads every figure, then prints each 3D view as a picture (${lang})`, async ({
    page,
    problems,
  }) => {
    test.setTimeout(180_000);
    await page.goto(`./${lang}/`);
    // As the browser's print dialog would: beforeprint at once, then the pictures are what prints.
    await page.evaluate(() => {
      const counted = window as unknown as { printed: number; pictures: number };
      counted.printed = 0;
      window.print = () => {
        counted.printed += 1;
        window.dispatchEvent(new Event("beforeprint"));
        counted.pictures = document.querySelectorAll(".three-still").length;
      };
    });
    // Nothing scrolled to yet: the figures below the first screen have not loaded.
    const figures = page.locator("#lesson [data-scene]");
    const all = await figures.count();
    expect(await page.locator("#lesson [data-scene][data-mounted]").count()).toBeLessThan(all);

    await page
      .getByRole("button", { name: lang === "pl" ? "Drukuj z ilustracjami" : "Print with the figures" })
      .click();
    await page.waitForFunction(() => (window as unknown as { printed: number }).printed === 1, undefined, {
      timeout: 120_000,
    });
    await expect(page.locator("#lesson [data-scene][data-mounted]")).toHaveCount(all);
    // The nine 3D figures (rotation to between), one view each; the split figures draw both
    // halves with one renderer.
    const views = await page.locator(".three-view").count();
    expect(views).toBeGreaterThanOrEqual(9);
    expect(await page.evaluate(() => (window as unknown as { pictures: number }).pictures)).toBe(views);

    await page.emulateMedia({ media: "print" });
    const stills = page.locator(".three-still");
    await expect(stills).toHaveCount(views);
    for (const still of await stills.all()) {
      await expect(still).toBeVisible();
      expect((await still.getAttribute("src"))?.length ?? 0).toBeGreaterThan(5_000);
    }
    const pdf = await page.pdf({ format: "A4", printBackground: true });
    const images = pdf.toString("latin1").match(/\/Subtype\s*\/Image/g)?.length ?? 0;
    expect(images, "pictures in the PDF").toBeGreaterThanOrEqual(views);
    // The button itself stays off the paper.
    await expect(page.locator(".print-tools")).toBeHidden();
    expect(problems.list).toEqual([]);
  });
}
