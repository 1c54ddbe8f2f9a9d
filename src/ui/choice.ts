/**
 * A reader's choice kept for the next visit (the language, the theme) in localStorage. Without
 * storage (private mode, a sandboxed frame) nothing is kept and nothing throws: the page
 * falls back to the browser's preference.
 */
export function rememberedChoice(key: string): string | null {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

export function rememberChoice(key: string, value: string): void {
  try {
    localStorage.setItem(key, value);
  } catch {
    // Nothing kept: the choice holds for this page only.
  }
}
