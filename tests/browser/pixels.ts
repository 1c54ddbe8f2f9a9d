/**
 * What a figure actually shows, measured from a real screenshot: Playwright captures the
 * composited page (a WebGL canvas needs no preserveDrawingBuffer for that), and the PNG is
 * decoded by the browser itself so the tests need no image library.
 */
import type { JSHandle, Locator, Page } from "@playwright/test";

/** A screenshot of `target`, decoded in the page into its pixels (an ImageData handle). */
async function screenshotPixels(page: Page, target: Locator): Promise<JSHandle<ImageData>> {
  const png = (await target.screenshot()).toString("base64");
  return page.evaluateHandle(async (data) => {
    const image = new Image();
    image.src = `data:image/png;base64,${data}`;
    await image.decode();
    const canvas = document.createElement("canvas");
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const context = canvas.getContext("2d", { willReadFrequently: true });
    if (!context) throw new Error("no 2D canvas to decode the screenshot");
    context.drawImage(image, 0, 0);
    return context.getImageData(0, 0, canvas.width, canvas.height);
  }, png);
}

export interface PixelStats {
  /** Distinct colours after quantising each channel to 32 levels. */
  readonly colours: number;
  /** Share of pixels that differ from the most common colour (the background). */
  readonly drawn: number;
}

export async function screenshotStats(page: Page, target: Locator): Promise<PixelStats> {
  return (await screenshotPixels(page, target)).evaluate(({ data: pixels }) => {
    const counts = new Map<number, number>();
    for (let n = 0; n < pixels.length; n += 4) {
      const key = ((pixels[n] >> 3) << 10) | ((pixels[n + 1] >> 3) << 5) | (pixels[n + 2] >> 3);
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    const total = pixels.length / 4;
    const background = Math.max(...counts.values());
    return { colours: counts.size, drawn: (total - background) / total };
  });
}

/**
 * Pixels drawn near the edges of a 3D view, from a screenshot of its stage: those in a band
 * from `inset` to `inset + band` pixels inside each edge (past the stage's border), leaving
 * out the rounded corners. A label or an arrow cut off by the edge draws there; a view that
 * frames its content leaves the band blank. Returns the count of pixels that differ from
 * the most common colour of the band (the background) by more than anti-aliasing does.
 */
export async function edgePixels(
  page: Page,
  stage: Locator,
  /** Views within the stage, as fractions [x, y, width, height] of it: a split figure has two. */
  regions: readonly (readonly [number, number, number, number])[] = [[0, 0, 1, 1]],
  inset = 3,
  band = 4,
): Promise<number> {
  return (await screenshotPixels(page, stage)).evaluate(
    (canvas, { regions, inset, band }) => {
      const pixels = canvas.data;
      const corner = 10;
      let drawn = 0;
      for (const [fx, fy, fw, fh] of regions) {
        const [left, top] = [Math.round(fx * canvas.width), Math.round(fy * canvas.height)];
        const [width, height] = [Math.round(fw * canvas.width), Math.round(fh * canvas.height)];
        const samples: number[] = [];
        for (let y = 0; y < height; y++) {
          for (let x = 0; x < width; x++) {
            const inBand =
              (x >= inset && x < inset + band) ||
              (x < width - inset && x >= width - inset - band) ||
              (y >= inset && y < inset + band) ||
              (y < height - inset && y >= height - inset - band);
            const inside = x >= inset && x < width - inset && y >= inset && y < height - inset;
            const nearCorner = (x < corner || x >= width - corner) && (y < corner || y >= height - corner);
            if (inBand && inside && !nearCorner) samples.push(4 * ((top + y) * canvas.width + left + x));
          }
        }
        const [r, g, b] = [0, 1, 2].map((c) => {
          const values = samples.map((n) => pixels[n + c]).sort((p, q) => p - q);
          return values[values.length >> 1];
        });
        drawn += samples.filter(
          (n) => Math.abs(pixels[n] - r) + Math.abs(pixels[n + 1] - g) + Math.abs(pixels[n + 2] - b) > 60,
        ).length;
      }
      return drawn;
    },
    { regions, inset, band },
  );
}

/** The mean lightness of a screenshot of `target`, from 0 (black) to 1 (white). */
export async function meanLightness(page: Page, target: Locator): Promise<number> {
  return (await screenshotPixels(page, target)).evaluate(({ data: pixels }) => {
    let sum = 0;
    for (let n = 0; n < pixels.length; n += 4) sum += (pixels[n] + pixels[n + 1] + pixels[n + 2]) / 3;
    return sum / (pixels.length / 4) / 255;
  });
}
