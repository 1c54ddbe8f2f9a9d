/** unknownLangMessage: an address's lang= that names no language of the site is said, once. */
import { describe, expect, it } from "vitest";
import { LANGS } from "../../src/i18n/lang";
import { unknownLangMessage } from "../../src/url/links";

describe("unknownLangMessage", () => {
  it("says nothing for a language of the site or no lang= at all", () => {
    for (const lang of LANGS) {
      expect(unknownLangMessage("?scene=rotation", lang)).toBeUndefined();
      for (const requested of LANGS) expect(unknownLangMessage(`?lang=${requested}`, lang)).toBeUndefined();
    }
  });

  it("names the wrong value and the right ones in the page's language, as text cut to 24 characters", () => {
    expect(unknownLangMessage("?lang=de", "pl")).toBe(
      "Parametr „lang” może mieć wartość pl lub en; „de” do nich nie należy, więc strona jest po polsku.",
    );
    expect(unknownLangMessage("?lang=", "en")).toBe(
      "The “lang” parameter can be pl or en; “” is neither, so the page is in English.",
    );
    const long = unknownLangMessage(`?lang=${"x".repeat(100)}`, "en") ?? "";
    expect(long).toContain(`“${"x".repeat(24)}”`);
    expect(long).not.toContain("x".repeat(25));
  });
});
