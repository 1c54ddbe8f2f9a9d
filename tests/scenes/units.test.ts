// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { type UnitsState, unitsScene } from "../../src/scenes/units";
import { mount, readout, shownMath, visibleText } from "./calculator-helpers";

type Unit = UnitsState["a"];
const UNITS: Unit[] = ["1", "i", "j", "k"];

/**
 * The table as the lecture states it (rows 2–3): i² = j² = k² = −1, ij = k, jk = i, ki = j,
 * ji = −k, kj = −i, ik = −j, and 1 changes nothing. Row = left factor, column = right factor.
 */
const LECTURE_TABLE: Record<Unit, Record<Unit, string>> = {
  "1": { "1": "1", i: "i", j: "j", k: "k" },
  i: { "1": "i", i: "−1", j: "k", k: "−j" },
  j: { "1": "j", i: "−k", j: "−1", k: "i" },
  k: { "1": "k", i: "j", j: "−i", k: "−1" },
};

let errors: ReturnType<typeof vi.spyOn>;
beforeEach(() => {
  errors = vi.spyOn(console, "error").mockImplementation(() => {});
});
afterEach(() => {
  expect(errors).not.toHaveBeenCalled();
  errors.mockRestore();
  document.body.replaceChildren();
});

function cell(container: HTMLElement, a: Unit, b: Unit): HTMLButtonElement {
  const rows = Array.from(container.querySelectorAll("tbody tr"));
  const button = rows[UNITS.indexOf(a)]?.querySelectorAll("button")[UNITS.indexOf(b)];
  if (!(button instanceof HTMLButtonElement)) throw new Error(`no cell ${a}${b}`);
  return button;
}

function radio(container: HTMLElement, group: 0 | 1, unit: Unit): HTMLInputElement {
  const fieldset = container.querySelectorAll("fieldset")[group];
  const input = fieldset?.querySelector<HTMLInputElement>(`input[value="${unit}"]`);
  if (!input) throw new Error(`no radio ${unit}`);
  return input;
}

