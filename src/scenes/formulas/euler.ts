/**
 * The gimbal figure's live formula (see ../live-tex.ts): q as the product of the three turns'
 * quaternions in the order's letters, [cos ½α, sin ½α u₁][cos ½β, sin ½β u₂][cos ½γ, sin ½γ u₃].
 * One template for all six orders: the units u₁, u₂, u₃ (i, j or k for X, Y, Z) are slots too,
 * italic like the letters they replace, so the formula is not shipped six times.
 */
import { type LiveTemplate, quaternionSlots, slot } from "../live-tex";

/** A slot holding one of the units i, j, k: typeset as the math letter it starts as. */
const unitSlot = (name: string): string => `\\htmlData{slot=${name}}{i}`;

const turns = [0, 1, 2]
  .map((n) => `[\\cos(${slot(`h.${n}`)}^\\circ),\\ \\sin(${slot(`h.${n}`)}^\\circ)\\,${unitSlot(`u.${n}`)}]`)
  .join("\\,");

export default {
  product: {
    tex: `\\begin{aligned}q &= ${turns}\\\\&= ${quaternionSlots("q")}\\end{aligned}`,
    display: true,
  },
} satisfies Record<string, LiveTemplate>;
