/**
 * What an instructor builds from the README: a course page on another origin, with the site
 * under a sub-path and served with the strict Content-Security-Policy it promises, holding a
 * figure and a graded exercise in iframes sized by the snippet's script; and printed
 * worksheets with their answer keys.
 */
import AxeBuilder from "@axe-core/playwright";
import type { Page } from "@playwright/test";
import { iframeSnippet } from "../../src/embed/snippet";
import { KIND_IDS } from "../../src/exercises/kinds";
import { worksheetProblems } from "../../src/exercises/worksheet";
import { expectedAnswers, type ProblemData, typedAnswer } from "../exercises/expected";
import { expect, test } from "./fixtures";

const PREFIX = "/course/quaternions";
const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; font-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'self'; form-action 'self'";

interface Message {
  type: string;
  [key: string]: unknown;
}

/**
 * Serves the site under PREFIX on the tests' origin, with the CSP as a header too, and a
 * course page at another origin (localhost instead of 127.0.0.1) holding `body`, which
 * records every message it receives in `window.received`.
 */
async function coursePage(page: Page, baseURL: string | undefined, body: string): Promise<string> {
  const site = new URL(baseURL ?? "");
  const course = `http://localhost:${site.port}/course-page.html`;
  await page.route(`${site.origin}${PREFIX}/**`, async (route) => {
    const url = new URL(route.request().url());
    url.pathname = url.pathname.slice(PREFIX.length);
    const response = await route.fetch({ url: url.toString() });
    const headers = { ...response.headers() };
    if ((headers["content-type"] ?? "").startsWith("text/html")) headers["content-security-policy"] = CSP;
    await route.fulfill({ response, headers });
  });
  await page.route(course, (route) =>
    route.fulfill({
      contentType: "text/html",
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course</title></head><body>
<script>window.received = []; addEventListener("message", (e) => window.received.push(e.data));</script>
${body}</body></html>`,
    }),
  );
  await page.goto(course);
  return `${site.origin}${PREFIX}`;
}

function siteUrl(baseURL: string | undefined, path: string): string {
  return `${new URL(baseURL ?? "").origin}${PREFIX}/${path}`;
}

async function received(page: Page, type: string): Promise<Message[]> {
  return page.evaluate(
    (t) => (window as unknown as { received: Message[] }).received.filter((m) => m?.type === t),
    type,
  );
}

test.describe("embeds that fit their frame", () => {
  for (const [what, path, width] of [
    ["the rotation figure", "embed.html?scene=rotation&lang=en", 420],
    // Wide: the frame starts short (the compact layout, controls beside the view) and grows.
    ["the rotation figure in a wide column", "embed.html?scene=rotation&lang=en", 1200],
    ["the slerp figure in a wide column", "embed.html?scene=slerp&lang=pl", 1200],
    ["the product calculator", "embed.html?scene=product&lang=pl", 420],
    ["an exercise", "embed.html?exercise=product&seed=5&lang=pl", 420],
  ] as const) {
    test(`${what}: the height arrives and the snippet's script leaves no inner scroll bar`, async ({
      page,
      baseURL,
      problems,
    }) => {
      await page.setViewportSize({ width, height: 800 });
      await coursePage(page, baseURL, iframeSnippet(siteUrl(baseURL, path), "A figure"));
      const frame = page.frameLocator("iframe");
      await expect(frame.locator("#embed-lesson-link")).toBeVisible();
      await expect
        .poll(async () => (await received(page, "quaternion-explainer:resize")).length)
        .toBeGreaterThan(0);
      // Not the title and link alone (about 50 px) while the figure loads: a course page
      // would shrink each frame to that, then grow it again, jumping under its reader.
      const [first] = await received(page, "quaternion-explainer:resize");
      expect(Number(first.height), "the first height sent holds the figure").toBeGreaterThan(150);
      // The frame takes the posted height, and the content then fits it exactly.
      await expect
        .poll(async () => {
          const [last] = (await received(page, "quaternion-explainer:resize")).slice(-1);
          const box = await page.locator("iframe").boundingBox();
          return Math.abs((box?.height ?? 0) - Number(last.height));
        })
        .toBeLessThanOrEqual(1);
      const inner = page.frames().find((f) => f.url().includes(PREFIX)) ?? page.mainFrame();
      await expect
        .poll(() => inner.evaluate(() => document.documentElement.scrollHeight - window.innerHeight))
        .toBeLessThanOrEqual(0);
      expect(problems.list).toEqual([]);
    });
  }

  // Scroll anchoring on, as browsers have it (the script must not add to it), and off, as
  // while a page loads, when browsers do not always anchor; on a course page that scrolls
  // smoothly (Bootstrap's default), where the script's scroll must still be at once.
  for (const anchoring of ["auto", "none"]) {
    test(`a frame above the heading being read grows and shrinks without moving it (overflow-anchor: ${anchoring})`, async ({
      page,
      baseURL,
      problems,
    }) => {
      await page.setViewportSize({ width: 800, height: 600 });
      const snippet = iframeSnippet(siteUrl(baseURL, "embed.html?scene=product&lang=en"), "A figure");
      await coursePage(
        page,
        baseURL,
        `<style>html { overflow-anchor: ${anchoring}; scroll-behavior: smooth }</style>${snippet}<h2 id="read">Exercise</h2><div style="height:3000px"></div>`,
      );
      await expect
        .poll(async () => (await received(page, "quaternion-explainer:resize")).length)
        .toBeGreaterThan(0);
      const heading = page.locator("#read");
      await heading.evaluate((element) => element.scrollIntoView({ behavior: "instant" }));
      const top = async () => heading.evaluate((element) => element.getBoundingClientRect().top);
      const start = await top();
      // The frame's own resize messages, as its content changes height.
      for (const change of [400, -250]) {
        await page.evaluate((by) => {
          const frame = document.querySelector("iframe") as HTMLIFrameElement;
          const height = frame.getBoundingClientRect().height + by;
          const data = { type: "quaternion-explainer:resize", height };
          window.dispatchEvent(new MessageEvent("message", { data, source: frame.contentWindow }));
        }, change);
        expect(await top(), `the heading after ${change} px`).toBeCloseTo(start, 0);
      }
      expect((await page.locator("iframe").boundingBox())?.height).toBeGreaterThan(0);
      expect(problems.list).toEqual([]);
    });
  }

  test("without the script the iframe keeps its given height", async ({ page, baseURL, problems }) => {
    const snippet = iframeSnippet(siteUrl(baseURL, "embed.html?scene=rotation&lang=en"), "A figure");
    await coursePage(page, baseURL, snippet.slice(0, snippet.indexOf("<script>")));
    await expect(page.frameLocator("iframe").locator('[data-scene="rotation"]')).toHaveAttribute(
      "data-mounted",
      "true",
    );
    await expect
      .poll(async () => (await received(page, "quaternion-explainer:resize")).length)
      .toBeGreaterThan(0);
    expect((await page.locator("iframe").boundingBox())?.height).toBe(600);
    expect(problems.list).toEqual([]);
  });
});

