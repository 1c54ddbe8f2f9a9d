import { defineConfig } from "vite";

// base "./" makes every URL in the build relative, so the site works from any sub-path
// (a course server's /course/quaternions/) and from a plain static file server.
export default defineConfig({
  base: "./",
  build: { target: "es2022" },
});