// KaTeX builds many nodes per redraw, which happy-dom does slowly (browsers do not).
describe("units scene", { timeout: 30_000 }, () => {
  it("keeps its id and needs no WebGL", () => {
    expect(unitsScene.id).toBe("units");
    expect(unitsScene.usesWebGL).toBe(false);
    expect(unitsScene.defaultState()).toEqual({ a: "i", b: "j" });
  });

  it("shows Hamilton's table with row = left factor and column = right factor", () => {
    const { container } = mount(unitsScene, "en");
    const table = container.querySelector("table");
    expect(table?.querySelector("caption")?.textContent).toMatch(
      /row is the left factor.*column the right factor/,
    );
    expect(container.querySelectorAll('th[scope="col"]')).toHaveLength(4);
    expect(container.querySelectorAll('th[scope="row"]')).toHaveLength(4);
    for (const a of UNITS) {
      for (const b of UNITS) {
        const button = cell(container, a, b);
        expect(button.textContent).toBe(LECTURE_TABLE[a][b]);
        expect(button.getAttribute("aria-label")).toBe(`${a} times ${b} equals ${LECTURE_TABLE[a][b]}`);
      }
    }
  });

  it("highlights the chosen pair ij = k and explains the plus sign by the cycle", () => {
    const { container, scene } = mount(unitsScene, "en");
    const pressed = container.querySelectorAll('button[aria-pressed="true"]');
    expect(pressed).toHaveLength(1);
    expect(pressed[0]).toBe(cell(container, "i", "j"));
    expect(cell(container, "i", "j").tabIndex).toBe(0);
    expect(cell(container, "j", "i").tabIndex).toBe(-1);
    expect(container.querySelector('th[scope="row"].is-selected')?.textContent).toBe("i");
    expect(container.querySelector('th[scope="col"].is-selected')?.textContent).toBe("j");
    expect(radio(container, 0, "i").checked).toBe(true);
    expect(radio(container, 1, "j").checked).toBe(true);
    const math = shownMath(container);
    expect(math).toContain("ij=k");
    expect(math).toContain("ji=-k");
    // In the [s, v] form: [0, i][0, j] = [0, k].
    expect(math).toContain("[0,i+0j+0k][0,0i+j+0k]=[0,0i+0j+k]");
    const text = readout(container);
    expect(text).toContain("i times j equals k.");
    expect(text).toContain("along the cycle i → j → k → i");
    expect(text).toContain("j times i equals −k.");
    expect(scene.describe()).toBe(text);
  });

  it("works out i² = j² = k² = ijk = −1 step by step", () => {
    const { container } = mount(unitsScene, "en");
    const math = shownMath(container);
    expect(math).toContain("i2=ii=-1");
    expect(math).toContain("j2=jj=-1");
    expect(math).toContain("k2=kk=-1");
    expect(math).toContain("ijk=(ij)k=kk=-1");
  });

  it("a click on a cell picks that pair: ji = −k goes against the cycle", () => {
    const { container, scene, changes } = mount(unitsScene, "en");
    cell(container, "j", "i").click();
    expect(scene.getState()).toEqual({ a: "j", b: "i" });
    expect(changes).toEqual([{ a: "j", b: "i" }]);
    expect(cell(container, "j", "i").getAttribute("aria-pressed")).toBe("true");
    expect(cell(container, "i", "j").getAttribute("aria-pressed")).toBe("false");
    expect(shownMath(container)).toContain("ji=-k");
    expect(readout(container)).toContain("against the cycle");
    expect(readout(container)).toContain("minus sign: −k");
    expect(container.querySelector(".cycle-diagram")?.classList.contains("is-against")).toBe(true);
    expect(container.querySelector(".cycle-sign")?.textContent).toBe("−k");
  });

  it("the radio groups choose the factors", () => {
    const { container, scene } = mount(unitsScene, "en");
    const k = radio(container, 1, "k");
    k.checked = true;
    k.dispatchEvent(new Event("change", { bubbles: true }));
    expect(scene.getState()).toEqual({ a: "i", b: "k" });
    expect(shownMath(container)).toContain("ik=-j");
    const one = radio(container, 0, "1");
    one.checked = true;
    one.dispatchEvent(new Event("change", { bubbles: true }));
    expect(scene.getState()).toEqual({ a: "1", b: "k" });
    expect(readout(container)).toContain("1 times k equals k. Multiplying by 1 changes nothing.");
  });

  it("arrow keys move through the table", () => {
    const { container, scene } = mount(unitsScene, "en");
    cell(container, "i", "j").dispatchEvent(
      new KeyboardEvent("keydown", { key: "ArrowDown", bubbles: true }),
    );
    expect(scene.getState()).toEqual({ a: "j", b: "j" });
    expect(document.activeElement).toBe(cell(container, "j", "j"));
    expect(readout(container)).toContain("j times j equals −1");
    cell(container, "j", "j").dispatchEvent(
      new KeyboardEvent("keydown", { key: "ArrowRight", bubbles: true }),
    );
    expect(scene.getState()).toEqual({ a: "j", b: "k" });
    // At the edge nothing moves.
    cell(container, "j", "k").dispatchEvent(
      new KeyboardEvent("keydown", { key: "ArrowRight", bubbles: true }),
    );
    expect(scene.getState()).toEqual({ a: "j", b: "k" });
  });

  it("setState takes real units and refuses others with a message, keeping the last state", () => {
    const { container, scene, changes } = mount(unitsScene, "en");
    scene.setState({ a: "k", b: "1" });
    expect(scene.getState()).toEqual({ a: "k", b: "1" });
    expect(shownMath(container)).toContain("k·1=k");
    expect(changes).toEqual([]); // not the reader's change
    const alert = container.querySelector<HTMLElement>('[role="alert"]');
    expect(alert?.hidden).toBe(true);

    for (const bad of ["x", "<script>alert(1)</script>", "", "-i"]) {
      scene.setState({ a: bad as Unit });
      expect(scene.getState()).toEqual({ a: "k", b: "1" });
      expect(alert?.hidden).toBe(false);
      expect(alert?.textContent).toContain(`“${bad}” is not a unit`);
    }
    expect(container.querySelector("script")).toBeNull();
    scene.setState({ a: "i" });
    expect(alert?.hidden).toBe(true);
  });

  it("an invalid initial state falls back to i·j with a message", () => {
    const { container, scene } = mount(unitsScene, "pl", { a: "q" as Unit });
    expect(scene.getState()).toEqual({ a: "i", b: "j" });
    expect(container.querySelector('[role="alert"]')?.textContent).toContain("„q” nie jest jednostką");
  });

  it("speaks both languages", () => {
    const pl = mount(unitsScene, "pl");
    const en = mount(unitsScene, "en");
    expect(readout(pl.container)).toContain("zgodnie z cyklem i → j → k → i");
    expect(readout(pl.container)).toContain("mnożenie nie jest przemienne: j razy i równa się −k.");
    expect(readout(pl.container)).toMatch(/^i razy j równa się k\. /);
    expect(readout(en.container)).toContain("multiplication is not commutative");
    expect(pl.container.querySelector("caption")?.textContent).toContain("wiersz to lewy czynnik");
    expect(visibleText(pl.container.querySelector("legend") as Element)).toBe("Lewyczynnika(wiersz)");
    expect(pl.container.firstElementChild?.getAttribute("lang")).toBe("pl");
    expect(pl.scene.describe()).not.toBe(en.scene.describe());
  });

  it("dispose empties the container and later calls change nothing", () => {
    const { container, scene } = mount(unitsScene, "en");
    scene.dispose();
    expect(container.childNodes).toHaveLength(0);
    scene.setState({ a: "k" });
    scene.render();
    expect(container.childNodes).toHaveLength(0);
  });
});