test.describe("an exercise as an embed", () => {
  async function openEmbedded(page: Page, baseURL: string | undefined, query: string) {
    await coursePage(
      page,
      baseURL,
      `<iframe title="Exercise" style="width:700px;height:900px" src="${siteUrl(baseURL, `embed.html?${query}`)}"></iframe>`,
    );
    const frame = page.frameLocator("iframe");
    const box = frame.locator("[data-exercise]");
    await expect(box).toHaveAttribute("data-seed", /\d+/);
    const data = JSON.parse((await box.getAttribute("data-problem")) as string) as ProblemData;
    return { frame, box, data };
  }

  test("every check reaches the course page: wrong, then right, with the text as typed", async ({
    page,
    baseURL,
    problems,
  }) => {
    const { box, data } = await openEmbedded(page, baseURL, "exercise=product&seed=5&lang=en");
    const input = box.locator('input[data-part="ab"]');
    await input.fill("[1, 2i - 3j + 4k]");
    await input.press("Enter");
    await expect.poll(async () => (await received(page, "quaternion-explainer:exercise")).length).toBe(1);
    const right = typedAnswer(expectedAnswers("product", data).ab as number[], "quaternion");
    await input.fill(right);
    await box.getByRole("button", { name: "Check" }).click();
    await expect.poll(async () => (await received(page, "quaternion-explainer:exercise")).length).toBe(2);
    const [first, second] = await received(page, "quaternion-explainer:exercise");
    expect(first).toMatchObject({
      kind: "product",
      seed: 5,
      attempts: 1,
      solved: false,
      answer: "[1, 2i - 3j + 4k]",
    });
    expect(second).toMatchObject({ kind: "product", seed: 5, attempts: 2, solved: true, answer: right });
    expect(second.answers).toEqual({ ab: right });
    // An answer that cannot be read is not a check: a message, and nothing sent.
    await input.fill("[1, 2");
    await input.press("Enter");
    await expect(box.locator('[data-part="ab"] [role="alert"]')).toBeVisible();
    expect(await received(page, "quaternion-explainer:exercise")).toHaveLength(2);
    expect(problems.list).toEqual([]);
  });

  test("new=0 hides New problem; by default the solution opens only once solved", async ({
    page,
    baseURL,
    problems,
  }) => {
    const { box, data } = await openEmbedded(page, baseURL, "exercise=inverse&seed=9&new=0&lang=en");
    await expect(box.getByRole("button", { name: "New problem" })).toBeHidden();
    const input = box.locator('input[data-part="inverse"]');
    await input.fill("[9, 9i]");
    await input.press("Enter");
    await expect(box.locator(".exercise-verdict")).toContainText("Not yet");
    await expect(box.locator(".exercise-verdict")).not.toContainText("solution");
    await expect(box.locator(".exercise-solution")).toBeHidden();
    await input.fill(typedAnswer(expectedAnswers("inverse", data).inverse as number[], "quaternion"));
    await input.press("Enter");
    await expect(box.locator(".exercise-solution")).toBeVisible();
    await expect(box.locator(".exercise-solution")).toHaveAttribute("open", "");
    expect(problems.list).toEqual([]);
  });

  test("solution=never never shows it; solution=always shows it before any check", async ({
    page,
    baseURL,
    problems,
  }) => {
    const never = await openEmbedded(page, baseURL, "exercise=norm&seed=3&solution=never&lang=en");
    await never.box
      .locator('input[data-part="norm"]')
      .fill(typedAnswer(expectedAnswers("norm", never.data).norm as number[], "number"));
    await never.box.locator('input[data-part="norm"]').press("Enter");
    await expect(never.box.locator(".exercise-verdict")).toContainText("✓");
    await expect(never.box.locator(".exercise-solution")).toBeHidden();
    const always = await openEmbedded(page, baseURL, "exercise=norm&seed=3&solution=always&lang=pl");
    await expect(always.box.locator(".exercise-solution")).toBeVisible();
    await always.box.locator(".exercise-solution summary").click();
    await expect(always.box.locator(".exercise-solution-body")).not.toBeEmpty();
    expect(problems.list).toEqual([]);
  });

  /** Fills every answer field of the problem (the conjugate asks for q* and q q*) and checks. */
  async function answerWrong(exercise: ReturnType<Page["locator"]>): Promise<void> {
    const inputs = exercise.locator("input.exercise-input");
    // Counting does not wait: wait for the mounted exercise's fields first.
    await expect(inputs.first()).toBeVisible();
    for (let n = 0; n < (await inputs.count()); n++) await inputs.nth(n).fill("[0, 0i]");
    await inputs.first().press("Enter");
  }

  test("attempts=2 allows two checks, then none", async ({ page, baseURL, problems }) => {
    const { box } = await openEmbedded(page, baseURL, "exercise=conjugate&seed=11&attempts=2&lang=en");
    await expect(box.locator(".exercise-checks")).toHaveText("Checks left: 2 of 2.");
    await answerWrong(box);
    await expect(box.locator(".exercise-checks")).toHaveText("Checks left: 1 of 2.");
    await expect(box.locator(".exercise-verdict")).toContainText("Try again.");
    await answerWrong(box);
    await expect(box.locator(".exercise-checks")).toHaveText(
      "You have used all your checks for this problem.",
    );
    await expect(box.getByRole("button", { name: "Check" })).toBeDisabled();
    await expect(box.locator(".exercise-verdict")).not.toContainText("Try again");
    await box.locator("input.exercise-input").first().press("Enter");
    await expect.poll(async () => (await received(page, "quaternion-explainer:exercise")).length).toBe(2);
    const [, last] = await received(page, "quaternion-explainer:exercise");
    expect(last).toMatchObject({ attempts: 2, solved: false, answer: "[0, 0i] | [0, 0i]" });
    expect(problems.list).toEqual([]);
  });

  test("a solved problem keeps its solution open to the student after a reload", async ({
    page,
    problems,
  }) => {
    await page.goto("./embed.html?exercise=norm&seed=8&attempts=1&lang=en");
    const box = page.locator("[data-exercise]");
    const data = JSON.parse((await box.getAttribute("data-problem")) as string) as ProblemData;
    await expect(box.locator(".exercise-solution")).toBeHidden();
    await box
      .locator('input[data-part="norm"]')
      .fill(typedAnswer(expectedAnswers("norm", data).norm as number[], "number"));
    await box.locator('input[data-part="norm"]').press("Enter");
    await expect(box.locator(".exercise-solution")).toBeVisible();
    // The last check: the keyboard's place moves to the line that says so.
    await expect(box.locator(".exercise-checks")).toBeFocused();
    await expect(box.locator(".exercise-root")).toBeDisabled();
    await page.reload();
    await expect(page.locator("[data-exercise] .exercise-solution")).toBeVisible();
    await expect(page.locator("[data-exercise] .exercise-checks")).toHaveText(
      "You have used all your checks for this problem.",
    );
    expect(problems.list).toEqual([]);
  });

  test("a reload does not give new checks where the embed may keep data", async ({ page, problems }) => {
    // A first-party frame keeps localStorage; a third-party one may not (browsers that block
    // third-party storage): the README tells instructors to count the checks' messages.
    await page.goto("./embed.html?exercise=conjugate&seed=12&attempts=2&lang=en");
    const box = page.locator("[data-exercise]");
    await expect(box).toHaveAttribute("data-seed", "12");
    await answerWrong(box);
    await expect(box.locator(".exercise-checks")).toHaveText("Checks left: 1 of 2.");
    await page.reload();
    await expect(page.locator("[data-exercise] .exercise-checks")).toHaveText("Checks left: 1 of 2.");
    expect(problems.list).toEqual([]);
  });

  for (const lang of ["pl", "en"] as const) {
    test(`the exercise embed passes axe (${lang})`, async ({ page, problems }) => {
      await page.goto(`./embed.html?exercise=rotate-vector&seed=4&lang=${lang}&attempts=3`);
      await expect(page.locator("[data-exercise]")).toHaveAttribute("data-seed", "4");
      await expect(page.locator("html")).toHaveAttribute("lang", lang);
      expect((await new AxeBuilder({ page }).analyze()).violations.map((v) => v.id)).toEqual([]);
      expect(problems.list).toEqual([]);
    });
  }

  for (const [query, message] of [
    ["exercise=product&lang=en", /“seed”/],
    ["exercise=product&seed=abc&lang=en", /“seed”.*“abc”/],
    ["exercise=product&seed=99999999999999&lang=en", /“seed”/],
    [
      "exercise=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&seed=5&lang=en",
      /“exercise”.*“<img src=x onerror=alert\(1\)>”/,
    ],
    ["exercise=nope&seed=5&lang=pl", /„exercise”.*„nope”/],
    ["lang=en", /“scene”.*“exercise”/],
  ] as const) {
    test(`embed.html?${query}: a message naming the parameter, nothing injected`, async ({
      page,
      problems,
    }) => {
      await page.goto(`./embed.html?${query}`);
      const alert = page.locator("#embed-messages");
      await expect(alert).toHaveText(message);
      if (/exercise=/.test(query)) await expect(alert).toContainText("rotate-vector");
      await expect(alert).not.toContainText("„”");
      expect(await page.locator("#embed img, [data-exercise] input").count()).toBe(0);
      expect(problems.list).toEqual([]);
    });
  }
});

