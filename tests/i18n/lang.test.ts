import { expect, test } from "vitest";
import { chooseLang, detectLang, languagePageUrl } from "../../src/i18n/lang";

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

test("the site's root sends to ?lang= first, then the choice made with the switch, then the browser's", () => {
  expect(chooseLang("?lang=en", "pl", ["pl-PL"])).toBe("en");
  expect(chooseLang("", "en", ["pl-PL"])).toBe("en");
  expect(chooseLang("", "pl", ["de"])).toBe("pl");
  expect(chooseLang("", null, ["pl-PL"])).toBe("pl");
  expect(chooseLang("", "klingon", ["de"])).toBe("en");
});

test("an old address lands on the language's page with its state and fragment, without lang", () => {
  expect(
    languagePageUrl("https://example.org/c/index.html?lang=en&scene=rotation&angle=45#scene-rotation", "en/"),
  ).toBe("https://example.org/c/en/?scene=rotation&angle=45#scene-rotation");
  expect(languagePageUrl("https://example.org/c/?exercise=norm&seed=5", "pl/")).toBe(
    "https://example.org/c/pl/?exercise=norm&seed=5",
  );
  expect(languagePageUrl("https://example.org/c/pl/?lang=en&scene=units", "../en/")).toBe(
    "https://example.org/c/en/?scene=units",
  );
});
