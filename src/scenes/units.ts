/**
 * Hamilton's rules (lecture rows 2–3): the multiplication table of 1, i, j, k. The reader picks
 * a left and a right factor; the product, its sign and the reason for the sign (the cycle
 * i → j → k → i: along it +, against it −) are shown, and i² = j² = k² = ijk = −1 is worked
 * out step by step. Every entry comes from Quaternion.mul, not from a table typed in here.
 */
import { degToRad } from "../input/domain";
import "../ui/controls.css";
import "./calculators.css";
import type { Lang } from "../i18n/lang";
import { Quaternion } from "../math/quaternion";
import { formulaSlot, mathBox, readoutElement, setTex } from "../ui/calculator";
import { el, uniqueId } from "../ui/dom";
import { renderTex } from "../ui/tex";
import { texQ } from "./calculator";
import type { SceneDefinition, SceneInstance } from "./scene";
import { TEXT } from "./text/units";

export type Unit = "1" | "i" | "j" | "k";
export interface UnitsState {
  /** The left factor: the row of the table. */
  a: Unit;
  /** The right factor: the column of the table. */
  b: Unit;
}

const UNITS: readonly Unit[] = ["1", "i", "j", "k"];
const AS_QUATERNION: Record<Unit, Quaternion> = {
  "1": Quaternion.ONE,
  i: Quaternion.I,
  j: Quaternion.J,
  k: Quaternion.K,
};
type Imaginary = "i" | "j" | "k";
/** One step along Hamilton's cycle i → j → k → i. */
const NEXT: Record<Imaginary, Imaginary> = { i: "j", j: "k", k: "i" };

function isUnit(value: unknown): value is Unit {
  return typeof value === "string" && (UNITS as readonly string[]).includes(value);
}

interface SignedUnit {
  minus: boolean;
  unit: Unit;
}

/** Reads ±1, ±i, ±j or ±k off a quaternion: the only values a product of two units can take. */
function asSignedUnit(q: Quaternion): SignedUnit {
  const components = q.toArray();
  const index = components.findIndex((c) => c !== 0);
  return { minus: components[index] < 0, unit: UNITS[index] };
}

function productOf(a: Unit, b: Unit): SignedUnit {
  return asSignedUnit(AS_QUATERNION[a].mul(AS_QUATERNION[b]));
}

/** For the screen and readouts, with a true minus sign: `−k`. */
function shown(u: SignedUnit): string {
  return `${u.minus ? "−" : ""}${u.unit}`;
}

function tex(u: SignedUnit): string {
  return `${u.minus ? "-" : ""}${u.unit}`;
}

/** Why the product has its sign. */
export type Reason = "one" | "square" | "along" | "against";

function reasonFor(a: Unit, b: Unit): Reason {
  if (a === "1" || b === "1") return "one";
  if (a === b) return "square";
  return NEXT[a as Imaginary] === b ? "along" : "against";
}

/** Two units multiplied as the lecture writes them, side by side (`ij`), but `k \\cdot 1`, not `k1`. */
function factorsTex(a: Unit, b: Unit): string {
  return a === "1" || b === "1" ? `${a} \\cdot ${b}` : `${a}${b}`;
}

/** The readout sentence, shared by the status line and describe(). */
function describeUnits(state: UnitsState, lang: Lang): string {
  const t = TEXT[lang];
  const product = shown(productOf(state.a, state.b));
  const reverse = shown(productOf(state.b, state.a));
  // In words, as the table's cells are named: read aloud, "ij" could be taken for a word.
  return t.readout(
    t.cell(state.a, state.b, product),
    t.reason[reasonFor(state.a, state.b)](state.a, state.b, product),
    `${t.swapped(product === reverse)} ${t.cell(state.b, state.a, reverse)}.`,
  );
}

// ---- the cycle diagram -------------------------------------------------------------------

const SVG_NS = "http://www.w3.org/2000/svg";

function svg(tag: string, attributes: Record<string, string>, ...children: (Node | string)[]): SVGElement {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  element.append(...children);
  return element;
}

const CENTRE = { x: 120, y: 112 };
const CYCLE_RADIUS = 64;
const STEP_RADIUS = 40;
const NODE_RADIUS = 17;
/** Screen angles (y points down, so growing angles run clockwise): i at the top. */
const ANGLE: Record<Imaginary, number> = { i: -90, j: 30, k: 150 };

