// @vitest-environment happy-dom
import fc from "fast-check";
import { Quaternion as ThreeQuaternion, Vector3 } from "three";
import { afterEach, describe, expect, it, vi } from "vitest";
import { Quaternion, type Vec3 } from "../../src/math/quaternion";
import { cross3, dot3, norm3 } from "../../src/math/vec3";
import { fromXYZW } from "../../src/math/xyzw";
import {
  betweenNumbers,
  betweenScene,
  CAMERA,
  describeBetween,
  FROM,
  mergeBetweenState,
} from "../../src/scenes/between";
import { readSceneParams } from "../../src/url/scene-params";
import { vectorArb } from "../test-utils";
import { formulaText } from "./formula-text";

const targetArb = vectorArb(5).filter((v) => norm3(v) > 1e-3);

describe("the numbers", () => {
  it("the nose lands on b, as three.js's setFromUnitVectors turns it (away from the opposite case)", () => {
    fc.assert(
      fc.property(targetArb, (to) => {
        const n = betweenNumbers({ to });
        const b = new Vector3(...to).normalize();
        const nose = n.q.rotate(FROM);
        expect(Math.hypot(nose[0] - b.x, nose[1] - b.y, nose[2] - b.z)).toBeLessThan(1e-12);
        if (dot3(FROM, [b.x, b.y, b.z]) > -0.999) {
          const t = new ThreeQuaternion().setFromUnitVectors(new Vector3(...FROM), b);
          expect(fromXYZW(t.toArray()).sameRotation(n.q, 1e-9)).toBe(true);
        }
        // The axis is perpendicular to both directions: the turn is in their plane (no turn,
        // when b points along a, has no axis to speak of).
        if (n.kind !== "same") expect(Math.abs(dot3(n.axis, FROM))).toBeLessThan(1e-9);
      }),
    );
  });

  it("by hand: to (0, 1, −1) is 90° about (0, 1, 1)/√2, so q = [√2/2, (0, ½, ½)]", () => {
    expect(betweenScene.defaultState().to).toEqual([0, 1, -1]);
    const n = betweenNumbers(betweenScene.defaultState());
    expect(n.kind).toBe("turn");
    expect(n.angleDeg).toBeCloseTo(90, 12);
    const h = Math.SQRT1_2;
    n.axis.forEach((c, k) => {
      expect(c).toBeCloseTo([0, h, h][k], 12);
    });
    expect(n.q.equals(Quaternion.fromAxisAngle([0, 1, 1], Math.PI / 2), 1e-12)).toBe(true);
    n.q.toArray().forEach((c, k) => {
      expect(c).toBeCloseTo([h, 0, 0.5, 0.5][k], 12);
    });
  });

  it("the default b is seen across its plane with a, not edge-on, from the figure's camera", () => {
    // The normal a × b must lie well off the plane of the screen, or a, b and the arc draw
    // as one line (b = (0, 1, 1) gave 0.07).
    const [px, py, pz] = CAMERA.position;
    const [tx, ty, tz] = CAMERA.target;
    const view: Vec3 = [px - tx, py - ty, pz - tz];
    const normal = cross3(FROM, betweenScene.defaultState().to);
    const cosine = Math.abs(dot3(view, normal)) / (Math.hypot(...view) * Math.hypot(...normal));
    expect(cosine).toBeGreaterThan(0.5);
  });

  it("straight back is a half turn about a chosen axis; straight on is no turn", () => {
    const back = betweenNumbers({ to: [-2, 0, 0] });
    expect(back.kind).toBe("opposite");
    expect(back.angleDeg).toBeCloseTo(180, 12);
    expect(back.cross).toBe(0);
    expect(Math.abs(dot3(back.axis, FROM))).toBeLessThan(1e-15);
    expect(betweenNumbers({ to: [3, 0, 0] }).kind).toBe("same");
    // Nearly straight back is an ordinary turn: a × b is small but not zero, and it is the axis.
    const nearly = betweenNumbers({ to: [-1, 0.0005, 0] });
    expect(nearly.kind).toBe("turn");
    expect(nearly.axis[2]).toBeCloseTo(1, 12);
    expect(nearly.angleDeg).toBeGreaterThan(179.9);
  });

  it("the readout, in both languages, and state from outside", async () => {
    expect(describeBetween({ to: [0, 0, 1] }, "en")).toBe(
      "From a = (1, 0, 0) to b = (0, 0, 1): a turn by 90° about (0, -1, 0), q = [0.707, 0i - 0.707j + 0k].",
    );
    expect(describeBetween({ to: [0, 0, 1] }, "pl")).toContain("obrót o 90° wokół osi (0, -1, 0)");
    const base = betweenScene.defaultState();
    expect(mergeBetweenState(base, { to: [0, 0, 0] as Vec3 }).to).toEqual(base.to);
    const { patch, errors } = await readSceneParams("between", new URLSearchParams("to=0,0,0"), "en");
    expect(patch).toEqual({});
    expect(errors[0]).toContain("zero vector");
    expect((await readSceneParams("between", new URLSearchParams("to=1,2,3"), "en")).patch).toEqual({
      to: [1, 2, 3],
    });
  });
});

