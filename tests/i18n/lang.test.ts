import { expect, test } from "vitest";
import { detectLang } from "../../src/i18n/lang";

test("?lang= wins over the browser", () => {
  expect(detectLang("?lang=pl", ["en-US"])).toBe("pl");
  expect(detectLang("?lang=en", ["pl-PL"])).toBe("en");
});

test("otherwise Polish for pl and pl-*, English for everything else", () => {
  expect(detectLang("", ["pl"])).toBe("pl");
  expect(detectLang("", ["pl-PL", "en"])).toBe("pl");
  expect(detectLang("", ["PL-pl"])).toBe("pl");
  expect(detectLang("", ["en-GB", "pl"])).toBe("en");
  expect(detectLang("", ["de"])).toBe("en");
  expect(detectLang("", [])).toBe("en");
});

test("an unknown lang value is ignored, not an error", () => {
  expect(detectLang("?lang=<script>", ["pl-PL"])).toBe("pl");
  expect(detectLang("?lang=", ["de"])).toBe("en");
  expect(detectLang("?lang=plx", ["de"])).toBe("en");
});
