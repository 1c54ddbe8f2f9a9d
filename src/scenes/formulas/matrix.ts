/** The matrix figure's formulas (see ../live-tex.ts): the slide's R, then R with live numbers. */
import { columnSlots, type LiveTemplate, matrixSlots, quaternionSlots, slot } from "../live-tex";

/** The slide's matrix of q = [s, xi + yj + zk], |q| = 1. */
const SYMBOLIC_R = [
  "R = \\begin{bmatrix}",
  "1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy)\\\\",
  "2(xy + sz) & 1 - 2(x^2 + z^2) & 2(yz - sx)\\\\",
  "2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2)",
  "\\end{bmatrix}",
].join("");

export default {
  symbolic: { tex: SYMBOLIC_R, display: true },
  q: {
    tex: [
      "\\begin{aligned}",
      `q &= [\\cos ${slot("half")}^\\circ,\\ \\sin ${slot("half")}^\\circ\\,\\hat{\\mathbf{v}}]\\\\`,
      `&= ${quaternionSlots("q")}\\\\`,
      `s &= ${slot("s")},\\ x = ${slot("x")},\\ y = ${slot("y")},\\ z = ${slot("z")}`,
      "\\end{aligned}",
    ].join(""),
    display: true,
  },
  numeric: { tex: `R = ${matrixSlots("R")}`, display: true },
  product: {
    tex: `\\begin{aligned}R\\,\\mathbf{p} &= ${matrixSlots("R")}${columnSlots("p")}\\\\&= ${columnSlots("Rp")}\\end{aligned}`,
    display: true,
  },
  sandwich: { tex: `q\\,p\\,q^{-1} = ${quaternionSlots("r")}`, display: true },
} satisfies Record<string, LiveTemplate>;
