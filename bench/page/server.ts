/**
 * A tiny static file server for the bench: the built site as a plain host serves it, with
 * gzip (level 9, like a well-configured host) for text types, so the bytes a page transfers
 * and the timings under a throttled connection are what a reader would get. Fonts (woff2,
 * already compressed) and images go out as they are. Nothing is cached by the browser
 * (no-store): every page load in the bench starts cold.
 *
 * It listens on 127.0.0.1 on a port the system picks, so it never clashes with another
 * server (the lead's preview, the browser tests); `close()` stops it.
 */
import { readFile } from "node:fs/promises";
import { createServer } from "node:http";
import type { AddressInfo } from "node:net";
import { extname, join, normalize, sep } from "node:path";
import { gzipSync } from "node:zlib";

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".json": "application/json",
  ".woff2": "font/woff2",
  ".woff": "font/woff",
  ".ttf": "font/ttf",
  ".png": "image/png",
};
const COMPRESSED = new Set([".html", ".js", ".css", ".svg", ".json"]);

export interface StaticServer {
  readonly origin: string;
  close(): Promise<void>;
}

export async function serveStatic(folder: string): Promise<StaticServer> {
  const root = normalize(folder + sep);
  const cache = new Map<string, { body: Buffer; gzipped: boolean }>();

  const load = async (path: string): Promise<{ body: Buffer; gzipped: boolean }> => {
    const cached = cache.get(path);
    if (cached) return cached;
    const raw = await readFile(path);
    const gzipped = COMPRESSED.has(extname(path));
    const entry = { body: gzipped ? gzipSync(raw, { level: 9 }) : raw, gzipped };
    cache.set(path, entry);
    return entry;
  };

  const server = createServer((request, response) => {
    const url = new URL(request.url ?? "/", "http://localhost");
    let path = normalize(join(root, decodeURIComponent(url.pathname)));
    if (!path.startsWith(root)) {
      response.writeHead(403).end();
      return;
    }
    if (path.endsWith(sep)) path = join(path, "index.html");
    load(path).then(
      ({ body, gzipped }) => {
        response.writeHead(200, {
          "Content-Type": TYPES[extname(path)] ?? "application/octet-stream",
          "Content-Length": body.length,
          "Cache-Control": "no-store",
          ...(gzipped ? { "Content-Encoding": "gzip" } : {}),
        });
        response.end(body);
      },
      () => response.writeHead(404).end(),
    );
  });
  // Keep-alive sockets would hold close() open until they time out.
  server.keepAliveTimeout = 1000;
  await new Promise<void>((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", resolve);
  });
  const { port } = server.address() as AddressInfo;
  return {
    origin: `http://127.0.0.1:${port}`,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}
