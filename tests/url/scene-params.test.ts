import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { LANGS } from "../../src/i18n/lang";
import { parseQuaternion } from "../../src/math/parse";
import { Quaternion } from "../../src/math/quaternion";
import { SCENE_IDS, type SceneId } from "../../src/scenes/registry";
import type { SlerpState } from "../../src/scenes/slerp";
import { paramsOf, readSceneParams, SCENE_PARAMS, writeSceneParams } from "../../src/url/scene-params";

const read = <Id extends SceneId>(scene: Id, query: string, lang: "pl" | "en" = "en") =>
  readSceneParams(scene, new URLSearchParams(query), lang);

describe("reading the documented examples", () => {
  test("rotation: axis, angle in degrees, p", async () => {
    const { patch, errors } = await read("rotation", "axis=0,0,1&angle=90&p=1,0,0&inverse=1");
    expect(errors).toEqual([]);
    expect(patch).toEqual({ axis: [0, 0, 1], angleDeg: 90, p: [1, 0, 0], inverse: true });
  });

  test("product: quaternions in the lecture's notation, URL-encoded or not", async () => {
    const query = `a=${encodeURIComponent("[2,-2i+3j-4k]")}&b=[1,-2i+5j-6k]&lambda=-1.5`;
    const { patch, errors } = await read("product", query);
    expect(errors).toEqual([]);
    expect(parseQuaternion(patch.a as string).equals(new Quaternion(2, -2, 3, -4), 0)).toBe(true);
    // An unencoded "+" in a query is a space; the notation allows free spacing, so it still reads.
    expect(parseQuaternion(patch.b as string).equals(new Quaternion(1, -2, 5, -6), 0)).toBe(true);
    expect(patch.lambda).toBe(-1.5);
  });

  test("a quaternion is read as a field reads it: fractions, roots, the four components", async () => {
    const query = `a=${encodeURIComponent("[1/2, √2 i]")}&b=${encodeURIComponent("[3, 1, -2, 1]")}`;
    const { patch, errors } = await read("product", query);
    expect(errors).toEqual([]);
    expect(parseQuaternion(patch.a as string).equals(new Quaternion(0.5, Math.SQRT2, 0, 0), 1e-15)).toBe(
      true,
    );
    expect(patch.b).toBe("[3, i - 2j + k]");
  });

  test("a + typed by hand before a root or a term is a plus, not a product", async () => {
    // As a browser's address bar sends them: "+" unencoded, "√" percent-encoded.
    for (const [typed, expected] of [
      ["√2/2+√2/2k", [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
      ["sqrt(2)/2+sqrt(2)/2k", [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
      ["[√2/2,0i+0j+√2/2k]", [Math.SQRT1_2, 0, 0, Math.SQRT1_2]],
      ["1+√2k", [1, 0, 0, Math.SQRT2]],
      ["[2,-2i+3j-4k]", [2, -2, 3, -4]],
    ] as const) {
      const query = `q=${typed.replace(/[√[\]]/g, encodeURIComponent)}`;
      const { patch, errors } = await read("convert", query);
      expect(errors, typed).toEqual([]);
      expect(patch.q, typed).toEqual(expected.map((n) => expect.closeTo(n, 12)));
    }
    // Text that reads neither way names its problem in the reading with "+": here the "x".
    const { errors } = await read("product", "a=[2,-2i 3j-4x]");
    expect(errors).toHaveLength(1);
    const reason = errors[0].slice(errors[0].indexOf("”:") + 2);
    expect(reason).toContain("“x”");
    expect(reason).not.toContain("3j");
    // The site's own links, spaces and all, read as they were written.
    const written = new URLSearchParams(writeSceneParams("product", { a: "[2, -2i + 3j - 4k]" }));
    expect((await readSceneParams("product", written, "en")).patch.a).toBe("[2, -2i + 3j - 4k]");
  });

  test("a quaternion where an axis and angle are asked for is refused, in the page's language", async () => {
    for (const lang of LANGS) {
      const { patch, errors } = await read("slerp", "q1=[0.966,0,0,0.259]&q2=0,0,1,90", lang);
      expect(patch).toEqual({ qb: { axis: [0, 0, 1], angleDeg: 90 } });
      expect(errors).toHaveLength(1);
      expect(errors[0]).toContain(lang === "pl" ? "osi i kąta" : "axis and angle");
    }
    const notation = await read("noncommutative", `q1=${encodeURIComponent("[0.5, 0.5i + 0.5j + 0.5k]")}`);
    expect(notation.patch).toEqual({});
    expect(notation.errors[0]).toContain("not a quaternion");
    // An axis and angle in brackets is what it says.
    expect((await read("slerp", "q1=[0,0,1,90]")).patch).toEqual({ qa: { axis: [0, 0, 1], angleDeg: 90 } });
  });

  test("noncommutative and composition: q1=AXIS,ANGLE", async () => {
    const { patch, errors } = await read("composition", "q1=1,0,0,90&q2=0,1,0,-45&p=(1, 2, 3)");
    expect(errors).toEqual([]);
    expect(patch).toEqual({
      q1: { axis: [1, 0, 0], angleDeg: 90 },
      q2: { axis: [0, 1, 0], angleDeg: -45 },
      p: [1, 2, 3],
    });
  });

  test("numbers keep the digits the figures print: angles to 0.1°, t to 0.01", async () => {
    expect((await read("rotation", "angle=12.345")).patch).toEqual({ angleDeg: 12.3 });
    expect((await read("composition", "q1=1,0,0,-44.96")).patch).toEqual({
      q1: { axis: [1, 0, 0], angleDeg: -45 },
    });
    expect((await read("slerp", "t=0.123456")).patch).toEqual({ t: 0.12 });
    expect((await read("product", "lambda=0.123456")).patch).toEqual({ lambda: 0.123456 });
  });

  test("absent parameters are simply left out", async () => {
    expect(await read("rotation", "")).toEqual({ patch: {}, errors: [] });
  });
});

describe("bad parameters: a message in the page's language, the parameter left out", () => {
  const cases: [Parameters<typeof readSceneParams>[0], string, string][] = [
    ["rotation", "axis=0,0,0", "axis"],
    ["rotation", "axis=NaN,0,1", "axis"],
    ["rotation", "axis=1,2", "axis"],
    ["rotation", "angle=1e308", "angle"],
    ["rotation", "angle=", "angle"],
    ["rotation", "p=<script>alert(1)</script>", "p"],
    ["product", "a=[1,2i", "a"],
    ["product", "a=", "a"],
    ["product", "a=<img src=x onerror=alert(1)>", "a"],
    ["product", "lambda=Infinity", "lambda"],
    ["units", "a=x", "a"],
    ["noncommutative", "q1=0,0,0,90", "q1"],
    ["noncommutative", "q1=1,0,0", "q1"],
    ["slerp", "t=2", "t"],
    ["rotation", "inverse=maybe", "inverse"],
  ];
  test.each(cases)("%s ?%s", async (scene, query, name) => {
    for (const lang of LANGS) {
      const { patch, errors } = await read(scene, query, lang);
      expect(Object.keys(patch)).toEqual([]);
      expect(errors).toHaveLength(1);
      expect(errors[0]).toContain(name);
      expect(errors[0]).toMatch(lang === "pl" ? /Parametr/ : /Ignored the parameter/);
    }
  });

  test("the message says what the parameter takes, whether it is unreadable or out of range", async () => {
    for (const query of ["angle=abc", "angle=1,2", "angle=1000"]) {
      expect((await read("rotation", query)).errors[0], query).toContain(
        "an angle in degrees from −360 to 360",
      );
      expect((await read("rotation", query, "pl")).errors[0], query).toContain(
        "kąt w stopniach od −360 do 360",
      );
    }
    for (const query of ["t=abc", "t=5"])
      expect((await read("slerp", query)).errors[0], query).toContain("a number from 0 to 1");
    expect((await read("rotation", "p=1,2")).errors[0]).toContain("expected 3 numbers separated by commas");
    expect((await read("rotation", "p=1,2", "pl")).errors[0]).toContain("oczekiwano 3 liczb rozdzielonych");
  });

  test("an axis that would print as (0, 0, 0) is refused like the zero vector", async () => {
    for (const query of ["axis=1e-300,0,0", "axis=0.0004,0,-0.0004"]) {
      const { patch, errors } = await read("rotation", query);
      expect(patch, query).toEqual({});
      expect(errors[0]).toContain(
        "The rotation axis cannot be the zero vector: give at least one component of 0.001",
      );
    }
    expect((await read("noncommutative", "q1=1e-300,0,0,90")).errors[0]).toContain(
      "The rotation axis cannot be the zero vector",
    );
    expect((await read("rotation", "axis=0,0,0", "pl")).errors[0]).toContain("co najmniej 0,001");
    expect(await read("rotation", "axis=0.001,0,0")).toEqual({ patch: { axis: [0.001, 0, 0] }, errors: [] });
  });

  test("between's target is refused as a direction, in the figure's words: b is no rotation axis", async () => {
    for (const query of ["to=0,0,0", "to=0.0001,0,0"]) {
      const { patch, errors } = await read("between", query, "pl");
      expect(patch, query).toEqual({});
      expect(errors[0]).toContain("Kierunek nie może być wektorem zerowym");
      expect(errors[0]).not.toContain("Oś obrotu");
    }
    expect((await read("between", "to=0,0,0")).errors[0]).toContain("A direction cannot be the zero vector");
    expect(await read("between", "to=0,0.001,0")).toEqual({ patch: { to: [0, 0.001, 0] }, errors: [] });
  });

  test("Euler angles too large for the sliders are told the sliders' ranges, however large", async () => {
    for (const angles of ["200,0,0", "1000000,0,0", "1e308,0,0", "1e400,0,0", "0,1e7,0"]) {
      const { patch, errors } = await read("euler", `angles=${angles}`);
      expect(patch, angles).toEqual({});
      expect(errors[0], angles).toContain(
        "the first and third from −180 to 180, the middle one from −90 to 90",
      );
    }
    expect((await read("euler", "angles=1,2")).errors[0]).toContain("expected 3 numbers separated by commas");
  });

  test("one bad parameter does not spoil the good ones", async () => {
    const { patch, errors } = await read("rotation", "axis=0,0,0&angle=45");
    expect(patch).toEqual({ angleDeg: 45 });
    expect(errors).toHaveLength(1);
  });
});

describe("round trip: what a scene's state writes, the same scene reads back", () => {
  const vec = fc.tuple(
    fc.integer({ min: -50, max: 50 }),
    fc.integer({ min: -50, max: 50 }),
    fc.integer({ min: 1, max: 50 }),
  );
  const rot = fc.record({ axis: vec, angleDeg: fc.integer({ min: -360, max: 360 }) });
  test("rotation", async () => {
    await fc.assert(
      fc.asyncProperty(
        vec,
        fc.integer({ min: -360, max: 360 }),
        vec,
        fc.boolean(),
        async (axis, angleDeg, p, inverse) => {
          const state = { axis, angleDeg, p, inverse };
          const query = new URLSearchParams(writeSceneParams("rotation", state)).toString();
          expect(await read("rotation", query)).toEqual({ patch: state, errors: [] });
        },
      ),
    );
  });
  test("composition", async () => {
    await fc.assert(
      fc.asyncProperty(rot, rot, vec, async (q1, q2, p) => {
        const state = { q1, q2, p };
        const query = new URLSearchParams(writeSceneParams("composition", state)).toString();
        expect(await read("composition", query)).toEqual({ patch: state, errors: [] });
      }),
    );
  });
  test("product", async () => {
    const q = fc
      .tuple(
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
      )
      .map(([s, x, y, z]) => new Quaternion(s, x, y, z).toString());
    await fc.assert(
      fc.asyncProperty(q, q, fc.integer({ min: -10, max: 10 }), async (a, b, lambda) => {
        const state = { a, b, lambda };
        const query = new URLSearchParams(writeSceneParams("product", state)).toString();
        expect(await read("product", query)).toEqual({ patch: state, errors: [] });
      }),
    );
  });
});

test("fuzz: thousands of random strings through every parameter of every scene never throw", async () => {
  const hostile = fc.oneof(
    fc.string({ maxLength: 40 }),
    fc.string({ unit: "binary", maxLength: 40 }),
    fc.constantFrom(
      "",
      "NaN",
      "Infinity",
      "-0",
      "1e999",
      "[",
      "]",
      "((1,2,3)",
      "<script>alert(1)</script>",
      "0,0,0",
    ),
    fc
      .array(
        fc.constantFrom("1", "-", "+", ",", "i", "j", "k", "[", "]", "(", ")", ".", "e", " ", "−", "9e9"),
        {
          maxLength: 20,
        },
      )
      .map((parts) => parts.join("")),
  );
  let runs = 0;
  await fc.assert(
    fc.asyncProperty(
      fc.constantFrom(...SCENE_IDS),
      hostile,
      fc.constantFrom(...LANGS),
      async (scene, text, lang) => {
        for (const param of SCENE_PARAMS[scene]) {
          const params = new URLSearchParams();
          params.set(param.name, text);
          const { patch, errors } = await readSceneParams(scene, params, lang);
          // Either the value was read or there is exactly one message about it; never both, never neither.
          expect(Object.keys(patch).length + errors.length).toBe(1);
          for (const value of Object.values(patch)) expect(JSON.stringify(value)).not.toMatch(/null|NaN/);
          runs++;
        }
      },
    ),
    { numRuns: 1500 },
  );
  expect(runs).toBeGreaterThanOrEqual(1500);
});

describe("typed by each scene's state", () => {
  test("a parameter's key must be a key of the scene's state, and its reader of that key's type", () => {
    const slerp = paramsOf<SlerpState>();
    const t = slerp("t", "t", (text) => Number(text), String);
    expect(t.read("0.25", "en")).toBe(0.25);
    // @ts-expect-error: SlerpState has no key "negate" (the URL's name is not the state's key).
    slerp("negate", "negate", () => true, String);
    // @ts-expect-error: negateB is a boolean, not a number.
    slerp("negate", "negateB", () => 1, String);
  });
});

describe("a quaternion parameter loads the reader first", () => {
  test("when the reader cannot be loaded, the message says so in the page's language, not that the text is bad", async () => {
    vi.resetModules();
    vi.doMock("../../src/input/reader", () => {
      throw new Error("offline");
    });
    try {
      const { readSceneParams: readOffline } = await import("../../src/url/scene-params");
      const en = await readOffline("convert", new URLSearchParams("q=[1,0,0,0]&order=XYZ"), "en");
      expect(en.patch).toEqual({ order: "XYZ" });
      expect(en.errors).toEqual([
        "Ignored the parameter “q=[1,0,0,0]”: the code that reads it could not be loaded: check the connection and reload the page.",
      ]);
      const pl = await readOffline("product", new URLSearchParams("a=[1,2i]"), "pl");
      expect(pl.errors[0]).toContain("nie udało się wczytać kodu");
    } finally {
      vi.doUnmock("../../src/input/reader");
      vi.resetModules();
    }
  });
});
