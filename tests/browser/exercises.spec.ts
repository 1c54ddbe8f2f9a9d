/**
 * The exercises on the built lesson page, in real Chromium: for every kind, the problem linked
 * by `?exercise=KIND&seed=7` is read off the page (its data-problem), answered with the
 * Quaternion module the way a student with a calculator would (tests/exercises/expected.ts),
 * typed in the lecture's notation and checked with Enter. Plus: unreadable answers in Polish,
 * −q for a rotation, "new problem" and the address, progress across a reload, and a phone
 * width without sideways scrolling. Every test fails on any console error (./fixtures).
 */
import type { Locator, Page } from "@playwright/test";
import { KIND_IDS } from "../../src/exercises/kinds";
import { Quaternion } from "../../src/math/quaternion";
import { type Answers, expectedAnswers, type ProblemData, typedAnswer } from "../exercises/expected";
import { expect, test } from "./fixtures";

type Shape = "quaternion" | "vector" | "number" | "row" | "choice";

/** Opens a linked problem and waits until the lazily loaded exercise has mounted. */
async function openExercise(page: Page, kind: string, seed: number, lang: "pl" | "en"): Promise<Locator> {
  await page.goto(`./${lang}/?exercise=${kind}&seed=${seed}`);
  const box = page.locator(`[data-exercise="${kind}"]`).first();
  await expect(box).toHaveAttribute("data-seed", String(seed));
  return box;
}

async function problemData(box: Locator): Promise<ProblemData> {
  const text = await box.getAttribute("data-problem");
  expect(text, "the exercise publishes its problem").not.toBeNull();
  return JSON.parse(text as string) as ProblemData;
}

/** Types `answers` into every part of the exercise: text fields and yes/no radios. */
async function typeAnswers(box: Locator, answers: Answers): Promise<void> {
  const parts = box.locator(".exercise-part");
  const count = await parts.count();
  expect(count).toBeGreaterThan(0);
  for (let n = 0; n < count; n++) {
    const part = parts.nth(n);
    const id = (await part.getAttribute("data-part")) as string;
    const shape = (await part.getAttribute("data-shape")) as Shape;
    const answer = answers[id];
    expect(answer, `an answer for part ${id}`).toBeDefined();
    if (shape === "choice") {
      await part.locator(`input[value="${answer ? "yes" : "no"}"]`).check();
    } else {
      await part.locator('input[type="text"]').fill(typedAnswer(answer as number[], shape));
    }
  }
}

test.describe("every exercise kind, linked by the address", () => {
  for (const kind of KIND_IDS) {
    test(`${kind}: the problem of seed 7, answered from its data, is correct`, async ({ page, problems }) => {
      const box = await openExercise(page, kind, 7, "en");
      await expect(box).toBeInViewport();
      // The first answer field has the focus, ready to type.
      await expect(box.locator("input").first()).toBeFocused();
      await typeAnswers(box, expectedAnswers(kind, await problemData(box)));
      await box.locator("input").first().press("Enter");
      await expect(box.locator(".exercise-feedback")).toHaveAttribute("data-verdict", "correct");
      await expect(box.locator(".exercise-verdict")).toHaveText("✓ Correct!");
      await expect(box.locator("details.exercise-solution")).toHaveAttribute("open", "");
      await expect(box.locator("details.exercise-solution .katex").first()).toBeVisible();
      expect(problems.list).toEqual([]);
    });
  }
});

test("a rotation quaternion is also right as −q, and the page says why", async ({ page, problems }) => {
  const box = await openExercise(page, "rotation-q", 7, "en");
  const data = await problemData(box);
  const axis = data.axis as number[];
  const q = Quaternion.fromAxisAngle([axis[0], axis[1], axis[2]], ((data.angle as number) * Math.PI) / 180);
  await box.locator('input[data-part="q"]').fill(q.negate().toString());
  await box.locator('input[data-part="q"]').press("Enter");
  await expect(box.locator(".exercise-feedback")).toHaveAttribute("data-verdict", "correct");
  await expect(box.locator(".exercise-remark")).toContainText("(−q)p(−q)⁻¹ = qpq⁻¹");
  expect(problems.list).toEqual([]);
});

test("an unreadable answer is named in Polish beside the field and is not an attempt", async ({
  page,
  problems,
}) => {
  const box = await openExercise(page, "product", 7, "pl");
  const input = box.locator('input[data-part="ab"]');
  await input.fill("[1, 2i + 3q]");
  await input.press("Enter");
  const alert = box.locator('[data-part="ab"] [role="alert"]');
  await expect(alert).toBeVisible();
  await expect(alert).toHaveText("„q” nie jest liczbą ani jedną z jednostek i, j, k.");
  await expect(input).toHaveAttribute("aria-invalid", "true");
  await expect(box.locator(".exercise-progress-section")).toHaveText(
    "Ta sekcja: jeszcze nic nie rozpoczęto.",
  );
  expect(problems.list).toEqual([]);
});

