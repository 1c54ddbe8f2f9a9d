import { defineConfig } from "@playwright/test";
import { CHROMIUM_ARGS, CHROMIUM_PATH } from "./tests/browser/chromium.mjs";

// Browser tests run in Debian's Chromium with CPU WebGL: see tests/browser/chromium.mjs.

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
