/**
 * KaTeX's stylesheet in the build.
 *
 * - Fonts as woff2 only. KaTeX offers each font as woff2, woff and ttf; every browser the site
 *   supports reads woff2, so the other two are only bytes in a stylesheet that blocks the first
 *   text, and files in the build.
 * - The lesson pages' subset (`katex/dist/katex.min.css?lesson`). A lesson page's first view
 *   shows formulas rendered when the site was built, and they use about a fifth of KaTeX's
 *   rules and a third of its fonts. The pages link only those rules; the whole stylesheet comes
 *   with the code that renders formulas in the page (src/ui/tex.ts, src/scenes/live-tex.ts),
 *   before a figure or an exercise shows one. Loaded later, it repeats the subset's rules, so
 *   the cascade does not change when it arrives; the site's own rules on KaTeX's elements are
 *   more specific than KaTeX's and do not depend on the order either. The subset also holds
 *   the rules of the classes that stand for KaTeX's inline styles (build/lesson-markup.ts).
 */
import type { Plugin } from "vite";
import { lessonMarkup } from "./lesson-markup.ts";

const KATEX_CSS = /katex(\.min)?\.css($|\?)/;
const LESSON_QUERY = /\?(.*&)?lesson(&|$)/;

export function katexStylesheet(): Plugin {
  let building = false;
  return {
    name: "kwaterniony:katex-stylesheet",
    enforce: "pre",
    configResolved(config) {
      building = config.command === "build";
    },
    async transform(code, id) {
      if (!KATEX_CSS.test(id)) return undefined;
      const woff2 = woff2Only(code);
      // The dev server's pages keep KaTeX's inline styles and take the whole stylesheet.
      if (!LESSON_QUERY.test(id) || !building) return { code: woff2, map: null };
      const markup = await lessonMarkup({ compact: true });
      return { code: `${subsetStylesheet(woff2, markup.classes)}\n${markup.styleRules}`, map: null };
    },
  };
}

export function woff2Only(css: string): string {
  const trimmed = css.replace(
    /,\s*url\([^)]*\.woff\)\s*format\("woff"\),\s*url\([^)]*\.ttf\)\s*format\("truetype"\)/g,
    "",
  );
  if (trimmed === css) throw new Error("KaTeX's @font-face rules changed: update build/katex-stylesheet.ts");
  return trimmed;
}

/**
 * The rules of a flat stylesheet (KaTeX's has no nesting but @font-face) that can match an
 * element whose classes are all in `used`: a selector is kept when every class it requires is
 * used (a class inside :not() is not required), a rule when one of its selectors is. A font face is kept when a kept rule names its
 * family. Any other at-rule is kept whole, as this cannot tell what it matches.
 */
export function subsetStylesheet(css: string, used: ReadonlySet<string>): string {
  const rules = topLevelRules(css);
  const kept: string[] = [];
  const families = new Set<string>();
  for (const rule of rules) {
    if (rule.startsWith("@font-face")) continue;
    if (rule.startsWith("@")) {
      kept.push(rule);
      continue;
    }
    const open = rule.indexOf("{");
    const selectors = rule
      .slice(0, open)
      .split(",")
      .filter((selector) => classesRequired(selector).every((name) => used.has(name)));
    if (selectors.length === 0) continue;
    kept.push(selectors.join(",") + rule.slice(open));
    for (const [family] of rule.slice(open).matchAll(/KaTeX_\w+/g)) families.add(family);
  }
  const faces = rules.filter((rule) => {
    if (!rule.startsWith("@font-face")) return false;
    const family = /font-family:\s*"?(KaTeX_\w+)/.exec(rule)?.[1];
    return family !== undefined && families.has(family);
  });
  return [...faces, ...kept].join("\n");
}

/** The classes an element needs to match `selector`: none of those inside :not(). */
function classesRequired(selector: string): string[] {
  const positive = selector.replace(/:not\([^)]*\)/g, "");
  return [...positive.matchAll(/\.(-?[_a-zA-Z][\w-]*)/g)].map(([, name]) => name);
}

function topLevelRules(css: string): string[] {
  const rules: string[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < css.length; i++) {
    if (css[i] === "{") depth++;
    else if (css[i] === "}" && --depth === 0) {
      const rule = css.slice(start, i + 1).trim();
      if (rule) rules.push(rule);
      start = i + 1;
    }
  }
  if (depth !== 0 || css.slice(start).trim())
    throw new Error("KaTeX's stylesheet is not a flat list of rules");
  return rules;
}
