// @vitest-environment happy-dom
/**
 * Light and dark: every colour of base.css and the lesson's has a value for each theme, and
 * text keeps WCAG AA contrast (4.5:1, 3:1 for borders that carry meaning) on the backgrounds it
 * sits on, in both; the figures' palette follows the theme shown; the choice of theme is read
 * and watched as src/ui/theme.ts says.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { afterEach, describe, expect, it, vi } from "vitest";
import { colourIn, PALETTE } from "../../src/scenes/palette";
import { luminance } from "../../src/scenes/three/labels";
import {
  CHOSEN_THEME_KEY,
  currentTheme,
  onThemeChange,
  showTheme,
  THEMES,
  type Theme,
} from "../../src/ui/theme";

const CSS = ["src/styles/base.css", "src/styles/lesson.css"]
  .map((file) => readFileSync(file, "utf8"))
  .join("\n");

/** Each `--name: light-dark(#light, #dark)` of the site's stylesheets, as [light, dark]. */
function pairs(): Map<string, [string, string]> {
  const found = new Map<string, [string, string]>();
  for (const [, name, light, dark] of CSS.matchAll(
    /(--[a-z-]+):\s*light-dark\((#[0-9a-f]{6}),\s*(#[0-9a-f]{6})\)/g,
  )) {
    found.set(name, [light, dark]);
  }
  return found;
}

function contrast(a: string, b: string): number {
  const [high, low] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (high + 0.05) / (low + 0.05);
}

const colour = (name: string, theme: Theme): string => {
  const pair = pairs().get(name);
  if (!pair) throw new Error(`${name} has no light-dark() pair`);
  return pair[theme === "light" ? 0 : 1];
};

describe("the site's colours in both themes", () => {
  it("has a light and a dark value for every colour of the page", () => {
    expect([...pairs().keys()]).toEqual(
      expect.arrayContaining([
        "--ink",
        "--ink-muted",
        "--paper",
        "--paper-alt",
        "--accent",
        "--error",
        "--ok",
        "--focus",
      ]),
    );
    // No colour of the two stylesheets is left for one theme only (print's black excepted).
    const screen = CSS.replace(/@media print \{[\s\S]*?\n\}/g, "");
    const single = [...screen.matchAll(/^\s*(--[a-z-]+):\s*#[0-9a-f]{3,8}\b/gm)].map(([, name]) => name);
    expect(single).toEqual([]);
  });

  it("leaves no colour of the other stylesheets to one theme, and no variable refers to itself", () => {
    const files = readdirSync("src", { recursive: true, encoding: "utf8" })
      .filter((file) => file.endsWith(".css"))
      .map((file) => join("src", file));
    expect(files.length).toBeGreaterThan(10);
    for (const file of files) {
      const css = readFileSync(file, "utf8").replace(/@media print \{[\s\S]*?\n\}/g, "");
      for (const [declaration] of css.matchAll(/^\s*[a-z-]+:[^;]*;/gm)) {
        // A literal colour is allowed only as a var() fallback or inside light-dark().
        const bare = declaration.replace(
          /var\(--[a-z-]+,\s*#[0-9a-fA-F]+\)|light-dark\((?:[^()]|\([^()]*\))*\)/g,
          "",
        );
        expect(bare, `${file}: ${declaration.trim()}`).not.toMatch(/#[0-9a-fA-F]{3,8}\b|rgba?\(/);
      }
      for (const [, name, value] of css.matchAll(/(--[a-z-]+):([^;]*);/g)) {
        expect(value, `${file}: ${name}`).not.toContain(`var(${name})`);
      }
    }
  });

  for (const theme of THEMES) {
    it(`keeps text readable on its backgrounds (${theme})`, () => {
      const text = [
        "--ink",
        "--ink-muted",
        "--accent",
        "--error",
        "--ok",
        "--term-orange",
        "--term-green",
        "--term-scalar",
        "--term-sab",
        "--term-sba",
        "--term-cross",
        "--lesson-muted",
        "--lesson-link",
        "--lesson-link-visited",
      ];
      for (const background of ["--paper", "--paper-alt", "--lesson-surface"]) {
        for (const name of text) {
          expect(
            contrast(colour(name, theme), colour(background, theme)),
            `${name} on ${background}`,
          ).toBeGreaterThanOrEqual(4.5);
        }
      }
      expect(
        contrast(colour("--lesson-badge-text", theme), colour("--lesson-badge-bg", theme)),
      ).toBeGreaterThanOrEqual(4.5);
      expect(contrast(colour("--error", theme), colour("--error-bg", theme))).toBeGreaterThanOrEqual(4.5);
      expect(
        contrast(colour("--accent-ink", theme), colour("--accent", theme)),
        "a pressed button",
      ).toBeGreaterThanOrEqual(4.5);
      expect(
        contrast(colour("--ink", theme), colour("--accent-tint", theme)),
        "a chosen cell",
      ).toBeGreaterThanOrEqual(4.5);
      for (const name of ["--field-border", "--focus", "--accent-bright"]) {
        expect(contrast(colour(name, theme), colour("--paper", theme)), name).toBeGreaterThanOrEqual(3);
      }
    });

    it(`gives the figures' ink-like colours contrast on the page (${theme})`, () => {
      const page = colour("--paper", theme);
      for (const name of ["rotationAxis", "ink", "guide", "muted", "lost"] as const) {
        expect(contrast(colourIn(name, theme), page), name).toBeGreaterThanOrEqual(3);
      }
    });
  }
});

describe("the theme shown", () => {
  afterEach(() => {
    showTheme(undefined);
    vi.unstubAllGlobals();
  });

  const system = (dark: boolean) => {
    const listeners = new Set<() => void>();
    const query = {
      matches: dark,
      addEventListener: (_: string, listener: () => void) => listeners.add(listener),
      removeEventListener: (_: string, listener: () => void) => listeners.delete(listener),
    };
    vi.stubGlobal("matchMedia", () => query);
    return {
      set(now: boolean) {
        query.matches = now;
        for (const listener of listeners) listener();
      },
    };
  };

  it("follows the system until a theme is chosen, and the palette with it", () => {
    system(true);
    expect(currentTheme()).toBe("dark");
    expect(PALETTE.rotationAxis).toBe(colourIn("rotationAxis", "dark"));
    showTheme("light");
    expect(currentTheme()).toBe("light");
    expect(PALETTE.rotationAxis).toBe(colourIn("rotationAxis", "light"));
    expect(colourIn("rotationAxis", "light")).not.toBe(colourIn("rotationAxis", "dark"));
    showTheme(undefined);
    expect(currentTheme()).toBe("dark");
  });

  it("tells of each change, from a choice or from the system, once", async () => {
    const os = system(false);
    const seen: Theme[] = [];
    const stop = onThemeChange((theme) => seen.push(theme));
    os.set(true);
    showTheme("dark"); // the same as shown: no change
    await Promise.resolve();
    showTheme("light");
    await new Promise((resolve) => setTimeout(resolve, 0));
    stop();
    showTheme("dark");
    await new Promise((resolve) => setTimeout(resolve, 0));
    expect(seen).toEqual(["dark", "light"]);
  });
});

/**
 * public/theme.js, run as a page runs it: the classic script in <head> that sets data-theme
 * before the first style. It cannot import, so this is what keeps its key and values the same
 * as src/ui/theme.ts's.
 */
describe("the theme set before the first style (public/theme.js)", () => {
  const script = readFileSync("public/theme.js", "utf8");

  /** The data-theme the script leaves, run on a page at `search` with `from` and `storage`. */
  function run(from: string | null, search: string, storage: () => string | null): string | null {
    let theme: string | null = null;
    const page = {
      currentScript: { getAttribute: (name: string) => (name === "data-from" ? from : null) },
      documentElement: {
        setAttribute: (name: string, value: string) => {
          if (name === "data-theme") theme = value;
        },
      },
    };
    const store = { getItem: (key: string) => (key === CHOSEN_THEME_KEY ? storage() : null) };
    new Function("document", "location", "localStorage", script)(page, { search }, store);
    return theme;
  }

  it.each(THEMES)("an embed's theme=%s is shown", (theme) => {
    expect(run("address", `?scene=rotation&theme=${theme}`, () => null)).toBe(theme);
  });

  it.each(THEMES)("the lesson's stored choice %s is shown, under the key the switch writes", (theme) => {
    expect(run("choice", "", () => theme)).toBe(theme);
  });

  it("leaves everything else to the page: bad values, the other source, no storage", () => {
    expect(run("address", "?theme=%3Cb%3Epurple%3C%2Fb%3E", () => "dark")).toBeNull();
    expect(run("address", "?theme=Dark", () => null)).toBeNull();
    expect(run("choice", "?theme=dark", () => null)).toBeNull();
    expect(run("choice", "", () => "sepia")).toBeNull();
    expect(run(null, "?theme=dark", () => "dark")).toBeNull();
    expect(() =>
      run("choice", "", () => {
        throw new DOMException("denied", "SecurityError");
      }),
    ).not.toThrow();
  });
});
