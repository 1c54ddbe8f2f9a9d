/**
 * The Chromium that the browser tests, `npm run bench:page` and scripts/readme-screenshot.mjs
 * run in: Debian's (apt-get install chromium), never a downloaded build, since this machine
 * cannot download browsers. CHROMIUM_PATH overrides the binary; the /usr/bin/chromium wrapper
 * script misbehaves under Playwright, so the real binary is the default. SwiftShader gives
 * headless Chromium a CPU WebGL. Plain JavaScript, so that the screenshot script can import it
 * in Node without a build step.
 */
export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? "/usr/lib/chromium/chromium";
export const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--disable-quic",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];
