/**
 * The shape of the lesson: its sections in the lecture's order, the rows of the lecture's record
 * (docs/lecture.md) each one covers, and the order of paragraphs, formulas and figures inside
 * it, and the exercises at its end. Formulas are TeX and
 * language-neutral, so they live here once; the words live in ./text/{pl,en}.ts, whose type is
 * derived from this file (a paragraph named here and missing from a language is a compile
 * error).
 *
 * Notation follows the slides, with one addition: vectors are bold (\mathbf{v}) so that the
 * pure quaternion p = [0, \mathbf{p}] and the vector \mathbf{p} it carries can be told apart.
 */
import type { SceneId } from "../scenes/registry";

/**
 * Every display formula, keyed by a stable id. Ids are unique on the page and each is used
 * exactly once (tests check both). The numbers quoted here are checked against the
 * Quaternion module in tests/lesson/numbers.test.ts.
 */
export const FORMULAS = {
  // Row 1: the 2D trick Hamilton wanted to extend.
  "history-complex": String.raw`\begin{aligned} &(\cos\theta + i\sin\theta)(x + iy) \\ &\quad = (x\cos\theta - y\sin\theta) \\ &\quad\quad + i\,(x\sin\theta + y\cos\theta) \end{aligned}`,

  // Row 2.
  definition: String.raw`q = s + ia + jb + kc, \qquad s, a, b, c \in \mathbb{R}`,
  "definition-rules": "i^2 = j^2 = k^2 = ijk = -1",

  // Row 3.
  "units-table": String.raw`\begin{gathered} ij = k, \quad jk = i, \quad ki = j, \\ ji = -k, \quad kj = -i, \quad ik = -j \end{gathered}`,
  "units-derive": String.raw`\begin{aligned} -k &= (ijk)\,k \\ &= ij\,(k^2) = -ij \\ \Rightarrow\ ij &= k \end{aligned}`,

  // Row 4.
  "sv-form": String.raw`q = [s, \mathbf{v}], \qquad s \in \mathbb{R},\ \mathbf{v} \in \mathbb{R}^3`,
  "sv-basis": String.raw`\begin{gathered} i = [1, 0, 0], \quad j = [0, 1, 0], \quad k = [0, 0, 1]: \\ q = [s, xi + yj + zk], \qquad s, x, y, z \in \mathbb{R} \end{gathered}`,
  "sv-example": "2 - 2i + 3j - 4k = [2, -2i + 3j - 4k]",

  // Row 5.
  product: String.raw`\begin{aligned} [s_a, \mathbf{a}][s_b, \mathbf{b}] = [\,&s_a s_b - \mathbf{a}\cdot\mathbf{b}, \\ &s_a\mathbf{b} + s_b\mathbf{a} + \mathbf{a}\times\mathbf{b}\,] \end{aligned}`,
  "product-pure": String.raw`[0, \mathbf{a}][0, \mathbf{b}] = [-\mathbf{a}\cdot\mathbf{b},\ \mathbf{a}\times\mathbf{b}]`,

  // Row 6: the lecture's worked example.
  "worked-given": String.raw`\begin{aligned} q_a &= [2, -2i + 3j - 4k], \\ q_b &= [1, -2i + 5j - 6k] \end{aligned}`,
  "worked-dot": String.raw`\begin{aligned} \mathbf{a}\cdot\mathbf{b} &= (-2)\cdot(-2) + 3\cdot 5 + (-4)\cdot(-6) \\ &= 43 \end{aligned}`,
  "worked-cross": String.raw`\begin{aligned} \mathbf{a}\times\mathbf{b} &= (3\cdot(-6) - (-4)\cdot 5)\,i \\ &\quad - ((-2)\cdot(-6) - (-4)\cdot(-2))\,j \\ &\quad + ((-2)\cdot 5 - 3\cdot(-2))\,k \\ &= 2i - 4j - 4k \end{aligned}`,
  "worked-ab": String.raw`\begin{aligned} q_a q_b = [\,&2\cdot 1 - 43, \\ &2(-2i + 5j - 6k) \\ &+ 1(-2i + 3j - 4k) \\ &+ (2i - 4j - 4k)\,] \\ = [\,&{-41}, -4i + 9j - 20k\,] \end{aligned}`,
  "worked-ba": String.raw`\begin{aligned} q_b q_a = [\,&1\cdot 2 - 43, \\ &1(-2i + 3j - 4k) \\ &+ 2(-2i + 5j - 6k) \\ &- (2i - 4j - 4k)\,] \\ = [\,&{-41}, -8i + 17j - 12k\,] \end{aligned}`,
  "worked-difference": String.raw`\begin{aligned} q_a q_b - q_b q_a &= [0,\ 2\,\mathbf{a}\times\mathbf{b}] \\ &= [0, 4i - 8j - 8k] \end{aligned}`,

  // Row 7. The slides write the matrix out; L(q_a) is this site's name for it.
  "matrix-L": String.raw`\begin{gathered} [s_a, \mathbf{a}][s_b, \mathbf{b}] = L(q_a) \begin{bmatrix} s_b \\ x_b \\ y_b \\ z_b \end{bmatrix}, \\ L(q_a) = \begin{bmatrix} s_a & -x_a & -y_a & -z_a \\ x_a & s_a & -z_a & y_a \\ y_a & z_a & s_a & -x_a \\ z_a & -y_a & x_a & s_a \end{bmatrix} \end{gathered}`,
  "matrix-L-example": String.raw`\begin{aligned} L(q_a)\,q_b &= \begin{bmatrix} 2 & 2 & -3 & 4 \\ -2 & 2 & 4 & 3 \\ 3 & -4 & 2 & 2 \\ -4 & -3 & -2 & 2 \end{bmatrix} \begin{bmatrix} 1 \\ -2 \\ 5 \\ -6 \end{bmatrix} \\ &= \begin{bmatrix} -41 \\ -4 \\ 9 \\ -20 \end{bmatrix} \end{aligned}`,

  // Rows 8 and 9.
  addition: String.raw`[s_a, \mathbf{a}] \pm [s_b, \mathbf{b}] = [s_a \pm s_b,\ \mathbf{a} \pm \mathbf{b}]`,
  "scalar-multiple": String.raw`\lambda[s, \mathbf{v}] = [\lambda s,\ \lambda\mathbf{v}], \qquad \lambda \in \mathbb{R}`,
  "addition-example": String.raw`\begin{aligned} q_a + q_b &= [3, -4i + 8j - 10k], \\ q_a - q_b &= [1, 0i - 2j + 2k], \\ 2q_a &= [4, -4i + 6j - 8k] \end{aligned}`,

  // Row 10.
  pure: String.raw`\begin{gathered} [0, \mathbf{v}] = [0, v\hat{\mathbf{v}}] = v[0, \hat{\mathbf{v}}], \\ v = \|\mathbf{v}\|, \quad \|\hat{\mathbf{v}}\| = 1 \end{gathered}`,
  "pure-example": String.raw`[0, 3i + 4k] = 5\,[0, \tfrac35 i + \tfrac45 k]`,

  // Row 11: the slides' "unit quaternion", then the general one.
  "unit-slides": String.raw`[0, \hat{\mathbf{v}}], \qquad \|\hat{\mathbf{v}}\| = 1`,
  "unit-general": String.raw`\begin{aligned} \left|\left[\cos\tfrac12\theta,\ \sin\tfrac12\theta\,\hat{\mathbf{v}}\right]\right| &= \sqrt{\cos^2\tfrac12\theta + \sin^2\tfrac12\theta} \\ &= 1 \end{aligned}`,
  "unit-square": String.raw`[0, \hat{\mathbf{v}}]^2 = [-\hat{\mathbf{v}}\cdot\hat{\mathbf{v}},\ \hat{\mathbf{v}}\times\hat{\mathbf{v}}] = [-1, \mathbf{0}]`,

  // Row 12.
  conjugate: String.raw`q^* = [s, -\mathbf{v}]`,
  "conjugate-example": "q_a^* = [2, 2i - 3j + 4k]",
  "conjugate-properties": String.raw`qq^* = q^*q, \qquad (q_a q_b)^* = q_b^* q_a^*`,
  "conjugate-product": String.raw`\begin{aligned} qq^* &= [s, \mathbf{v}][s, -\mathbf{v}] \\ &= [s^2 + \mathbf{v}\cdot\mathbf{v},\ -s\mathbf{v} + s\mathbf{v} - \mathbf{v}\times\mathbf{v}] \\ &= [s^2 + \|\mathbf{v}\|^2, \mathbf{0}] \end{aligned}`,

  // Row 13.
  norm: String.raw`|q| = \sqrt{s^2 + \|\mathbf{v}\|^2}`,
  "norm-properties": String.raw`\begin{gathered} qq^* = |q|^2, \\ |q_a q_b|^2 = |q_a|^2 |q_b|^2, \qquad |q_a q_b| = |q_a|\,|q_b| \end{gathered}`,
  "norm-example": String.raw`\begin{aligned} |q_a|^2 &= 2^2 + (-2)^2 + 3^2 + (-4)^2 = 33, \\ |q_b|^2 &= 1^2 + (-2)^2 + 5^2 + (-6)^2 = 66, \\ |q_a q_b|^2 &= (-41)^2 + (-4)^2 + 9^2 + (-20)^2 \\ &= 2178 = 33 \cdot 66 \end{aligned}`,

  // Row 14.
  normalised: String.raw`q' = \frac{q}{|q|}, \qquad |q'| = 1`,
  "normalised-example": String.raw`q_a' = \frac{q_a}{|q_a|} = \frac{1}{\sqrt{33}}\,[2, -2i + 3j - 4k]`,

  // Row 15.
  inverse: String.raw`q^{-1} = \frac{q^*}{|q|^2}`,
  "inverse-check": String.raw`q\,q^{-1} = \frac{qq^*}{|q|^2} = \frac{|q|^2}{|q|^2} = 1`,
  "inverse-product": "(q_a q_b)^{-1} = q_b^{-1} q_a^{-1}",
  "inverse-unit": String.raw`|q| = 1 \;\Rightarrow\; q^{-1} = q^*`,
  "inverse-example": String.raw`q_a^{-1} = \frac{q_a^*}{|q_a|^2} = \frac{1}{33}\,[2, 2i - 3j + 4k]`,

  // Row 16.
  "rotation-q": String.raw`q = \left[\cos\frac{1}{2}\theta,\ \sin\frac{1}{2}\theta\,\hat{\mathbf{v}}\right], \qquad \|\hat{\mathbf{v}}\| = 1`,
  "rotation-p": String.raw`p = [0, \mathbf{p}]`,
  "rotation-sandwich": String.raw`qpq^{-1} = [0, \mathbf{p}']`,
  "rotation-example": String.raw`\begin{aligned} q &= \left[\cos\tfrac12 90^\circ,\ \sin\tfrac12 90^\circ\,k\right] \\ &= \left[\tfrac{\sqrt2}{2},\ \tfrac{\sqrt2}{2}k\right], \\ q\,i\,q^{-1} &= j, \qquad q\,j\,q^{-1} = -i \end{aligned}`,
  "rotation-half-perp": String.raw`\begin{gathered} \mathbf{p} \perp \hat{\mathbf{v}}: \\ qp = \left[0,\ \cos\tfrac12\theta\,\mathbf{p} + \sin\tfrac12\theta\,(\hat{\mathbf{v}}\times\mathbf{p})\right] \end{gathered}`,
  "rotation-half-par": String.raw`q\,[0, \hat{\mathbf{v}}] = \left[-\sin\tfrac12\theta,\ \cos\tfrac12\theta\,\hat{\mathbf{v}}\right]`,
  "rotation-rodrigues": String.raw`\begin{aligned} qpq^{-1} &= [0,\ \mathbf{p}_\parallel + \cos\theta\,\mathbf{p}_\perp + \sin\theta\,(\hat{\mathbf{v}}\times\mathbf{p})], \\ \mathbf{p}_\parallel &= (\hat{\mathbf{v}}\cdot\mathbf{p})\,\hat{\mathbf{v}}, \qquad \mathbf{p}_\perp = \mathbf{p} - \mathbf{p}_\parallel \end{aligned}`,

  // Row 17.
  "inverse-rotation-q": String.raw`\begin{aligned} q^{-1} = q^* &= \left[\cos\tfrac12\theta,\ -\sin\tfrac12\theta\,\hat{\mathbf{v}}\right] \\ &= \left[\cos\tfrac12(-\theta),\ \sin\tfrac12(-\theta)\,\hat{\mathbf{v}}\right] \end{aligned}`,
  "inverse-rotation-undo": String.raw`q^{-1}\,(qpq^{-1})\,q = p`,

  // Row 18. The slide's 4×4 matrix, drawn with its 3×3 block R, then R itself.
  "rm-block": String.raw`qpq^{-1} = \begin{bmatrix} 1 & 0 & 0 & 0 \\ 0 & & & \\ 0 & & R & \\ 0 & & & \end{bmatrix} \begin{bmatrix} 0 \\ x_p \\ y_p \\ z_p \end{bmatrix}`,
  "rm-R": String.raw`R = \begin{bmatrix} 1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy) \\ 2(xy + sz) & 1 - 2(x^2 + z^2) & 2(yz - sx) \\ 2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2) \end{bmatrix}`,
  "rm-example": String.raw`\begin{gathered} s = z = \tfrac{\sqrt2}{2},\ x = y = 0: \\ R = \begin{bmatrix} 0 & -1 & 0 \\ 1 & 0 & 0 \\ 0 & 0 & 1 \end{bmatrix} \end{gathered}`,

  // Row 19.
  "comp-first": "q_1 p q_1^{-1}",
  "comp-second": String.raw`\begin{aligned} q_2 (q_1 p q_1^{-1}) q_2^{-1} &= (q_2 q_1)\, p\, (q_1^{-1} q_2^{-1}) \\ &= (q_2 q_1)\, p\, (q_2 q_1)^{-1} \end{aligned}`,
  "comp-example-q": String.raw`\begin{aligned} q_1 &= \left[\cos\tfrac12 90^\circ,\ \sin\tfrac12 90^\circ\, i\right], \\ q_2 &= \left[\cos\tfrac12 90^\circ,\ \sin\tfrac12 90^\circ\, j\right] \end{aligned}`,
  "comp-example-products": String.raw`\begin{aligned} q_2 q_1 &= [\tfrac12, \tfrac12 i + \tfrac12 j - \tfrac12 k], \\ q_1 q_2 &= [\tfrac12, \tfrac12 i + \tfrac12 j + \tfrac12 k] \end{aligned}`,
  "comp-example-i": String.raw`\begin{aligned} (q_2 q_1)\, i\, (q_2 q_1)^{-1} &= -k, \\ (q_1 q_2)\, i\, (q_1 q_2)^{-1} &= j \end{aligned}`,

  // Row 20. R(q) is the rotation matrix of row 18.
  "eff-same": String.raw`R(q_2 q_1) = R(q_2)\,R(q_1)`,
  "eff-counts": String.raw`\begin{aligned} q_2 q_1 &\colon\ 16\,{\times},\ 12\,{+} \\ R(q_2)\,R(q_1) &\colon\ 27\,{\times},\ 18\,{+} \end{aligned}`,

  // Beyond the lecture: the double cover.
  "dc-sign": String.raw`(-q)\,p\,(-q)^{-1} = (-q)\,p\,(-q^{-1}) = qpq^{-1}`,
  "dc-angle": String.raw`\begin{aligned} -q &= \left[-\cos\tfrac12\theta,\ -\sin\tfrac12\theta\,\hat{\mathbf{v}}\right] \\ &= \left[\cos\tfrac12(\theta + 360^\circ),\ \sin\tfrac12(\theta + 360^\circ)\,\hat{\mathbf{v}}\right] \end{aligned}`,
  "dc-full-turn": String.raw`\begin{gathered} \theta = 360^\circ: \\ q = \left[\cos 180^\circ,\ \sin 180^\circ\,\hat{\mathbf{v}}\right] = [-1, \mathbf{0}] \end{gathered}`,

  // Beyond the lecture: slerp.
  "slerp-dot": String.raw`\cos\Omega = q_a \cdot q_b = s_a s_b + \mathbf{a}\cdot\mathbf{b}`,
  slerp: String.raw`\begin{aligned} \operatorname{slerp}(q_a, q_b; t) &= \frac{\sin\big((1 - t)\,\Omega\big)}{\sin\Omega}\, q_a \\ &\quad + \frac{\sin(t\,\Omega)}{\sin\Omega}\, q_b \end{aligned}`,
  "slerp-example": String.raw`\begin{gathered} q_b = \left[\cos\tfrac12 90^\circ,\ \sin\tfrac12 90^\circ\,k\right]: \\ \operatorname{slerp}(1, q_b; \tfrac12) = \left[\cos\tfrac12 45^\circ,\ \sin\tfrac12 45^\circ\,k\right] \end{gathered}`,

  "slerp-power": String.raw`\begin{gathered} q^t = [\cos\tfrac12 t\theta,\ \sin\tfrac12 t\theta\,\hat{\mathbf{v}}], \\ \operatorname{slerp}(q_a, q_b; t) = q_a\,(q_a^{-1} q_b)^t \end{gathered}`,

  // Beyond the lecture: the rotation from one direction to another (a and b unit vectors).
  "between-q": String.raw`\begin{gathered} \theta = \operatorname{atan2}(\lVert\mathbf{a}\times\mathbf{b}\rVert,\ \mathbf{a}\cdot\mathbf{b}), \qquad \hat{\mathbf{v}} = \frac{\mathbf{a}\times\mathbf{b}}{\lVert\mathbf{a}\times\mathbf{b}\rVert}, \\ q = [\cos\tfrac12\theta,\ \sin\tfrac12\theta\,\hat{\mathbf{v}}] \end{gathered}`,

  // Beyond the lecture: Euler angles (euler-product), then one rotation in four forms. Entries of R are numbered from 1.
  "conv-squares": String.raw`\begin{aligned} 4s^2 &= 1 + r_{11} + r_{22} + r_{33} \\ 4x^2 &= 1 + r_{11} - r_{22} - r_{33} \\ 4y^2 &= 1 - r_{11} + r_{22} - r_{33} \\ 4z^2 &= 1 - r_{11} - r_{22} + r_{33} \end{aligned}`,
  "conv-recover": String.raw`\begin{gathered} s = \tfrac12\sqrt{1 + r_{11} + r_{22} + r_{33}}, \\ x = \frac{r_{32} - r_{23}}{4s}, \quad y = \frac{r_{13} - r_{31}}{4s}, \quad z = \frac{r_{21} - r_{12}}{4s} \end{gathered}`,
  "euler-product": String.raw`\begin{gathered} R = R_z(\alpha)\,R_y(\beta)\,R_x(\gamma), \\ q = [\cos\tfrac12\alpha,\ \sin\tfrac12\alpha\,k]\,[\cos\tfrac12\beta,\ \sin\tfrac12\beta\,j]\,[\cos\tfrac12\gamma,\ \sin\tfrac12\gamma\,i] \end{gathered}`,
} as const;