function pointAt(degrees: number, radius: number): string {
  const r = degToRad(degrees);
  return `${(CENTRE.x + radius * Math.cos(r)).toFixed(1)} ${(CENTRE.y + radius * Math.sin(r)).toFixed(1)}`;
}

/** An arc around the centre from one angle to another, clockwise when `clockwise`. */
function arc(from: number, to: number, radius: number, clockwise: boolean): string {
  return `M ${pointAt(from, radius)} A ${radius} ${radius} 0 0 ${clockwise ? 1 : 0} ${pointAt(to, radius)}`;
}

interface CycleDiagram {
  element: SVGElement;
  show(a: Unit, b: Unit): void;
}

function cycleDiagram(label: string): CycleDiagram {
  const arrowId = uniqueId("cycle-arrow");
  const stepArrowId = uniqueId("step-arrow");
  const marker = (id: string, className: string): SVGElement =>
    svg(
      "marker",
      {
        id,
        viewBox: "0 0 10 10",
        refX: "8",
        refY: "5",
        markerWidth: "11",
        markerHeight: "11",
        markerUnits: "userSpaceOnUse",
        orient: "auto-start-reverse",
      },
      svg("path", { d: "M 0 0 L 10 5 L 0 10 z", class: className }),
    );
  const gap = 19; // degrees left free around each node, so the arrowheads stay visible
  const cycleArcs = (["i", "j", "k"] as const).map((u) =>
    svg("path", {
      d: arc(ANGLE[u] + gap, ANGLE[u] + 120 - gap, CYCLE_RADIUS, true),
      class: "cycle-arc",
      "marker-end": `url(#${arrowId})`,
    }),
  );
  const step = svg("path", { class: "cycle-step", "marker-end": `url(#${stepArrowId})` });
  const nodes = new Map<Imaginary, SVGElement>();
  const signLabel = svg("text", {
    class: "cycle-sign",
    "text-anchor": "middle",
    "dominant-baseline": "central",
  });
  for (const u of ["i", "j", "k"] as const) {
    const [x, y] = pointAt(ANGLE[u], CYCLE_RADIUS).split(" ");
    nodes.set(
      u,
      svg(
        "g",
        { class: "cycle-node" },
        svg("circle", { cx: x, cy: y, r: String(NODE_RADIUS) }),
        svg("text", { x, y, "text-anchor": "middle", "dominant-baseline": "central" }, u),
      ),
    );
  }
  const element = svg(
    "svg",
    { viewBox: "0 0 240 224", role: "img", "aria-label": label, class: "cycle-diagram" },
    svg("defs", {}, marker(arrowId, "cycle-arrowhead"), marker(stepArrowId, "cycle-step-arrowhead")),
    ...cycleArcs,
    step,
    ...nodes.values(),
    signLabel,
  );
  return {
    element,
    show(a, b) {
      const reason = reasonFor(a, b);
      const third = reason === "along" || reason === "against" ? productOf(a, b) : undefined;
      for (const [u, node] of nodes) {
        node.classList.toggle("is-factor", u === a || u === b);
        node.classList.toggle("is-result", third?.unit === u);
      }
      element.classList.toggle("is-along", reason === "along");
      element.classList.toggle("is-against", reason === "against");
      if (third === undefined) {
        step.setAttribute("d", "");
        step.setAttribute("visibility", "hidden");
        signLabel.textContent = "";
        return;
      }
      const from = ANGLE[a as Imaginary];
      // The step a → b is 120° one way round: clockwise (along the arrows) or anticlockwise.
      const to = reason === "along" ? from + 120 : from - 120;
      const inset = 24;
      step.setAttribute(
        "d",
        arc(
          reason === "along" ? from + inset : from - inset,
          reason === "along" ? to - inset : to + inset,
          STEP_RADIUS,
          reason === "along",
        ),
      );
      step.setAttribute("visibility", "visible");
      const [x, y] = pointAt(ANGLE[third.unit as Imaginary], CYCLE_RADIUS + 34).split(" ");
      signLabel.setAttribute("x", x);
      signLabel.setAttribute("y", y);
      signLabel.textContent = `${third.minus ? "−" : "+"}${third.unit}`;
    },
  };
}

