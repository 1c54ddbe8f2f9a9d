/**
 * What a figure actually shows, measured from a real screenshot: Playwright captures the
 * composited page (a WebGL canvas needs no preserveDrawingBuffer for that), and the PNG is
 * decoded by the browser itself so the tests need no image library.
 */
import type { Locator, Page } from "@playwright/test";

export interface PixelStats {
  /** Distinct colours after quantising each channel to 32 levels. */
  readonly colours: number;
  /** Share of pixels that differ from the most common colour (the background). */
  readonly drawn: number;
}

export async function screenshotStats(page: Page, target: Locator): Promise<PixelStats> {
  const png = (await target.screenshot()).toString("base64");
  return page.evaluate(async (data) => {
    const image = new Image();
    image.src = `data:image/png;base64,${data}`;
    await image.decode();
    const canvas = document.createElement("canvas");
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const context = canvas.getContext("2d", { willReadFrequently: true });
    if (!context) return { colours: 0, drawn: 0 };
    context.drawImage(image, 0, 0);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    const counts = new Map<number, number>();
    for (let n = 0; n < pixels.length; n += 4) {
      const key = ((pixels[n] >> 3) << 10) | ((pixels[n + 1] >> 3) << 5) | (pixels[n + 2] >> 3);
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    const total = pixels.length / 4;
    const background = Math.max(...counts.values());
    return { colours: counts.size, drawn: (total - background) / total };
  }, png);
}