export type FormulaId = keyof typeof FORMULAS;

/**
 * Formulas too wide for a 320px phone even at the smaller phone size: they scroll sideways in
 * their box, which is then focusable so keyboard users can scroll it too.
 */
export const WIDE_FORMULAS: ReadonlySet<FormulaId> = new Set<FormulaId>(["rm-R"]);

/** One piece of a section, in reading order. */
export type Block =
  | { readonly kind: "p"; readonly key: string }
  | { readonly kind: "formula"; readonly id: FormulaId }
  | { readonly kind: "figure"; readonly scene: SceneId };

const p = <K extends string>(key: K) => ({ kind: "p", key }) as const;
const f = <I extends FormulaId>(id: I) => ({ kind: "formula", id }) as const;
const figure = <S extends SceneId>(scene: S) => ({ kind: "figure", scene }) as const;

interface SectionLayout {
  /** Stable anchor (`pl/#product`, `en/#product`), the same in both languages. */
  readonly id: string;
  /** Rows of the lecture's record (docs/lecture.md) this section teaches; none beyond the lecture. */
  readonly rows: readonly number[];
  readonly body: readonly Block[];
  /**
   * The exercise kinds placed at the end of the section, in order (ids of src/exercises/kinds.ts;
   * tests/lesson/placement.test.ts checks them): each where the reader has met all it needs.
   */
  readonly exercises?: readonly string[];
}

