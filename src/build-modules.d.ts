/** Modules that the build makes (build/*.ts). */

/** Live-formula templates, rendered by build/live-formulas.ts. */
declare module "*?prerendered" {
  const html: Readonly<Record<string, string>>;
  export default html;
}

/** KaTeX's rules that the lesson's prerendered formulas use, chosen by build/katex-stylesheet.ts. */
declare module "*.css?lesson" {}
