/**
 * The slerp figure's live formulas (see ../live-tex.ts). Variants: the end quaternion is q_b
 * or −q_b (`…Negated`), and the formula for q(t) heads for q_b or for −q_b, whichever is
 * nearer. The dot product's "< 0" or "≥ 0" is a relation slot.
 */
import { type LiveTemplate, quaternionSlots, relationSlot, slot } from "../live-tex";

const group = (name: string): string => `{${quaternionSlots(name)}}`;
const degrees = (name: string): string => `${slot(name)}^\\circ`;
const dot = (b: string): string => `q_a \\cdot ${b} = ${slot("dot")} ${relationSlot("dot.relation")} 0`;
const formula = (near: string): string =>
  `q(t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\,q_a + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\,${near}`;

const power = (near: string): string => `q_a\\,(q_a^{-1}${near})^{${slot("t")}} = ${group("power")}`;

export default {
  qa: { tex: `q_a = ${group("qa")}` },
  end: { tex: `q_b = ${group("end")}` },
  endNegated: { tex: `-q_b = ${group("end")}` },
  dot: { tex: dot("q_b") },
  dotNegated: { tex: dot("(-q_b)") },
  formula: { tex: formula("q_b") },
  formulaNegated: { tex: formula("(-q_b)") },
  omega: { tex: `\\Omega = \\arccos|q_a \\cdot q_b| = ${degrees("omega")}` },
  q: { tex: `q(${slot("t")}) = ${group("q")}` },
  // The same point by powers: t of the rotation q_a⁻¹ q_b that takes q_a to (the nearer) q_b.
  power: { tex: power("q_b") },
  powerNegated: { tex: power("(-q_b)") },
  angles: {
    tex: `{\\theta_{q(${slot("t")})} = ${degrees("theta")}},\\quad {2\\Omega = ${degrees("short")}}`,
  },
  long: { tex: `q_{\\text{long}}(${slot("t")}) = ${group("long")}` },
  longAngle: { tex: `360^\\circ - 2\\Omega = ${degrees("long")}` },
} satisfies Record<string, LiveTemplate>;
