import { defineConfig } from "@playwright/test";

/**
 * Browser tests run in Debian's Chromium (apt-get install chromium), never a downloaded
 * build: this machine cannot download browsers. CHROMIUM_PATH overrides the binary; the
 * /usr/bin/chromium wrapper script misbehaves under Playwright, so the real binary is the
 * default. SwiftShader gives headless Chromium a CPU WebGL.
 */
export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? "/usr/lib/chromium/chromium";
export const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--disable-quic",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];
const PORT = Number(process.env.E2E_PORT ?? 4179);

export default defineConfig({
  testDir: "tests/browser",
  testMatch: "**/*.spec.ts",
  fullyParallel: false,
  // One worker: the machine has two cores, and SwiftShader draws WebGL on the CPU.
  workers: 1,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 15_000 },
  reporter: process.env.CI ? [["list"]] : [["list"]],
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    browserName: "chromium",
    launchOptions: { executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS },
    viewport: { width: 1280, height: 900 },
    trace: "off",
  },
  projects: [
    { name: "webgl", testIgnore: "**/no-webgl.spec.ts" },
    {
      name: "no-webgl",
      testMatch: "**/no-webgl.spec.ts",
      use: {
        launchOptions: {
          executablePath: CHROMIUM_PATH,
          args: ["--no-sandbox", "--disable-quic", "--disable-gpu", "--disable-software-rasterizer"],
        },
      },
    },
  ],
  webServer: {
    // The production build, served as a static site would be.
    command: `npm run build && node_modules/.bin/vite preview --port ${PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 180_000,
    stdout: "ignore",
    stderr: "pipe",
  },
});
