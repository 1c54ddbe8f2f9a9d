import { defineConfig } from "vitest/config";
import { liveFormulas } from "./build/live-formulas.ts";

export default defineConfig({
  // Figures import their prerendered live formulas, in the tests as in the site.
  plugins: [liveFormulas()],
  test: {
    include: ["tests/**/*.test.ts"],
    environment: "node",
    setupFiles: ["tests/setup.ts"],
  },
});
