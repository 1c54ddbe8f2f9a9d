/**
 * The rotation figure's live formulas (see ../live-tex.ts). Variants: `…Inverse` for q⁻¹ p q,
 * and the half product q p with its scalar boxed, red when it is not 0 (the part the second
 * multiplication must cancel).
 */
import { texColour } from "../../ui/tex";
import { type LiveTemplate, quaternionSlots, slot, vectorSlots } from "../live-tex";

const q = [
  "\\begin{aligned}",
  `\\hat{\\mathbf{v}} &= \\tfrac{\\mathbf{v}}{\\lVert \\mathbf{v}\\rVert} = ${vectorSlots("v")}\\\\`,
  `p &= [0,\\ \\mathbf{p}] = ${quaternionSlots("p")}\\\\`,
  "q &= [\\cos\\tfrac12\\theta,\\ \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}]\\\\",
  `&= [\\cos ${slot("half")}^\\circ,\\ \\sin ${slot("half")}^\\circ\\,${vectorSlots("v")}]\\\\`,
  `&= ${quaternionSlots("q")}\\\\`,
  `q^{-1} &= \\tfrac{q^*}{|q|^2} = ${quaternionSlots("qi")}`,
  "\\end{aligned}",
].join("");

const boxed = (tex: string): string => `\\boxed{${tex}}`;
const red = (tex: string): string => texColour("error", `\\boxed{${tex}}`);
const forward = { first: "q\\, p", sandwich: "q\\, p\\, q^{-1}", closing: "q^{-1}" };
const inverse = { first: "q^{-1} p", sandwich: "q^{-1} p\\, q", closing: "q" };

export default {
  q: { tex: q, display: true },
  half: { tex: `${forward.first} = ${quaternionSlots("half", red)}`, display: true },
  halfPure: { tex: `${forward.first} = ${quaternionSlots("half", boxed)}`, display: true },
  halfInverse: { tex: `${inverse.first} = ${quaternionSlots("half", red)}`, display: true },
  halfInversePure: { tex: `${inverse.first} = ${quaternionSlots("half", boxed)}`, display: true },
  sandwich: {
    tex: `${forward.sandwich} = (${forward.first})\\,${forward.closing} = ${quaternionSlots("r")}`,
    display: true,
  },
  sandwichInverse: {
    tex: `${inverse.sandwich} = (${inverse.first})\\,${inverse.closing} = ${quaternionSlots("r")}`,
    display: true,
  },
} satisfies Record<string, LiveTemplate>;
