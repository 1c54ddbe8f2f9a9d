/** Modules of live-formula templates, rendered at build time by build/live-formulas.ts. */
declare module "*?prerendered" {
  const html: Readonly<Record<string, string>>;
  export default html;
}
