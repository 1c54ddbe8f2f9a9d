/**
 * The embed code an instructor copies into a course page: the <iframe>, and the script that
 * sizes it from the embed's resize messages (./protocol.ts). Loaded on the press of "Embed
 * code", so the embeds themselves do not carry it.
 */
import { MESSAGE } from "./protocol";

/**
 * The optional script of the copied snippet: it sets each of our iframes to the height its
 * content posts, so that the course page scrolls and the frame never does. Without it (a
 * course page that allows no inline script) the iframe keeps its height attribute.
 *
 * A frame wholly above the window (a reader who followed a link to a heading further down)
 * changes height without moving what is being read, which follows it in the page's flow.
 * Chromium's and Firefox's scroll anchoring does that on their own most of the time, but not
 * always while a page loads: the script scrolls by whatever the browser has not made up, so
 * the two never add up, and at once, whatever the course page's scroll-behavior.
 */
export const RESIZE_SCRIPT = `<script>
addEventListener("message", (event) => {
  if (event.data?.type !== "${MESSAGE.resize}" || !(event.data.height > 0)) return;
  for (const frame of document.querySelectorAll("iframe")) {
    if (frame.contentWindow !== event.source) continue;
    const before = frame.getBoundingClientRect(), y = scrollY;
    frame.style.height = Math.ceil(event.data.height) + "px";
    const by = y + frame.getBoundingClientRect().height - before.height - scrollY;
    if (before.bottom <= 0 && by) scrollBy({ top: by, behavior: "instant" });
  }
});
</script>`;

/**
 * A ready <iframe> for a course page, and the script that sizes it. Attribute values are
 * escaped: the title comes from our tables, the URL from the state.
 */
export function iframeSnippet(src: string, title: string): string {
  const attr = (text: string): string =>
    text.replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;");
  return `<iframe src="${attr(src)}" title="${attr(title)}" width="100%" height="600" style="border:0;max-width:100%;display:block" loading="lazy" allow="clipboard-write"></iframe>
${RESIZE_SCRIPT}`;
}
