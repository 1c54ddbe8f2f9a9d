/**
 * The convert figure's live formulas (see ../live-tex.ts): q from axis and angle, the four
 * squares read off the diagonal of R (the largest framed by the figure), and the
 * quaternion recovered from that square (one variant for each of Shepperd's four cases).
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

const NAMES = ["s", "x", "y", "z"] as const;

/** For each case, how the other three components follow from the largest one, c. */
const OTHERS: readonly (readonly string[])[] = [
  ["", "r_{32} - r_{23}", "r_{13} - r_{31}", "r_{21} - r_{12}"],
  ["r_{32} - r_{23}", "", "r_{12} + r_{21}", "r_{13} + r_{31}"],
  ["r_{13} - r_{31}", "r_{12} + r_{21}", "", "r_{23} + r_{32}"],
  ["r_{21} - r_{12}", "r_{13} + r_{31}", "r_{23} + r_{32}", ""],
];

function recover(largest: number): LiveTemplate {
  const c = NAMES[largest];
  const rows = NAMES.map((name, n) =>
    n === largest
      ? `${name} &= \\tfrac12\\sqrt{4${c}^2} = ${slot(`c.${n}`)}`
      : `${name} &= \\frac{${OTHERS[largest][n]}}{4${c}} = ${slot(`c.${n}`)}`,
  );
  return {
    tex: `\\begin{aligned}${rows.join("\\\\")}\\\\q &= ${quaternionSlots("q")}\\end{aligned}`,
    display: true,
  };
}

export default {
  q: {
    tex: `\\begin{aligned}q &= [\\cos ${slot("half")}^\\circ,\\ \\sin ${slot("half")}^\\circ\\,${vectorSlots("v")}]\\\\&= ${quaternionSlots("q")}\\end{aligned}`,
    display: true,
  },
  squares,
  recover0: recover(0),
  recover1: recover(1),
  recover2: recover(2),
  recover3: recover(3),
} satisfies Record<string, LiveTemplate>;
