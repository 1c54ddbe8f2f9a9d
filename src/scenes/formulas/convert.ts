/**
 * The convert figure's live formulas (see ../live-tex.ts): q from axis and angle, the four
 * squares read off the diagonal of R (the largest framed by the figure), and the
 * quaternion recovered from that square (one template for Shepperd's four cases).
 * Entries of R are numbered from 1, r₁₁ to r₃₃.
 */
import { type LiveTemplate, quaternionSlots, slot, vectorSlots } from "../live-tex";

const SQUARE_ROWS = [
  ["4s^2", "1 + r_{11} + r_{22} + r_{33}"],
  ["4x^2", "1 + r_{11} - r_{22} - r_{33}"],
  ["4y^2", "1 - r_{11} + r_{22} - r_{33}"],
  ["4z^2", "1 - r_{11} - r_{22} + r_{33}"],
] as const;

/**
 * One template for all four cases: each value is marked `data-pick=n`, and the figure frames
 * the largest with CSS (convert.css) instead of a \\boxed variant per case, which would ship
 * the same formula four times.
 */
const squares: LiveTemplate = {
  tex: `\\begin{aligned}${SQUARE_ROWS.map(([square, sum], n) => `${square} &= ${sum} = \\htmlData{pick=${n}}{${slot(`sq.${n}`)}}`).join("\\\\")}\\end{aligned}`,
  display: true,
};

/** A slot holding an operator sign, spaced as a binary operator. */
const signSlot = (name: string): string => `\\htmlData{slot=${name}}{+}`;
/** A slot holding a component's name (s, x, y, z), typeset as the math letter it starts as. */
const letterSlot = (name: string): string => `\\htmlData{slot=${name}}{s}`;
/** r with a two-digit subscript, both digits slots. */
const entry = (name: string): string => `r_{${slot(`${name}.r`)}${slot(`${name}.c`)}}`;

/**
 * How the quaternion comes back from the largest square, for whichever it is: one template
 * with the component names, the entries' subscripts and the signs as slots. Row 0 is the
 * component of the largest square, c = ½√(4c²); rows 1–3 are the other three, each a sum or
 * difference of two entries off the diagonal over 4c. Filled by `recoverValues`.
 */
const recover: LiveTemplate = {
  tex: [
    "\\begin{aligned}",
    `${letterSlot("row.0")} &= \\tfrac12\\sqrt{4${letterSlot("big.0")}^2} = ${slot("val.0")}\\\\`,
    ...[1, 2, 3].map(
      (k) =>
        `${letterSlot(`row.${k}`)} &= \\frac{${entry(`p.${k}`)} ${signSlot(`op.${k}`)} ${entry(`m.${k}`)}}{4${letterSlot(`big.${k}`)}} = ${slot(`val.${k}`)}\\\\`,
    ),
    `q &= ${quaternionSlots("q")}`,
    "\\end{aligned}",
  ].join(""),
  display: true,
};

export default {
  q: {
    tex: `\\begin{aligned}q &= [\\cos ${slot("half")}^\\circ,\\ \\sin ${slot("half")}^\\circ\\,${vectorSlots("v")}]\\\\&= ${quaternionSlots("q")}\\end{aligned}`,
    display: true,
  },
  squares,
  recover,
} satisfies Record<string, LiveTemplate>;