const LAYOUT = [
  {
    id: "history",
    rows: [1],
    body: [p("intro"), f("history-complex"), p("search"), p("today")],
  },
  {
    id: "definition",
    rows: [2],
    body: [p("form"), f("definition"), p("rules"), f("definition-rules"), p("set")],
  },
  {
    id: "units",
    rows: [3],
    exercises: ["unit-product", "unit-chain"],
    body: [p("rules"), f("units-table"), p("derive"), f("units-derive"), p("cycle"), figure("units")],
  },
  {
    id: "scalar-vector",
    rows: [4],
    exercises: ["vector-part"],
    body: [p("form"), f("sv-form"), p("basis"), f("sv-basis"), p("example"), f("sv-example"), p("notation")],
  },
  {
    id: "product",
    rows: [5],
    exercises: ["product"],
    body: [p("formula"), f("product"), p("reading"), p("origin"), f("product-pure"), p("check")],
  },
  {
    id: "not-commutative",
    rows: [6],
    exercises: ["product-reversed"],
    body: [
      p("claim"),
      f("worked-given"),
      p("parts"),
      f("worked-dot"),
      f("worked-cross"),
      f("worked-ab"),
      f("worked-ba"),
      p("difference"),
      f("worked-difference"),
      p("necessity"),
      figure("noncommutative"),
    ],
  },
  {
    id: "product-matrix",
    rows: [7],
    exercises: ["product-matrix"],
    body: [p("intro"), f("matrix-L"), p("check"), f("matrix-L-example"), p("cost")],
  },
  {
    id: "addition",
    rows: [8, 9],
    exercises: ["sum-difference", "scalar-multiple"],
    body: [
      p("sum"),
      f("addition"),
      p("scalar"),
      f("scalar-multiple"),
      p("example"),
      f("addition-example"),
      p("note"),
      figure("product"),
    ],
  },
  {
    id: "pure-quaternion",
    rows: [10],
    exercises: ["pure-split"],
    body: [p("definition"), p("split"), f("pure"), p("example"), f("pure-example"), p("role")],
  },
  {
    id: "unit-quaternion",
    rows: [11],
    body: [
      p("slides"),
      f("unit-slides"),
      p("strictly"),
      f("unit-general"),
      p("square"),
      f("unit-square"),
      p("meaning"),
    ],
  },
  {
    id: "conjugate",
    rows: [12],
    exercises: ["conjugate"],
    body: [
      p("definition"),
      f("conjugate"),
      p("example"),
      f("conjugate-example"),
      p("properties"),
      f("conjugate-properties"),
      p("why"),
      f("conjugate-product"),
      p("order"),
    ],
  },
  {
    id: "norm",
    rows: [13],
    exercises: ["norm", "pure-or-unit"],
    body: [
      p("definition"),
      f("norm"),
      p("properties"),
      f("norm-properties"),
      p("example"),
      f("norm-example"),
      p("why"),
    ],
  },
  {
    id: "normalised",
    rows: [14],
    exercises: ["normalise"],
    body: [p("definition"), f("normalised"), p("example"), f("normalised-example"), p("practice")],
  },
  {
    id: "inverse",
    rows: [15],
    exercises: ["inverse"],
    body: [
      p("definition"),
      f("inverse"),
      p("why"),
      f("inverse-check"),
      p("order"),
      f("inverse-product"),
      p("unit"),
      f("inverse-unit"),
      p("example"),
      f("inverse-example"),
      figure("properties"),
    ],
  },
  {
    id: "rotation",
    rows: [16],
    exercises: ["rotation-q", "rotate-vector"],
    body: [
      p("setup"),
      f("rotation-q"),
      p("point"),
      f("rotation-p"),
      p("claim"),
      f("rotation-sandwich"),
      p("result"),
      p("direction"),
      f("rotation-example"),
      figure("rotation"),
      p("sandwich"),
      f("rotation-half-perp"),
      p("parallel"),
      f("rotation-half-par"),
      p("repair"),
      f("rotation-rodrigues"),
      p("remarks"),
    ],
  },
  {
    id: "inverse-rotation",
    rows: [17],
    exercises: ["inverse-rotation"],
    body: [p("claim"), f("inverse-rotation-q"), p("undo"), f("inverse-rotation-undo"), p("transpose")],
  },
  {
    id: "rotation-matrix",
    rows: [18],
    exercises: ["matrix-entry"],
    body: [
      p("setup"),
      f("rm-block"),
      p("matrix"),
      f("rm-R"),
      p("columns"),
      f("rm-example"),
      p("notes"),
      figure("matrix"),
    ],
  },
  {
    id: "composition",
    rows: [19],
    exercises: ["composition"],
    body: [
      p("setup"),
      f("comp-first"),
      p("second"),
      f("comp-second"),
      p("order"),
      p("example"),
      f("comp-example-q"),
      f("comp-example-products"),
      p("result"),
      f("comp-example-i"),
    ],
  },
  {
    id: "efficiency",
    rows: [20],
    body: [
      p("claim"),
      f("eff-same"),
      p("counts"),
      f("eff-counts"),
      p("conversion"),
      p("caveat"),
      figure("composition"),
    ],
  },
  {
    id: "double-cover",
    rows: [],
    body: [p("intro"), f("dc-sign"), p("angle"), f("dc-angle"), p("turn"), f("dc-full-turn"), p("meaning")],
  },
  {
    id: "slerp",
    rows: [],
    exercises: ["q-power"],
    body: [
      p("problem"),
      p("angle"),
      f("slerp-dot"),
      p("formula"),
      f("slerp"),
      p("sign"),
      f("slerp-example"),
      p("nlerp"),
      p("power"),
      f("slerp-power"),
      figure("slerp"),
    ],
  },
  {
    id: "euler",
    rows: [],
    exercises: ["euler-quaternion", "gimbal-lock"],
    body: [
      p("intro"),
      p("order"),
      f("euler-product"),
      p("lock"),
      figure("euler"),
      p("storage"),
      figure("interpolation"),
    ],
  },
  {
    id: "forms",
    rows: [],
    exercises: ["matrix-quaternion"],
    body: [
      p("intro"),
      p("back"),
      f("conv-squares"),
      p("largest"),
      f("conv-recover"),
      p("why"),
      p("engines"),
      figure("convert"),
    ],
  },
  {
    id: "between",
    rows: [],
    exercises: ["between-q"],
    body: [p("intro"), f("between-q"), p("opposite"), figure("between")],
  },
] as const satisfies readonly SectionLayout[];

