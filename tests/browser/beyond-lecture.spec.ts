/**
 * The figures beyond the lecture in a real browser. The gimbal: the middle slider moved into
 * gimbal lock highlights the rings and says which turns coincide. The convert figure: a matrix
 * typed by hand turns the quaternion, a mirror image is refused with a message, and the CSS
 * line, applied to an element, gives Chromium's own matrix equal to the module's toMatrix3.
 */
import { Quaternion } from "../../src/math/quaternion";
import { expect, test } from "./fixtures";

const MATRIX_90_Z = [0, -1, 0, 1, 0, 0, 0, 0, 1];

test("typing a matrix rewrites the quaternion; a reflection gets a message and changes nothing", async ({
  page,
  problems,
}) => {
  await page.goto("./embed.html?scene=convert&lang=en");
  const figure = page.locator('[data-scene="convert"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const entries = figure.locator(".matrix-grid input");
  await expect(entries).toHaveCount(9);
  for (const [n, value] of MATRIX_90_Z.entries()) await entries.nth(n).fill(String(value));
  const quaternion = figure.locator(".quaternion-input");
  await expect(quaternion).toHaveValue("[0.707107, 0i + 0j + 0.707107k]");
  await expect(figure.locator('[role="status"]').first()).toContainText("A rotation by 90° about (0, 0, 1)");

  await entries.nth(8).fill("-1");
  const message = figure.locator(".matrix-field .field-error");
  await expect(message).toBeVisible();
  await expect(message).toContainText("mirror image");
  await expect(quaternion).toHaveValue("[0.707107, 0i + 0j + 0.707107k]");
  await expect(entries.nth(8)).toHaveAttribute("aria-invalid", "true");
  expect(problems.list).toEqual([]);
});

test("the CSS line applied in Chromium gives the module's rotation matrix", async ({ page, problems }) => {
  await page.goto("./embed.html?scene=convert&lang=en&q=[0.8,0.2i-0.4j+0.4k]&order=XYZ");
  const figure = page.locator('[data-scene="convert"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const line = await figure.locator('.cv-engine:has([data-engine="css"]) code').textContent();
  expect(line).toMatch(/^transform: rotate3d\(/);
  const computed = await page.evaluate((css) => {
    const probe = document.createElement("div");
    probe.setAttribute("style", css ?? "");
    document.body.append(probe);
    const matrix = new DOMMatrix(getComputedStyle(probe).transform);
    probe.remove();
    return matrix.toFloat64Array();
  }, line);
  // matrix3d is column-major: entry (row r, column c) is at 4c + r.
  const expected = new Quaternion(0.8, 0.2, -0.4, 0.4).normalize().toMatrix3();
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) expect(computed[4 * c + r]).toBeCloseTo(expected[3 * r + c], 4);
  }
  expect(problems.list).toEqual([]);
});

test("the gimbal: the middle slider moved to 90° locks, and the readout and the note say so", async ({
  page,
  problems,
}) => {
  await page.goto("./embed.html?scene=euler&lang=pl");
  const figure = page.locator('[data-scene="euler"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const canvas = figure.locator("canvas");
  await expect(canvas).toBeVisible();
  const before = await canvas.screenshot();
  const middle = figure.locator('input[type="range"]').nth(1);
  await middle.focus();
  // From −25° to 90° by the arrow keys, as a keyboard user would.
  for (let n = 0; n < 115; n++) await middle.press("ArrowRight");
  await expect(middle).toHaveValue("90");
  await expect(figure.locator(".eu-lock")).toHaveAttribute("data-locked", "true");
  await expect(figure.locator(".eu-lock")).toContainText("Blokada przegubu");
  await expect(figure.locator('[role="status"]').first()).toContainText("obroty wokół Z i X pokrywają się");
  const tryButton = figure.locator('button[data-action="play"]');
  await expect(tryButton).toBeVisible();
  // The rings are redrawn: the picture changed.
  expect(Buffer.compare(before, await canvas.screenshot())).not.toBe(0);
  await tryButton.scrollIntoViewIfNeeded();
  const top = () => tryButton.evaluate((button) => button.getBoundingClientRect().top);
  const buttonAt = await top();
  await tryButton.click();
  await expect(figure.locator(".eu-try")).toContainText("po tym samym okręgu");
  // The result is said below the button: the button stays under the pointer.
  expect(await top()).toBe(buttonAt);
  expect(problems.list).toEqual([]);
});