/** The page printed to A4 as a PDF: how many pages it has. */
async function printedPages(page: Page): Promise<number> {
  const pdf = await page.pdf({ format: "A4", printBackground: true });
  expect(pdf.subarray(0, 5).toString()).toBe("%PDF-");
  return (pdf.toString("latin1").match(/\/Type\s*\/Page[^s]/g) ?? []).length;
}

/** A worksheet page, once its problems are typeset. */
async function openSheet(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await expect(page.locator("#worksheet")).toHaveAttribute("data-ready", "true");
}

test.describe("worksheets", () => {
  const query = "kinds=product,inverse,rotate-vector&count=2&seed=40";
  const sheet = { kinds: ["product", "inverse", "rotate-vector"] as const, count: 2, seed: 40 };

  test("the sheet prints to A4 with every problem and its numbers, and no buttons", async ({
    page,
    problems,
  }) => {
    await openSheet(page, `./worksheet.html?${query}&lang=pl`);
    const expected = worksheetProblems({ ...sheet, kinds: [...sheet.kinds], key: false });
    const items = page.locator(".sheet-problem");
    await expect(items).toHaveCount(expected.length);
    await page.emulateMedia({ media: "print" });
    await expect(page.locator(".sheet-actions")).toBeHidden();
    for (const [n, { problem }] of expected.entries()) {
      const item = items.nth(n);
      await expect(item).toBeVisible();
      await expect(item).toHaveAttribute("data-seed", String(problem.seed));
      await expect(item.locator(".sheet-answer-space")).toHaveCount(problem.parts.length);
      // Every formula is there as typeset, its TeX kept in KaTeX's annotation: the numbers.
      const text = (await item.textContent()) ?? "";
      for (const block of problem.statement("pl")) {
        if ("math" in block) expect(text).toContain(block.math);
        else
          for (const piece of block.p)
            expect(text).toContain(typeof piece === "string" ? piece.trim() : piece.tex);
      }
    }
    const pages = await printedPages(page);
    expect(pages).toBeGreaterThanOrEqual(2);
    expect(pages).toBeLessThanOrEqual(6);
    expect(problems.list).toEqual([]);
  });

  test("the answer key goes on over page breaks, so its pages are not half empty", async ({
    page,
    problems,
  }) => {
    // Ten problems beyond the lecture, each about two thirds of a page with its solution: kept
    // whole, they took a page each from the seventh on (8 pages).
    await openSheet(
      page,
      "./worksheet.html?kinds=q-power,euler-quaternion,gimbal-lock,matrix-quaternion,between-q&count=2&seed=5&key=1&lang=pl",
    );
    await expect(page.locator(".sheet-problem")).toHaveCount(10);
    const pages = await printedPages(page);
    expect(pages).toBeLessThanOrEqual(6);
    expect(problems.list).toEqual([]);
  });

  test("each problem gives the address that opens it in the lesson, and it does", async ({
    page,
    problems,
  }) => {
    await openSheet(page, `./worksheet.html?${query}&lang=pl`);
    const item = page.locator(".sheet-problem").nth(3);
    const [kind, seed] = await Promise.all([item.getAttribute("data-kind"), item.getAttribute("data-seed")]);
    const link = item.locator(".sheet-online a");
    // The address in full, as the paper shows it.
    const address = (await link.textContent()) ?? "";
    expect(address).toBe(await link.getAttribute("href"));
    expect(new URL(address).search).toBe(`?exercise=${kind}&seed=${seed}`);
    await link.click();
    await expect(page).toHaveURL(/\/pl\//);
    await expect(page.locator(`[data-exercise="${kind}"]`)).toHaveAttribute("data-seed", seed ?? "");
    expect(problems.list).toEqual([]);
  });

  test("the same seed gives the same sheet, and the key has the same problems solved", async ({
    page,
    problems,
  }) => {
    const read = async (url: string) => {
      await openSheet(page, url);
      return page
        .locator(".sheet-problem")
        .evaluateAll((items) =>
          items.map((item) => [
            item.getAttribute("data-kind"),
            item.getAttribute("data-seed"),
            item.querySelector("p")?.textContent,
          ]),
        );
    };
    const first = await read(`./worksheet.html?${query}&lang=en`);
    expect(await read(`./worksheet.html?${query}&lang=en`)).toEqual(first);
    expect(await read(`./worksheet.html?${query}&lang=en&key=1`)).toEqual(first);
    await expect(page.locator(".sheet-solution-title")).toHaveCount(6);
    await page.getByRole("link", { name: "The sheet without answers" }).click();
    await expect(page).toHaveURL(
      /worksheet\.html\?kinds=product%2Cinverse%2Crotate-vector&count=2&seed=40&lang=en$/,
    );
    expect(await read(`./worksheet.html?${query.replace("seed=40", "seed=41")}&lang=en`)).not.toEqual(first);
    expect(problems.list).toEqual([]);
  });

  for (const lang of ["pl", "en"] as const) {
    for (const key of ["0", "1"]) {
      test(`the worksheet (key=${key}) passes axe (${lang})`, async ({ page, problems }) => {
        await openSheet(page, `./worksheet.html?${query}&key=${key}&lang=${lang}`);
        await expect(page.locator("html")).toHaveAttribute("lang", lang);
        expect((await new AxeBuilder({ page }).analyze()).violations.map((v) => v.id)).toEqual([]);
        expect(problems.list).toEqual([]);
      });
    }
  }

  for (const [bad, message] of [
    ["kinds=product&count=-1&seed=1", /“count”/],
    ["kinds=product&count=10000&seed=1", /“count”/],
    ["kinds=%3Cscript%3Ealert(1)%3C%2Fscript%3E&seed=1", /“kinds”.*“<script>alert\(1\)<\/script>”/],
    ["kinds=nope&seed=1", /“kinds”.*“nope”/],
    ["kinds=product&seed=123456789012345", /“seed”/],
  ] as const) {
    test(`worksheet.html?${bad}: a message and no sheet, nothing injected`, async ({ page, problems }) => {
      await page.goto(`./worksheet.html?${bad}&lang=en`);
      await expect(page.locator("#worksheet [role=alert]").first()).toHaveText(message);
      await expect(page.locator(".sheet-problem")).toHaveCount(0);
      expect(await page.locator("#worksheet script").count()).toBe(0);
      expect(problems.list).toEqual([]);
    });
  }

  test("the lesson's builder links to the sheet and its key for the kinds chosen", async ({
    page,
    problems,
  }) => {
    await page.goto("./en/#worksheet-builder");
    const builder = page.locator("#worksheet-builder");
    await builder.scrollIntoViewIfNeeded();
    await expect(builder.getByRole("heading", { name: "A worksheet to print" })).toBeVisible();
    await builder
      .getByRole("group", { name: "Kinds of problem" })
      .getByLabel("The norm", { exact: true })
      .check();
    await builder.getByLabel("Problems of each kind").fill("3");
    await builder.getByLabel("Sheet number").fill("77");
    const href = await builder.locator("[data-sheet=problems]").getAttribute("href");
    expect(href).toMatch(
      /worksheet\.html\?kinds=product%2Cnorm%2Cinverse%2Crotate-vector&count=3&seed=77&lang=en$/,
    );
    expect(await builder.locator("[data-sheet=key]").getAttribute("href")).toMatch(/seed=77&key=1&lang=en$/);
    await builder.getByLabel("Problems of each kind").fill("11");
    await expect(builder.locator(".sheet-builder-errors")).toContainText("a whole number from 1 to 10");
    await expect(builder.locator(".sheet-builder-links")).toBeHidden();
    expect(KIND_IDS.length).toBe(await builder.locator("input[type=checkbox]").count());
    expect(problems.list).toEqual([]);
  });
});

test("each exercise in the lesson has an Embed code button for the problem it shows", async ({
  page,
  context,
  baseURL,
  problems,
}) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: baseURL });
  await page.goto("./en/?exercise=inverse&seed=123");
  const box = page.locator('[data-exercise="inverse"]');
  await expect(box).toHaveAttribute("data-seed", "123");
  await box
    .getByRole("group", { name: "Share this exercise" })
    .getByRole("button", { name: "Embed code (iframe)" })
    .click();
  await expect
    .poll(() => page.evaluate(() => navigator.clipboard.readText()))
    .toMatch(
      /^<iframe src="[^"]*embed\.html\?exercise=inverse&amp;seed=123&amp;lang=en"[^>]*><\/iframe>\n<script>/,
    );
  expect(await page.locator("[data-exercise] .share-tools").count()).toBe(
    await page.locator("[data-exercise]").count(),
  );
  expect(problems.list).toEqual([]);
});
