/**
 * Copying a ready text (a link, an embed snippet) for the reader: to the clipboard when the
 * browser allows it, otherwise shown selected in a read-only box so it can be copied by hand
 * (no permission, an insecure origin, a frame without clipboard-write). The status line says
 * which happened.
 */
import type { Bilingual, Lang } from "../i18n/lang";
import { el } from "./dom";

const TEXT: Bilingual<{ copied: string; copyByHand: string }> = {
  pl: { copied: "Skopiowano do schowka.", copyByHand: "Skopiuj ręcznie (zaznaczono):" },
  en: { copied: "Copied to the clipboard.", copyByHand: "Copy it by hand (selected):" },
};

export interface Copier {
  /** The status line and the fallback box, to place after the buttons. */
  readonly elements: readonly HTMLElement[];
  copy(text: string): void;
}

export function createCopier(lang: Lang): Copier {
  const t = TEXT[lang];
  const status = el("p", { class: "copy-status", role: "status" });
  const manual = el("textarea", {
    class: "copy-manual",
    readonly: "",
    rows: "3",
    "aria-label": t.copyByHand,
  });
  manual.hidden = true;
  const fallback = (text: string): void => {
    status.textContent = t.copyByHand;
    manual.value = text;
    manual.hidden = false;
    manual.focus();
    manual.select();
  };
  return {
    elements: [status, manual],
    copy(text) {
      manual.hidden = true;
      if (!navigator.clipboard?.writeText) {
        fallback(text);
        return;
      }
      navigator.clipboard.writeText(text).then(
        () => {
          status.textContent = t.copied;
        },
        () => fallback(text),
      );
    },
  };
}
