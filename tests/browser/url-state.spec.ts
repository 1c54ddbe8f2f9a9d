/** A copied address restores the view; changing a figure replaces the history entry. */
import { expect, test } from "./fixtures";

test("changing a figure writes its state into the address without adding history", async ({
  page,
  problems,
}) => {
  await page.goto("./en/");
  const historyBefore = await page.evaluate(() => history.length);
  const figure = page.locator('[data-scene="rotation"]');
  await figure.scrollIntoViewIfNeeded();
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const slider = figure.locator('input[type="range"]').first();
  await slider.focus();
  for (let n = 0; n < 5; n++) await slider.press("ArrowRight");
  await expect(page).toHaveURL(/scene=rotation/);
  await expect(page).toHaveURL(/angle=/);
  expect(await page.evaluate(() => history.length)).toBe(historyBefore);

  const readout = await figure.locator('[role="status"]').first().textContent();
  await page.goto(page.url());
  const restored = page.locator('[data-scene="rotation"]');
  await expect(restored).toHaveAttribute("data-mounted", "true");
  await expect(restored.locator('[role="status"]').first()).toHaveText(readout ?? "");
  expect(problems.list).toEqual([]);
});

test("a bad parameter in a lesson link is reported beside its figure in the page's language", async ({
  page,
  problems,
}) => {
  await page.goto("./pl/?scene=product&a=[1,2i&b=[0,0]#scene-product");
  const figure = page.locator('[data-scene="product"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  await expect(page.locator('[role="alert"]').filter({ hasText: "Parametr" })).toBeVisible();
  expect(problems.list).toEqual([]);
});

test("the figure's Link and Embed code buttons copy the figure in its current state", async ({
  page,
  context,
  baseURL,
  problems,
}) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: baseURL });
  await page.goto("./en/?scene=rotation&angle=45#scene-rotation");
  const figure = page.locator('[data-scene="rotation"]');
  await expect(figure).toHaveAttribute("data-mounted", "true");
  const tools = page.locator("figure:has([data-scene='rotation']) .share-tools");
  await tools.getByRole("button", { name: "Link to this view" }).click();
  await expect(tools.locator('[role="status"]')).toHaveText("Copied to the clipboard.");
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toMatch(/\/en\/\?scene=rotation&.*angle=45.*#scene-rotation$/);
  await tools.getByRole("button", { name: "Embed code (iframe)" }).click();
  await expect
    .poll(() => page.evaluate(() => navigator.clipboard.readText()))
    .toMatch(
      /^<iframe src="[^"]*embed\.html\?scene=rotation&[^"]*angle=45[^"]*" title="Rotating a vector: q p q⁻¹"/,
    );
  expect(problems.list).toEqual([]);
});
