/**
 * KaTeX's stylesheet offers each font as woff2, woff and ttf. Every browser the site supports
 * reads woff2, so the other two are only bytes in the stylesheet (which blocks the first
 * text) and files in the build: this keeps woff2 alone.
 */
import type { Plugin } from "vite";

export function katexWoff2Only(): Plugin {
  return {
    name: "kwaterniony:katex-woff2-only",
    enforce: "pre",
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return undefined;
      const trimmed = code.replace(
        /,\s*url\([^)]*\.woff\)\s*format\("woff"\),\s*url\([^)]*\.ttf\)\s*format\("truetype"\)/g,
        "",
      );
      if (trimmed === code) throw new Error("KaTeX's @font-face rules changed: update build/katex-fonts.ts");
      return { code: trimmed, map: null };
    },
  };
}
