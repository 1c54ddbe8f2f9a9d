/**
 * The convert figure's live formulas (see ../live-tex.ts): q from axis and angle, the four
 * squares read off the diagonal of R with the largest boxed (one variant for each), and the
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

function squares(largest: number): LiveTemplate {
  const rows = SQUARE_ROWS.map(([square, sum], n) => {
    const value = slot(`sq.${n}`);
    return `${square} &= ${sum} = ${n === largest ? `\\boxed{${value}}` : value}`;
  });
  return { tex: `\\begin{aligned}${rows.join("\\\\")}\\end{aligned}`, display: true };
}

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
  squares0: squares(0),
  squares1: squares(1),
  squares2: squares(2),
  squares3: squares(3),
  recover0: recover(0),
  recover1: recover(1),
  recover2: recover(2),
  recover3: recover(3),
} satisfies Record<string, LiveTemplate>;
