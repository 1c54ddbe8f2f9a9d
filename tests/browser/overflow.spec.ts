/**
 * No formula is cut off without a sign: every display formula and calculator box that is
 * wider than its box scrolls inside it, shows a scroll shadow, and can take the focus (so
 * the keyboard can scroll it too), on a phone and on a desktop, in both languages.
 */
import { expect, test } from "./fixtures";

for (const width of [360, 1280]) {
  for (const lang of ["pl", "en"] as const) {
    test(`at ${width} px (${lang}), a formula wider than its box scrolls, with a cue, and takes the focus`, async ({
      page,
      problems,
    }) => {
      await page.setViewportSize({ width, height: 900 });
      await page.emulateMedia({ reducedMotion: "reduce" });
      await page.goto(`./${lang}/`);
      // Every figure and exercise mounted, as a reader scrolling down meets them.
      for (const figure of await page.locator("#lesson [data-scene]").all()) {
        await figure.scrollIntoViewIfNeeded();
        await expect(figure).toHaveAttribute("data-mounted", "true");
      }
      for (const box of await page.locator("#lesson [data-exercise]").all()) {
        await box.scrollIntoViewIfNeeded();
        await expect(box).toHaveAttribute("data-seed", /\d+/);
      }
      const clipped = await page.evaluate(() => {
        const bad: string[] = [];
        const boxes = new Set<HTMLElement>();
        for (const math of document.querySelectorAll<HTMLElement>(".katex-display, .math-scroll")) {
          // The box that clips it: the nearest ancestor (or itself) that hides overflow sideways.
          let box: HTMLElement | null = math;
          while (box && getComputedStyle(box).overflowX === "visible") box = box.parentElement;
          if (box) boxes.add(box);
        }
        for (const box of boxes) {
          // KaTeX's last pixel or two past its box are no formula (markScrollable's allowance).
          if (box.scrollWidth - box.clientWidth <= 3) continue;
          const style = getComputedStyle(box);
          const scrolls = style.overflowX === "auto" || style.overflowX === "scroll";
          const cue = style.backgroundImage.includes("gradient");
          const focusable = box.tabIndex >= 0;
          if (!scrolls || !cue || !focusable)
            bad.push(
              `${box.className || box.tagName}: ${box.textContent?.slice(0, 40)} (scrolls ${scrolls}, cue ${cue}, focusable ${focusable})`,
            );
        }
        return bad;
      });
      expect(clipped).toEqual([]);
      expect(problems.list).toEqual([]);
    });
  }
}