const mounted: { dispose(): void }[] = [];
afterEach(() => {
  for (const m of mounted.splice(0)) m.dispose();
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

describe("the figure in a page", { timeout: 20_000 }, () => {
  it("typing b turns the nose; the button points b straight back and the figure says which axis it chose", () => {
    const container = document.createElement("div");
    document.body.append(container);
    const onStateChange = vi.fn();
    const instance = betweenScene.create(container, betweenScene.defaultState(), {
      lang: "en",
      onStateChange,
    });
    mounted.push(instance);
    const inputs = [...container.querySelectorAll<HTMLInputElement>(".vector-field input")];
    inputs[1].value = "0";
    inputs[1].dispatchEvent(new Event("input"));
    expect(instance.getState().to).toEqual([0, 0, -1]);
    expect(onStateChange).toHaveBeenCalledWith({ to: [0, 0, -1] });
    expect(formulaText(container)).toContain("=90∘");
    const button = [...container.querySelectorAll("button")].find((b) =>
      b.textContent?.includes("straight back"),
    );
    button?.click();
    expect(instance.getState().to).toEqual([-1, 0, 0]);
    expect(container.querySelector('.fig-note[data-case="opposite"]')?.textContent).toContain("a × e");
    // a × b is 0 here: the axis box says so rather than dividing it by its length.
    expect(formulaText(container)).toContain("=0:");
    expect(button?.hidden).toBe(true);
    expect(container.querySelector('[role="status"]')?.textContent).toBe(
      describeBetween({ to: [-1, 0, 0] }, "en"),
    );
    // Straight on, too: no turn, and no 0/0 in the axis box.
    instance.setState({ to: [2, 0, 0] });
    expect(formulaText(container)).toContain("=0:");
    instance.setState({ to: [0, 0, 1] });
    expect(formulaText(container)).not.toContain("=0:");
  });

  it("b = (0, 0, 0) is refused as a direction (b is no axis), and b keeps its last value", () => {
    const container = document.createElement("div");
    document.body.append(container);
    const instance = betweenScene.create(container, betweenScene.defaultState(), { lang: "pl" });
    mounted.push(instance);
    const inputs = [...container.querySelectorAll<HTMLInputElement>(".vector-field input")];
    for (const input of inputs) {
      input.value = "0";
      input.dispatchEvent(new Event("input"));
    }
    // Zeroing x and y left b = (0, 0, −1), the last valid value; zeroing z is refused.
    const before = { to: [0, 0, -1] };
    expect(container.querySelector(".vector-field [role='alert']")?.textContent).toBe(
      "Kierunek nie może być wektorem zerowym: podaj choć jedną składową równą co najmniej 0,001 co do wartości bezwzględnej.",
    );
    expect(instance.getState()).toEqual(before);
  });
});
