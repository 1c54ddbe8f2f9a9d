/**
 * The composition figure's live formulas (see ../live-tex.ts): p turned by q1 and then by q2,
 * against the single turn by q2 q1 and the wrong order q1 q2. `wrongDiffers` and `wrongSame`
 * are the verdict's two variants.
 */
import { type LiveTemplate, quaternionSlots, slot } from "../live-tex";

const group = (name: string): string => `{${quaternionSlots(name)}}`;
const verdict = (sign: string): string =>
  `(q_1 q_2)\\, p\\, (q_1 q_2)^{-1} ${sign} (q_2 q_1)\\, p\\, (q_2 q_1)^{-1}`;

export default {
  q1: { tex: `q_1 = ${group("q1")}` },
  first: { tex: `q_1 p q_1^{-1} = ${group("first")}` },
  q2: { tex: `q_2 = ${group("q2")}` },
  second: { tex: `q_2 (q_1 p q_1^{-1}) q_2^{-1} = ${group("second")}` },
  product: { tex: `q_2 q_1 = ${group("q2q1")}\\quad {(\\theta = ${slot("angle")}^\\circ)}` },
  single: { tex: `(q_2 q_1)\\, p\\, (q_2 q_1)^{-1} = ${group("single")}` },
  wrong: { tex: `(q_1 q_2)\\, p\\, (q_1 q_2)^{-1} = ${group("wrong")}` },
  wrongDiffers: { tex: verdict("\\neq") },
  wrongSame: { tex: verdict("=") },
} satisfies Record<string, LiveTemplate>;
