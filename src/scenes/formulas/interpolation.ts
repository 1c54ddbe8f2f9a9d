/**
 * The interpolation figure's live formula (see ../live-tex.ts): the angles at t, their
 * quaternion, and slerp's quaternion at the same t, written with a power.
 */
import { type LiveTemplate, quaternionSlots, slot } from "../live-tex";

const angles = [0, 1, 2].map((n) => `${slot(`e.${n}`)}^\\circ`).join(",\\ ");

export default {
  at: {
    tex: [
      "\\begin{aligned}",
      `(\\alpha, \\beta, \\gamma)(${slot("t")}) &= (1 - t)\\,(\\alpha, \\beta, \\gamma)_A + t\\,(\\alpha, \\beta, \\gamma)_B = (${angles})\\\\`,
      `q_{\\alpha\\beta\\gamma}(${slot("t")}) &= ${quaternionSlots("qe")}\\\\`,
      `q_{\\mathrm{slerp}}(${slot("t")}) &= q_A\\,(q_A^{-1} q_B)^t = ${quaternionSlots("qs")}`,
      "\\end{aligned}",
    ].join(""),
    display: true,
  },
} satisfies Record<string, LiveTemplate>;
