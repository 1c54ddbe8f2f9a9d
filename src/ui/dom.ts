/**
 * The DOM helpers every page, figure and exercise uses: elements built without HTML strings,
 * page-unique ids, buttons that keep the focus when they become unavailable, and formula
 * boxes that are a tab stop only while they scroll. No quaternion code: the lesson's first
 * view loads this, and not the quaternion module.
 */

let nextId = 0;
/** A page-unique id, for label/for and aria-describedby pairs. */
export function uniqueId(prefix: string): string {
  nextId += 1;
  return `${prefix}-${nextId}`;
}

/** `el("p", { class: "note" }, "text")`: attributes as strings, children as nodes or plain text. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  element.append(...children);
  return element;
}

/**
 * A formula box that scrolls sideways (a phone too narrow for the formula) becomes a
 * focusable, named group, so keyboard users can scroll it too; one that fits is no tab stop.
 * KaTeX's last pixel or two past the edge do not count. Returns whether the box scrolls.
 */
export function markScrollable(box: HTMLElement, label: string): boolean {
  const scrolls = box.scrollWidth - box.clientWidth > 3;
  if (scrolls) {
    box.tabIndex = 0;
    box.setAttribute("role", "group");
    box.setAttribute("aria-label", label);
  } else {
    box.removeAttribute("tabindex");
    box.removeAttribute("role");
    box.removeAttribute("aria-label");
  }
  return scrolls;
}

export function button(
  label: string,
  onClick: () => void,
  attributes: Record<string, string> = {},
): HTMLButtonElement {
  const b = el("button", { type: "button", ...attributes }, label);
  b.addEventListener("click", () => {
    if (isAvailable(b)) onClick();
  });
  return b;
}

/**
 * Makes a button unavailable with `aria-disabled`, not `disabled`: a disabled button that has
 * the keyboard focus drops it to <body>, and a keyboard user must Tab again from the top of the
 * page (as when Step forward reaches the end). This one keeps the focus, is announced as
 * unavailable, looks dimmed (the CSS matches `[aria-disabled="true"]`) and `button` ignores
 * its clicks.
 */
export function setAvailable(control: HTMLButtonElement, available: boolean): void {
  if (available) control.removeAttribute("aria-disabled");
  else control.setAttribute("aria-disabled", "true");
}

export function isAvailable(control: HTMLButtonElement): boolean {
  return !control.disabled && control.getAttribute("aria-disabled") !== "true";
}

/**
 * Hides `element`; if it has the keyboard focus, the focus moves to `next` first, so that it
 * does not drop to <body>.
 */
export function hideKeepingFocus(
  element: HTMLElement,
  hidden: boolean,
  next: () => HTMLElement | null,
): void {
  if (hidden && element.ownerDocument.activeElement === element) next()?.focus();
  element.hidden = hidden;
}