type Layout = (typeof LAYOUT)[number];
export type SectionId = Layout["id"];

/** The paragraph keys of one section, as named in its body. */
export type ParagraphKey<Id extends SectionId> = Extract<
  Extract<Layout, { id: Id }>["body"][number],
  { kind: "p" }
>["key"];

export interface LessonSection {
  readonly id: SectionId;
  readonly rows: readonly number[];
  /** The figures in this section, in order (derived from `body`). */
  readonly scenes: readonly SceneId[];
  /** The exercise kinds at its end, in order. */
  readonly exercises: readonly string[];
  readonly body: readonly Block[];
  /** True for material the lecture does not cover (no row of the lecture's record). */
  readonly beyondLecture: boolean;
}

export const SECTIONS: readonly LessonSection[] = LAYOUT.map((section) => ({
  id: section.id,
  rows: section.rows,
  body: section.body,
  scenes: section.body.flatMap((block) => (block.kind === "figure" ? [block.scene] : [])),
  exercises: "exercises" in section ? section.exercises : [],
  beyondLecture: section.rows.length === 0,
}));

export const SECTION_IDS: readonly SectionId[] = SECTIONS.map((section) => section.id);

/** The section an exercise kind is placed in, if any. */
export function sectionOfExercise(kind: string): SectionId | undefined {
  return SECTIONS.find((section) => section.exercises.includes(kind))?.id;
}

/** The section a figure appears in, so an embed can link back to "the lesson at that figure". */
export function sectionOfScene(scene: SceneId): SectionId | undefined {
  return SECTIONS.find((section) => section.scenes.includes(scene))?.id;
}
