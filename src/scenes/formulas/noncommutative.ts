/**
 * The order figure's live formulas (see ../live-tex.ts). Each quaternion is one TeX group, so
 * a narrow screen may wrap the line at "=", never inside [ ]. `relation` has two variants.
 */
import { type LiveTemplate, quaternionSlots } from "../live-tex";

const group = (name: string): string => `{${quaternionSlots(name)}}`;
const relation = (sign: string): string =>
  `q_2 q_1 ${sign} q_1 q_2,\\qquad q_2 q_1 - q_1 q_2 = {[0,\\ 2(v_2 \\times v_1)]} = ${group("d")}`;

export default {
  q1: {
    tex: `q_1 = {[\\cos\\tfrac{1}{2}\\theta_1,\\ \\sin\\tfrac{1}{2}\\theta_1\\,\\hat{\\mathbf{v}}_1]} = ${group("q1")}`,
  },
  q2: { tex: `q_2 = ${group("q2")}` },
  q2q1: { tex: `q_2 q_1 = ${group("q2q1")}` },
  q1q2: { tex: `q_1 q_2 = ${group("q1q2")}` },
  differ: { tex: relation("\\neq") },
  equal: { tex: relation("=") },
} satisfies Record<string, LiveTemplate>;
