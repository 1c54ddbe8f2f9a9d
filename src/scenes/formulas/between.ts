/**
 * The between figure's live formulas (see ../live-tex.ts): the angle from atan2 of the cross
 * and dot products, the axis a × b made a unit vector, and q. A second variant of the axis
 * for b along a or opposite it, where a × b = 0 and the axis is chosen.
 */
import { type LiveTemplate, quaternionSlots, slot, vectorSlots } from "../live-tex";

export default {
  angle: {
    tex: `\\theta = \\operatorname{atan2}(\\lVert \\mathbf{a}\\times\\hat{\\mathbf{b}}\\rVert,\\ \\mathbf{a}\\cdot\\hat{\\mathbf{b}}) = \\operatorname{atan2}(${slot("cross")},\\ ${slot("dot")}) = ${slot("angle")}^\\circ`,
    display: true,
  },
  axis: {
    tex: `\\hat{\\mathbf{v}} = \\frac{\\mathbf{a}\\times\\hat{\\mathbf{b}}}{\\lVert \\mathbf{a}\\times\\hat{\\mathbf{b}}\\rVert} = ${vectorSlots("v")}`,
    display: true,
  },
  axisChosen: {
    tex: `\\mathbf{a}\\times\\hat{\\mathbf{b}} = \\mathbf{0}:\\quad \\hat{\\mathbf{v}} = ${vectorSlots("v")}`,
    display: true,
  },
  q: {
    tex: `q = [\\cos\\tfrac12\\theta,\\ \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}] = ${quaternionSlots("q")}`,
    display: true,
  },
} satisfies Record<string, LiveTemplate>;