// ---- the scene --------------------------------------------------------------------------

export const unitsScene: SceneDefinition<UnitsState> = {
  id: "units",
  usesWebGL: false,
  defaultState: () => ({ a: "i", b: "j" }),
  create(container, initial, context): SceneInstance<UnitsState> {
    const lang = context.lang;
    const t = TEXT[lang];
    let state: UnitsState = { a: "i", b: "j" };
    let disposed = false;
    let dirty = true;

    // Two radio groups: the keyboard's arrow keys move within each group, as usual.
    const radios: Record<"a" | "b", Map<Unit, HTMLInputElement>> = { a: new Map(), b: new Map() };
    const radioGroup = (which: "a" | "b", legend: string): HTMLElement => {
      const name = uniqueId(`unit-${which}`);
      const options = UNITS.map((u) => {
        const input = el("input", { type: "radio", name, value: u, id: `${name}-${u === "1" ? "one" : u}` });
        input.addEventListener("change", () => {
          if (input.checked) choose({ [which]: u }, true);
        });
        radios[which].set(u, input);
        return el("label", { class: "unit-option", for: input.id }, input, el("span", {}, u));
      });
      return el("fieldset", { class: "field unit-choice" }, el("legend", {}, legend), ...options);
    };
    const stateError = el("p", { class: "field-error", role: "alert" });
    stateError.hidden = true;

    // The table: row = left factor, column = right factor; each cell is a button that picks the pair.
    const cells = new Map<string, HTMLButtonElement>();
    const rowHeads = new Map<Unit, HTMLElement>();
    const columnHeads = new Map<Unit, HTMLElement>();
    const headRow = el("tr", {}, el("td", { class: "units-corner" }, t.corner));
    for (const b of UNITS) {
      const th = el("th", { scope: "col" }, b);
      columnHeads.set(b, th);
      headRow.append(th);
    }
    const body = el("tbody");
    for (const a of UNITS) {
      const th = el("th", { scope: "row" }, a);
      rowHeads.set(a, th);
      const row = el("tr", {}, th);
      for (const b of UNITS) {
        const product = productOf(a, b);
        const button = el(
          "button",
          {
            type: "button",
            class: product.minus ? "units-cell is-negative" : "units-cell",
            "aria-label": t.cell(a, b, shown(product)),
            "aria-pressed": "false",
            tabindex: "-1",
          },
          shown(product),
        );
        button.addEventListener("click", () => choose({ a, b }, true));
        button.addEventListener("keydown", (event) => moveWithArrows(event, a, b));
        cells.set(`${a}${b}`, button);
        row.append(el("td", {}, button));
      }
      body.append(row);
    }
    const table = el(
      "table",
      { class: "units-table" },
      el("caption", {}, t.tableCaption),
      el("thead", {}, headRow),
      body,
    );

    // Arrow keys walk the table like a grid; only the chosen cell is in the tab order.
    function moveWithArrows(event: KeyboardEvent, a: Unit, b: Unit): void {
      const steps: Record<string, [number, number]> = {
        ArrowUp: [-1, 0],
        ArrowDown: [1, 0],
        ArrowLeft: [0, -1],
        ArrowRight: [0, 1],
      };
      const step = steps[event.key];
      if (step === undefined) return;
      event.preventDefault();
      const row = UNITS.indexOf(a) + step[0];
      const column = UNITS.indexOf(b) + step[1];
      if (row < 0 || row > 3 || column < 0 || column > 3) return;
      choose({ a: UNITS[row], b: UNITS[column] }, true);
      cells.get(`${UNITS[row]}${UNITS[column]}`)?.focus();
    }

    const productFormula = formulaSlot("formula formula-large");
    const reasonText = el("p", { class: "units-reason" });
    const swappedText = el("p", {});
    const swappedFormula = formulaSlot();
    const quaternionText = el("p", {}, t.asQuaternions);
    const quaternionFormula = formulaSlot();
    const diagram = cycleDiagram(t.cycleLabel);
    const cycleCaption = el("figcaption", {}, t.cycleRule);

    // i² = j² = k² = ijk = −1, each from the module: ijk as (ij)k, with ij read off first.
    const square = (u: Unit): string => tex(productOf(u, u));
    const ij = productOf("i", "j");
    const ijk = asSignedUnit(AS_QUATERNION.i.mul(AS_QUATERNION.j).mul(AS_QUATERNION.k));
    const rulesFormula = formulaSlot();
    renderTex(
      rulesFormula,
      `\\begin{aligned} i^2 &= ii = ${square("i")} \\\\ j^2 &= jj = ${square("j")} \\\\ ` +
        `k^2 &= kk = ${square("k")} \\\\ ijk &= (ij)\\,k = ${tex(ij)}k = ${tex(ijk)} \\end{aligned}`,
      true,
    );

    const readout = readoutElement();
    const root = el(
      "div",
      { class: "calc units-scene", lang },
      el("div", { class: "calc-controls" }, radioGroup("a", t.left), radioGroup("b", t.right), stateError),
      el(
        "div",
        { class: "units-layout" },
        el("div", { class: "units-table-wrap" }, table, el("p", { class: "calc-hint" }, t.tableHint)),
        el(
          "div",
          { class: "units-result" },
          mathBox(
            t.formulasLabel,
            productFormula,
            reasonText,
            swappedText,
            swappedFormula,
            quaternionText,
            quaternionFormula,
          ),
        ),
        el("figure", { class: "units-cycle" }, diagram.element, cycleCaption),
      ),
      el(
        "div",
        { class: "calc-section" },
        el("p", { class: "calc-heading" }, t.rulesHeading),
        mathBox(t.rulesLabel, rulesFormula),
      ),
      readout,
    );
    container.replaceChildren(root);

    function draw(): void {
      const { a, b } = state;
      for (const which of ["a", "b"] as const) {
        for (const [u, input] of radios[which]) input.checked = u === state[which];
      }
      for (const [key, button] of cells) {
        const selected = key === `${a}${b}`;
        button.setAttribute("aria-pressed", String(selected));
        button.tabIndex = selected ? 0 : -1;
        button.parentElement?.classList.toggle("is-selected", selected);
      }
      for (const [u, th] of rowHeads) th.classList.toggle("is-selected", u === a);
      for (const [u, th] of columnHeads) th.classList.toggle("is-selected", u === b);

      const product = productOf(a, b);
      const reverse = productOf(b, a);
      setTex(productFormula, `${factorsTex(a, b)} = ${tex(product)}`, true);
      reasonText.textContent = t.reason[reasonFor(a, b)](a, b, shown(product));
      swappedText.textContent = t.swapped(shown(product) === shown(reverse));
      setTex(swappedFormula, `${factorsTex(b, a)} = ${tex(reverse)}`, true);
      setTex(
        quaternionFormula,
        `${texQ(AS_QUATERNION[a])}\\,${texQ(AS_QUATERNION[b])} = ${texQ(AS_QUATERNION[a].mul(AS_QUATERNION[b]))}`,
        true,
      );
      diagram.show(a, b);
      readout.textContent = describeUnits(state, lang);
      dirty = false;
    }

    /** Accepts only real units; anything else (a URL's ?a=x) gets a message and changes nothing. */
    function choose(patch: Partial<Record<"a" | "b", unknown>>, byReader: boolean): void {
      if (disposed) return;
      const next = { ...state };
      const problems: string[] = [];
      for (const which of ["a", "b"] as const) {
        if (!(which in patch)) continue;
        const value = patch[which];
        if (isUnit(value)) next[which] = value;
        else problems.push(t.badUnit(which, String(value), state[which]));
      }
      stateError.textContent = problems.join(" ");
      stateError.hidden = problems.length === 0;
      if (next.a !== state.a || next.b !== state.b) {
        state = next;
        dirty = true;
        if (byReader) context.onStateChange?.({ ...state });
      }
      if (dirty) draw();
    }

    choose(initial, false);

    return {
      setState: (patch) => choose(patch, false),
      getState: () => ({ ...state }),
      describe: () => describeUnits(state, lang),
      render() {
        if (dirty && !disposed) draw();
      },
      dispose() {
        disposed = true;
        container.replaceChildren();
      },
    };
  },
};
