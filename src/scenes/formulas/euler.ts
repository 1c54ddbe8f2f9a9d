/**
 * The gimbal figure's live formula (see ../live-tex.ts): q as the product of the three turns'
 * quaternions in the order's letters, [cos ½α, sin ½α u₁][cos ½β, sin ½β u₂][cos ½γ, sin ½γ u₃],
 * one variant per order (the units i, j, k stand for the axes X, Y, Z).
 */
import { EULER_ORDERS, type EulerOrder } from "../../math/euler";
import { type LiveTemplate, quaternionSlots, slot } from "../live-tex";

const UNIT = { X: "i", Y: "j", Z: "k" } as const;

function product(order: EulerOrder): LiveTemplate {
  const turns = [...order].map(
    (axis, n) =>
      `[\\cos ${slot(`h.${n}`)}^\\circ,\\ \\sin ${slot(`h.${n}`)}^\\circ\\,${UNIT[axis as keyof typeof UNIT]}]`,
  );
  return {
    tex: `\\begin{aligned}q &= ${turns.join("\\,")}\\\\&= ${quaternionSlots("q")}\\end{aligned}`,
    display: true,
  };
}

export default Object.fromEntries(EULER_ORDERS.map((order) => [order, product(order)])) as Record<
  EulerOrder,
  LiveTemplate
>;