test("a wrong answer is marked component by component", async ({ page, problems }) => {
  const box = await openExercise(page, "product", 7, "en");
  const data = await problemData(box);
  const right = Quaternion.fromArray(data.qa as number[]).mul(Quaternion.fromArray(data.qb as number[]));
  const wrong = new Quaternion(right.s, right.x, right.y + 1, right.z);
  await box.locator('input[data-part="ab"]').fill(wrong.toString());
  await box.locator(".exercise-check").click();
  await expect(box.locator(".exercise-feedback")).toHaveAttribute("data-verdict", "incorrect");
  const line = box.locator('[data-part="ab"] .exercise-part-verdict');
  await expect(line).toContainText("j ✗ wrong");
  await expect(line).toContainText("s ✓ right");
  expect(problems.list).toEqual([]);
});

test("new problem changes the seed and writes it into the address, keeping the language", async ({
  page,
  problems,
}) => {
  const box = await openExercise(page, "norm", 7, "pl");
  await box.locator(".exercise-new").click();
  await expect(box).not.toHaveAttribute("data-seed", "7");
  const seed = await box.getAttribute("data-seed");
  const url = new URL(page.url());
  expect(url.searchParams.get("exercise")).toBe("norm");
  expect(url.searchParams.get("seed")).toBe(seed);
  expect(url.pathname).toMatch(/\/pl\/$/);
  // The address opens the same problem again.
  const data = await problemData(box);
  await page.reload();
  const again = page.locator('[data-exercise="norm"]').first();
  await expect(again).toHaveAttribute("data-seed", seed as string);
  expect(await problemData(again)).toEqual(data);
  expect(problems.list).toEqual([]);
});

test("progress survives a reload", async ({ page, problems }) => {
  await page.goto("./en/");
  await page.evaluate(() => localStorage.clear());
  const box = await openExercise(page, "conjugate", 7, "en");
  await typeAnswers(box, expectedAnswers("conjugate", await problemData(box)));
  await box.locator("input").first().press("Enter");
  await expect(box.locator(".exercise-progress-section")).toHaveText(
    "This section: 1 solved of 1 attempted.",
  );
  await page.reload();
  const again = page.locator('[data-exercise="conjugate"]').first();
  await expect(again.locator(".exercise-progress-section")).toHaveText(
    "This section: 1 solved of 1 attempted.",
  );
  expect(problems.list).toEqual([]);
});

test("on a 360px phone the exercises and their worked solutions never scroll the page sideways", async ({
  page,
  problems,
}) => {
  await page.setViewportSize({ width: 360, height: 740 });
  for (const kind of ["product-reversed", "product-matrix", "composition"]) {
    const box = await openExercise(page, kind, 7, "en");
    await typeAnswers(box, expectedAnswers(kind, await problemData(box)));
    await box.locator("input").first().press("Enter");
    await expect(box.locator("details.exercise-solution")).toHaveAttribute("open", "");
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    expect(width, kind).toBeLessThanOrEqual(360);
  }
  expect(problems.list).toEqual([]);
});

test("a reload keeps every exercise's problem, its typed answer and its verdict", async ({
  page,
  problems,
}) => {
  await page.goto("./pl/");
  const box = page.locator('[data-exercise="norm"]');
  await box.scrollIntoViewIfNeeded();
  await expect(box).toHaveAttribute("data-seed", /\d+/);
  const seed = await box.getAttribute("data-seed");
  await box.locator('input[data-part="norm"]').fill("7");
  await box.locator('input[data-part="norm"]').press("Enter");
  await expect(box.locator(".exercise-feedback")).toHaveAttribute("data-verdict", /correct|incorrect/);
  const shown = await box.locator(".exercise-feedback").getAttribute("data-verdict");
  const other = page.locator('[data-exercise="inverse"]');
  await other.scrollIntoViewIfNeeded();
  await other.locator('input[data-part="inverse"]').fill("[1/2, i]");
  const otherSeed = await other.getAttribute("data-seed");
  await page.reload();
  const again = page.locator('[data-exercise="norm"]');
  await again.scrollIntoViewIfNeeded();
  await expect(again).toHaveAttribute("data-seed", seed ?? "");
  await expect(again.locator('input[data-part="norm"]')).toHaveValue("7");
  await expect(again.locator(".exercise-feedback")).toHaveAttribute("data-verdict", shown ?? "");
  const otherAgain = page.locator('[data-exercise="inverse"]');
  await otherAgain.scrollIntoViewIfNeeded();
  await expect(otherAgain).toHaveAttribute("data-seed", otherSeed ?? "");
  await expect(otherAgain.locator('input[data-part="inverse"]')).toHaveValue("[1/2, i]");
  expect(problems.list).toEqual([]);
});
