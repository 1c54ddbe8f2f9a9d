/**
 * The lesson in English. This file also defines `LessonText`, the shape both languages
 * satisfy: the sections and their paragraph keys come from ../sections.ts, so a paragraph
 * named there and missing here (or in pl.ts) is a compile error, and so is an extra one.
 *
 * Strings may use `$tex$`, `**bold**` and `*italic*` (see ../inline.ts); section titles and
 * the page chrome marked "plain" are plain text.
 */
import type { SceneId } from "../../scenes/registry";
import type { ParagraphKey, SectionId } from "../sections";

export interface LessonText {
  readonly chrome: {
    /** Plain. The site's name in the header. */
    readonly siteName: string;
    /** Plain. The document <title>. */
    readonly pageTitle: string;
    /** Plain. <meta name="description">. */
    readonly description: string;
    /** Plain. The <h1>. */
    readonly heading: string;
    /** The paragraph under the heading. */
    readonly lead: string;
    /** Plain. */
    readonly skipLink: string;
    /** Plain. */
    readonly tocHeading: string;
    /** Plain. The accessible name of the language switch. */
    readonly languageNav: string;
    /** Plain. This language's own name, used as the switch link to it. */
    readonly languageName: string;
    /** Plain. The badge on sections beyond the lecture. */
    readonly beyondLecture: string;
    /** Plain. Accessible name prefix of the "#" link beside each heading. */
    readonly sectionLink: string;
    /** Plain. Accessible name of a formula box that scrolls sideways on narrow screens. */
    readonly wideFormula: string;
    /** Plain. Once, under the lead, when JavaScript is off: what the page can and cannot do. */
    readonly withoutScript: string;
    /** Plain. Shown instead of a figure when JavaScript is off (withoutScript says more). */
    readonly figureNeedsScript: string;
    /** Plain. In a figure's place until it has loaded. */
    readonly figureLoading: string;
    /** Plain. A generic note for a 3D figure that cannot get WebGL. */
    readonly figureNeedsWebGL: string;
    /** The footer: the lecture credit. */
    readonly credit: string;
  };
  readonly sections: {
    readonly [Id in SectionId]: {
      /** Plain. */
      readonly title: string;
      readonly paragraphs: { readonly [Key in ParagraphKey<Id>]: string };
    };
  };
  /** One caption per figure: a short title, then what the figure shows and what to try. */
  readonly figures: { readonly [Id in SceneId]: { readonly title: string; readonly caption: string } };
}

export const en = {
  chrome: {
    siteName: "Kwaterniony · Quaternions",
    pageTitle: "Quaternions and 3D rotation: an interactive lesson",
    description:
      "An interactive lesson on quaternions for 3D rotation, following the lecture “Kwaterniony” (Real-time graphics, University of Silesia): every formula, the intuition behind it, and figures to try it out.",
    heading: "Quaternions and 3D rotation",
    lead: "An interactive lesson that follows the lecture *Kwaterniony* (Quaternions) by Krzysztof Gdawiec from the course *Grafika czasu rzeczywistego* (Real-time graphics) at the University of Silesia. Each idea comes with its formula as on the slides, an explanation of why it works, and a figure to try it out. Vectors are printed in bold.",
    skipLink: "Skip to the lesson",
    tocHeading: "Contents",
    languageNav: "Language",
    languageName: "English",
    beyondLecture: "Beyond the lecture",
    sectionLink: "Link to this section:",
    wideFormula: "Wide formula: scroll sideways to see all of it",
    withoutScript:
      "Without JavaScript this page shows all its text and formulas and every exercise's problem. The interactive figures, answer checking, worked solutions and new problems need JavaScript; the text and formulas beside each figure explain the same idea, and the problems can be solved on paper.",
    figureNeedsScript: "Interactive figure: it needs JavaScript.",
    figureLoading: "The interactive figure loads as you come to it.",
    figureNeedsWebGL:
      "This 3D figure needs WebGL, which this browser does not provide. The text and formulas around it explain the same idea.",
    credit:
      "Source: the lecture *Kwaterniony* by Krzysztof Gdawiec, course *Grafika czasu rzeczywistego* (Real-time graphics), Uniwersytet Śląski (University of Silesia). The explanations beyond the slides, the sections marked *Beyond the lecture* and the figures are this site's own, and so are any mistakes in them.",
  },
  sections: {
    history: {
      title: "Where quaternions come from",
      paragraphs: {
        intro:
          "Complex numbers turn rotation in the plane into multiplication. Write the point $(x, y)$ as $x + iy$ and multiply it by $\\cos\\theta + i\\sin\\theta$: the result is the point turned about the origin by the angle $\\theta$.",
        search:
          "In the 19th century mathematicians looked for the same trick in three dimensions: numbers with three parts whose multiplication would rotate space. William Rowan Hamilton tried for years. On **16 October 1843**, on a walk with his wife along the Royal Canal in Dublin, he saw the way out: the new numbers need *four* parts, and their multiplication cannot be commutative. He carved the rules into the stone of Broom Bridge, and he called his creation *quaternions*.",
        today:
          "Today quaternions are a standard tool of 3D graphics, games and robotics: four numbers describe any orientation, combining two rotations is a single multiplication, and smooth animation between orientations is easy. This lesson follows the lecture step by step; the sections marked *Beyond the lecture* add what the slides leave out.",
      },
    },
    definition: {
      title: "Definition",
      paragraphs: {
        form: "Hamilton defined a **quaternion** as a number of the form",
        rules:
          "where $s, a, b, c$ are real numbers and $i$, $j$, $k$ are three new units, different from each other and from the real numbers. Everything about multiplying them follows from one line of rules:",
        set: "The set of all quaternions is written $\\mathbb{H}$, after Hamilton. Each of $i$, $j$, $k$ behaves like the imaginary unit of the complex numbers ($i^2 = -1$), so the complex numbers $s + ia$ sit inside $\\mathbb{H}$. What is new is how the units multiply *each other*: that is the next section.",
      },
    },
    units: {
      title: "Products of the units",
      paragraphs: {
        rules: "From $i^2 = j^2 = k^2 = ijk = -1$ follow all six products of two different units:",
        derive: "For example, multiply $ijk = -1$ on the right by $k$ and use $k^2 = -1$:",
        cycle:
          "An easy way to remember them: going round the cycle $i \\to j \\to k \\to i$ forwards gives a plus sign, going backwards a minus sign. These are exactly the rules of the cross product of the basis vectors ($i \\times j = k$), and that is no coincidence: the cross product will appear inside the quaternion product. Note already that $ij = k$ but $ji = -k$: the order of the factors matters.",
      },
    },
    "scalar-vector": {
      title: "Scalar and vector",
      paragraphs: {
        form: "A quaternion has one real part and three parts attached to $i$, $j$, $k$. It is convenient to keep the real part as a **scalar** $s$ and to collect the other three into a **vector** $\\mathbf{v}$, which gives an equivalent way to write it:",
        basis:
          "If we read $i$, $j$, $k$ as the basis vectors of $\\mathbb{R}^3$, the vector part is a linear combination of them, and the quaternion takes the form",
        example: "So the same quaternion can be written both ways, for example",
        notation:
          "On this page vectors are printed in bold ($\\mathbf{v}$, $\\mathbf{a}$, $\\mathbf{p}$); the slides mostly write them as plain letters. The scalar–vector form is what makes quaternions useful for geometry: the vector part will hold a point or the axis of a rotation, and the scalar part, together with the length of the vector, an angle.",
      },
    },
    product: {
      title: "Multiplication",
      paragraphs: {
        formula:
          "The basic operation we need is multiplication. In scalar–vector form the product of $q_a = [s_a, \\mathbf{a}]$ and $q_b = [s_b, \\mathbf{b}]$ is",
        reading:
          "Read it part by part. The scalar part is the product of the scalars minus the dot product of the vectors. The vector part adds each vector scaled by the other quaternion's scalar, and the cross product $\\mathbf{a}\\times\\mathbf{b}$.",
        origin:
          "Where does it come from? Multiply $(s_a + \\mathbf{a})(s_b + \\mathbf{b})$ out term by term. Three of the four terms are ordinary scaling. The fourth multiplies the two vector parts, and working it out with the rules $i^2 = -1$, $ij = k$, … of the previous sections gives",
        check:
          "Check it on the units: $[0, i][0, j] = [-i\\cdot j,\\ i\\times j] = [0, k]$, that is $ij = k$, and $[0, i][0, i] = [-1, \\mathbf{0}]$, that is $i^2 = -1$. So the quaternion product carries both products of vectors you know: the dot product in its scalar part and the cross product in its vector part.",
      },
    },
    "not-commutative": {
      title: "Multiplication is not commutative",
      paragraphs: {
        claim:
          "The cross product changes sign when its factors are swapped, $\\mathbf{b}\\times\\mathbf{a} = -\\mathbf{a}\\times\\mathbf{b}$, while everything else in the product formula is symmetric. So in general $q_a q_b \\ne q_b q_a$, and the lecture stresses it: **quaternion multiplication is not commutative**. Its worked example takes",
        parts:
          "Here $s_a = 2$, $\\mathbf{a} = -2i + 3j - 4k$, $s_b = 1$ and $\\mathbf{b} = -2i + 5j - 6k$. Both products need the same dot product and cross product:",
        difference:
          "The scalar parts agree; the vector parts differ. The difference is always twice the cross product, so two quaternions commute exactly when their vector parts are parallel (or one of them is zero):",
        necessity:
          "This is not a defect but a necessity. Rotations of space do not commute either: turn a book by 90° about a vertical axis and then by 90° about a horizontal one, then start again in the opposite order, and the book ends up in a different position. Numbers that describe rotations must multiply just as order-sensitively.",
      },
    },
    "product-matrix": {
      title: "Multiplication as a matrix",
      paragraphs: {
        intro:
          "For a fixed $q_a$ the product $q_a q_b$ depends linearly on the four numbers of $q_b$, so it can be written as a $4\\times 4$ matrix built from $q_a = [s_a, x_a i + y_a j + z_a k]$, times the column $(s_b, x_b, y_b, z_b)$:",
        check:
          "Each row is one component of the product formula written out; the first row, for instance, is $s_a s_b - x_a x_b - y_a y_b - z_a z_b = s_a s_b - \\mathbf{a}\\cdot\\mathbf{b}$. For the worked example:",
        cost: "The matrix form also counts the work: a $4\\times 4$ matrix times a column takes 16 multiplications and 12 additions, and that is the cost of one quaternion product. The name $L(q_a)$, for multiplication by $q_a$ from the *left*, is ours; the slides write the matrix out.",
      },
    },
    addition: {
      title: "Addition, subtraction and scalar multiples",
      paragraphs: {
        sum: "Addition and subtraction work part by part, as for vectors with four components:",
        scalar: "and so does multiplication by a real number $\\lambda$:",
        example: "For the quaternions of the worked example:",
        note: "Unlike the product, these operations are commutative. Scaling will matter later: a quaternion $q$ and any non-zero multiple $\\lambda q$ describe the same rotation, which is why rotations can always use quaternions of norm one.",
      },
    },
    "pure-quaternion": {
      title: "Pure quaternions",
      paragraphs: {
        definition:
          "A quaternion whose scalar part is zero, $s = 0$, is called a **pure quaternion**. Pure quaternions are simply the vectors of $\\mathbb{R}^3$ inside $\\mathbb{H}$: the vector $\\mathbf{p}$ becomes $[0, \\mathbf{p}]$.",
        split:
          "Any non-zero vector is its length times a vector of length one, $\\mathbf{v} = v\\hat{\\mathbf{v}}$ with $v = \\|\\mathbf{v}\\|$ and $\\|\\hat{\\mathbf{v}}\\| = 1$, so every pure quaternion splits the same way:",
        example: "For example, $\\|3i + 4k\\| = 5$, so",
        role: "Pure quaternions will hold the points we rotate. The product of two of them, $[0, \\mathbf{a}][0, \\mathbf{b}] = [-\\mathbf{a}\\cdot\\mathbf{b},\\ \\mathbf{a}\\times\\mathbf{b}]$, is in general *not* pure: a first hint of why rotating a point will take more than a single product.",
      },
    },
    "unit-quaternion": {
      title: "Unit quaternions",
      paragraphs: {
        slides:
          "The lecture calls a quaternion of the form $[0, \\hat{\\mathbf{v}}]$ with $\\|\\hat{\\mathbf{v}}\\| = 1$ a **unit quaternion**:",
        strictly:
          "A gentle remark on the name. Most books call *any* quaternion of norm one, $|q| = 1$, a unit quaternion, whatever its scalar part (the norm comes two sections below). The quaternion $[0, \\hat{\\mathbf{v}}]$ is the special case that is also pure, so strictly it is a *pure unit quaternion*. The difference matters, because the quaternions that rotate space are unit quaternions in the general sense and are almost never pure, for example",
        square:
          "Pure unit quaternions have a property that explains the rotation formula later on. Squaring one with the product formula gives",
        meaning:
          "so every pure unit quaternion is a square root of $-1$, just like $i$. A rotation quaternion $\\cos\\frac12\\theta + \\sin\\frac12\\theta\\,\\hat{\\mathbf{v}}$ therefore looks exactly like the complex number $\\cos\\varphi + i\\sin\\varphi$ of the first section (with $\\varphi = \\frac12\\theta$), the axis $\\hat{\\mathbf{v}}$ playing the role of $i$.",
      },
    },
    conjugate: {
      title: "Conjugate",
      paragraphs: {
        definition:
          "The **conjugate** of the quaternion $q = [s, \\mathbf{v}]$ keeps the scalar and flips the sign of the vector:",
        example: "For the worked example:",
        properties: "Conjugation has two properties:",
        why: "The first holds because the product of $q$ and its conjugate has no vector part left: the two scaled copies of $\\mathbf{v}$ cancel and $\\mathbf{v}\\times\\mathbf{v} = \\mathbf{0}$. The same happens in the other order.",
        order:
          "The second reverses the order of the factors, just as transposing does for matrices, $(AB)^T = B^T A^T$. That is the price of a non-commutative product, and the same rule comes back for the inverse.",
      },
    },
    norm: {
      title: "Norm",
      paragraphs: {
        definition:
          "The **norm** (length) of $q = [s, \\mathbf{v}]$ is the length of its four components, read as a vector of $\\mathbb{R}^4$:",
        properties:
          "The norm has three properties. The previous section already showed the first, $qq^* = |q|^2$; the other two say that norms multiply:",
        example: "In the worked example:",
        why: "The product rule is what makes unit quaternions work for rotations: if $|q_a| = |q_b| = 1$, then $|q_a q_b| = 1$, so combining rotations never leaves the unit quaternions.",
      },
    },
    normalised: {
      title: "Normalised quaternion",
      paragraphs: {
        definition:
          "Dividing a non-zero quaternion by its norm gives a quaternion of norm one, the **normalised quaternion**:",
        example: "For the worked example:",
        practice:
          "In practice this is the quaternion a program stores as an orientation. After many multiplications, rounding errors slowly push $|q|$ away from one, and normalising again costs 4 multiplications, 3 additions, one square root and 4 divisions, much less than repairing a rotation matrix. The zero quaternion has no normalised form.",
      },
    },
    inverse: {
      title: "Inverse",
      paragraphs: {
        definition: "Every non-zero quaternion has an **inverse** $q^{-1}$, with $qq^{-1} = q^{-1}q = 1$:",
        why: "It works because $qq^*$ is the real number $|q|^2$:",
        order:
          "As for the conjugate, the inverse of a product reverses the order, as with socks and shoes: what went on last comes off first.",
        unit: "For a unit quaternion $|q|^2 = 1$, so the inverse is simply the conjugate, with no division at all. That is why rotation code writes $q^*$ where the slides write $q^{-1}$:",
        example: "For $q_a$ of the worked example, $|q_a|^2 = 33$, so",
      },
    },
    rotation: {
      title: "Rotation",
      paragraphs: {
        setup:
          "Now the reason quaternions are taught in a graphics course. Take an axis given by a unit vector $\\hat{\\mathbf{v}}$ and an angle $\\theta$, and build the quaternion",
        point: "Put the point (or vector) $\\mathbf{p}$ to be rotated into a pure quaternion:",
        claim: "If we compute",
        result:
          "we get a pure quaternion again, and its vector $\\mathbf{p}'$ is the vector $\\mathbf{p}$ rotated about the axis $\\hat{\\mathbf{v}}$ by the angle $\\theta$. This is how quaternions perform a **rotation**.",
        direction:
          "Which way does it turn? By the **right-hand rule**: point the thumb of your right hand along $\\hat{\\mathbf{v}}$, and your fingers curl in the direction of a positive angle $\\theta$. Equivalently, looking from the tip of $\\hat{\\mathbf{v}}$ back towards the origin, a positive angle turns counter-clockwise. The simplest check is a quarter turn about $k$ (the $z$ axis), which must take $i$ to $j$ and $j$ to $-i$:",
        sandwich:
          "Why the sandwich $qpq^{-1}$ and not just $qp$? Split $\\mathbf{p}$ into a part along the axis and a part perpendicular to it. The perpendicular part is already turned by multiplying with $q$ from the left, but only by *half* the angle:",
        parallel:
          "The part along the axis, however, gets a non-zero scalar part from $qp$, so the result is no longer a point at all:",
        repair:
          "Multiplying by $q^{-1}$ on the right repairs both: it turns the perpendicular part by the second half of the angle, and it cancels the scalar part that appeared along the axis. That is why the quaternion holds $\\frac12\\theta$ and not $\\theta$: each side of the sandwich contributes half the turn. Altogether the sandwich gives the familiar formula of a rotation about an axis (Rodrigues' formula):",
        remarks:
          "Two more remarks. The sandwich ignores the norm of $q$, since $(\\lambda q)p(\\lambda q)^{-1} = qpq^{-1}$, so any non-zero quaternion describes a rotation, and rotation code normalises it first. And because of the half angle, the angles $\\theta$ and $\\theta + 360^\\circ$ give the quaternions $q$ and $-q$, which describe the same rotation (see *Double cover* below).",
      },
    },
    "inverse-rotation": {
      title: "Rotating back",
      paragraphs: {
        claim:
          "The quaternion $q^{-1}pq$ rotates the other way, by the angle $-\\theta$. The reason: for a unit quaternion the inverse is the conjugate, and flipping the sign of the vector part is the same as flipping the sign of the angle, because cosine is even and sine is odd:",
        undo: "So $q^{-1}pq$ is the sandwich of the rotation by $-\\theta$, and it undoes $qpq^{-1}$:",
        transpose:
          "It is the quaternion counterpart of multiplying by the transpose of a rotation matrix, which is that matrix's inverse.",
      },
    },
    "rotation-matrix": {
      title: "Rotation as a matrix",
      paragraphs: {
        setup:
          "Graphics hardware and most engines work with matrices. Let $q = [s, xi + yj + zk]$ with $|q| = 1$, and $p = [0, x_p i + y_p j + z_p k]$. Writing out both products in $qpq^{-1}$ gives a $4\\times 4$ matrix that leaves the zero scalar part alone and acts on the vector with a $3\\times 3$ block $R$:",
        matrix: "The block",
        columns:
          "is the **rotation matrix** of $q$. Its columns are the images of $i$, $j$ and $k$. For the quarter turn about $k$ from the *Rotation* section, the matrix takes $i$ to $j$ and $j$ to $-i$, as it should:",
        notes:
          "Every entry is built from products of two of $s, x, y, z$, so replacing $q$ by $-q$ changes nothing: $q$ and $-q$ give the same matrix. The formula assumes $|q| = 1$; any other quaternion must be normalised first. Once built, the matrix rotates a point with 9 multiplications and 6 additions, which is why a renderer converts a quaternion to a matrix once and then applies the matrix to thousands of vertices.",
      },
    },
    composition: {
      title: "Composing rotations",
      paragraphs: {
        setup:
          "Suppose we want two rotations one after the other, given by the quaternions $q_1$ and $q_2$. First we rotate with $q_1$:",
        second:
          "and then we rotate the result with $q_2$. Associativity and $(q_2 q_1)^{-1} = q_1^{-1} q_2^{-1}$ from the *Inverse* section give",
        order:
          "So the composition of rotations is a single rotation, by the quaternion $q_2 q_1$. Mind the order: **first $q_1$, then $q_2$ is the product $q_2 q_1$**. The quaternion written next to $p$ acts first, just as with functions, $g(f(x))$, and with matrices, $R_2 R_1 \\mathbf{p}$.",
        example:
          "An example shows that the order really matters. Let $q_1$ be a quarter turn about $i$ (the $x$ axis) and $q_2$ a quarter turn about $j$ (the $y$ axis):",
        result:
          "Both products are turns by $120^\\circ$, but about different axes, along $(1, 1, -1)$ and along $(1, 1, 1)$, and they send $i$ to different places:",
      },
    },
    efficiency: {
      title: "Combine as quaternions, convert once",
      paragraphs: {
        claim:
          "It is tempting to convert each quaternion to a matrix and multiply the matrices. The lecture warns that this is not the most efficient way to combine rotations: it is better to combine them as quaternions and convert the resulting quaternion to a matrix once. Both routes give the same matrix,",
        counts:
          "but they cost different amounts of work. Written out directly, a quaternion product takes 16 multiplications (×) and 12 additions (+), while a product of two $3\\times 3$ matrices takes 27 multiplications and 18 additions:",
        conversion:
          "Converting a quaternion to a matrix costs 3 doublings, 9 multiplications and 12 additions or subtractions, so converting both quaternions before multiplying only adds work. For long chains of rotations, such as the joints of a skeleton or an orientation updated every frame, quaternions also take 4 numbers instead of 9, and they are easier to keep a valid rotation: normalising a quaternion is cheaper than repairing a matrix.",
        caveat:
          "Counting operations is only a model: real speed depends on the processor, the compiler and memory. The figure below measures both routes in your browser.",
      },
    },
    "double-cover": {
      title: "Double cover",
      paragraphs: {
        intro:
          "This section and the next go beyond the lecture. Every rotation has exactly two unit quaternions, $q$ and $-q$. The signs cancel in the sandwich, because $(-q)^{-1} = -q^{-1}$:",
        angle:
          "In terms of axis and angle, $-q$ is the rotation by $\\theta + 360^\\circ$, the same turn, because the half angle changes by $180^\\circ$:",
        turn: "In particular, for a full turn the formula gives not $1$ but $-1$, though both quaternions describe the same rotation, none at all:",
        meaning:
          "Mathematicians say that the unit quaternions cover the rotations twice. In practice: never compare two orientations component by component (check whether $q_a = \\pm q_b$), and when interpolating, pick the sign that gives the shorter way, as in the next section. A curious consequence is the belt trick: a belt twisted by 720°, but not one twisted by 360°, can be untangled without turning its ends. It is the same $-1 \\ne 1$, seen in the physical world.",
      },
    },
    slerp: {
      title: "Smooth interpolation: slerp",
      paragraphs: {
        problem:
          "Animation often needs the orientations between two keyframes $q_a$ and $q_b$. Interpolating Euler angles or matrix entries gives uneven or even invalid motion. Unit quaternions lie on the unit sphere in $\\mathbb{R}^4$, so the natural path is the great-circle arc between them, travelled at constant speed: *spherical linear interpolation*, or **slerp** (Ken Shoemake, 1985).",
        angle:
          "The angle $\\Omega$ between the two quaternions comes from their four-dimensional dot product:",
        formula: "and for $t$ from 0 to 1",
        sign: "If $q_a \\cdot q_b < 0$, first replace $q_b$ by $-q_b$: it is the same rotation (the double cover) and the arc to it is shorter, so the animation takes the short way round. The rotation between the two orientations is by $2\\Omega$, and slerp turns through it at a constant angular speed. Halfway from no rotation to a quarter turn about $k$ lies an eighth of a turn:",
        nlerp:
          "A cheaper approximation, normalised linear interpolation ($(1 - t)\\,q_a + t\\,q_b$ divided by its norm), follows the same path but not at a constant speed; for keyframes close together the difference is small.",
        power:
          "The same path has a shorter formula with powers. For a unit quaternion $q = [\\cos\\tfrac12\\theta, \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}]$ the power $q^t$ is the rotation by $t\\theta$ about the same axis: $t$ of the rotation. Slerp multiplies $q_a$ by $t$ of the rotation $q_a^{-1}q_b$ that takes $q_a$ to $q_b$, since $q_a\\,(q_a^{-1}q_b) = q_b$ (with the sign of $q_b$ chosen as above):",
      },
    },
    euler: {
      title: "Euler angles and gimbal lock",
      paragraphs: {
        intro:
          "This section and the next two go beyond the lecture too. The slerp section mentioned that interpolating Euler angles gives uneven motion; here is what Euler angles are, and why engines store quaternions instead. Euler angles write a rotation as three turns about coordinate axes, in an order named by letters.",
        order:
          "In three.js's naming the order ZYX is the matrix $R_z(\\alpha)R_y(\\beta)R_x(\\gamma)$. Read from the left, it turns by $\\alpha$ about $z$ (yaw), then by $\\beta$ about the new $y$ (pitch), then by $\\gamma$ about the newest $x$ (roll): *intrinsic* turns, each about the axes as the turn before left them. Read from the right, the same product turns about the fixed axes $x$, then $y$, then $z$: *extrinsic* turns, in the opposite order. For the figures' world, with $z$ up, ZYX is the natural order. Its quaternion is the product of the three turns' quaternions, in the same order:",
        lock: "A gimbal builds exactly this product: three nested rings, each turning everything inside it. When the middle angle is $\\pm 90^\\circ$, the inner ring's axis lies along the outer ring's, so only the sum or the difference of the first and third angles matters: one degree of freedom is lost. This is **gimbal lock**. No turn of any ring moves the airplane about the third direction, and converting back to angles has no single answer (by convention the third angle is set to 0).",
        storage:
          "A unit quaternion has no such point: every orientation is a point on the sphere of unit quaternions, and every small turn about any axis is a small step on it. That is why engines store orientations as quaternions, interpolate them with slerp, and offer Euler angles only for a person to edit.",
      },
    },
    forms: {
      title: "One rotation, four forms",
      paragraphs: {
        intro:
          "A rotation can be written in four forms: an axis and an angle, a unit quaternion, a $3 \\times 3$ rotation matrix and three Euler angles. Engines and file formats each use one or more of them, so programmers convert between them all the time. From axis and angle to the quaternion is the lecture's $q = [\\cos\\tfrac12\\theta, \\sin\\tfrac12\\theta\\,\\hat{\\mathbf{v}}]$, and from the quaternion to the matrix is its matrix $R$.",
        back: "The way back, from $R$ to $q$, reads the quaternion off the diagonal of $R$. One plus a signed sum of the diagonal entries gives four times the square of each component:",
        largest:
          "The four add up to 4, so the largest is at least 1. Take the square root of the largest; the other three components are sums or differences of the entries off the diagonal, divided by 4 times it. When the largest is $4s^2$:",
        why: "Why the largest? Near a half turn $s = \\cos\\tfrac12\\theta$ is close to 0, and dividing by a number close to 0 magnifies rounding errors; at exactly 180° the formula above divides 0 by 0. The largest of the four numbers, $4c^2$, is at least 1, so the component $c$ taken from it is at least $\\tfrac12$ and the divisor $4c$ at least 2: the errors stay small. This is Shepperd's method (1978). It gives $q$ or $-q$, the same rotation; the usual choice is $s \\ge 0$.",
        engines:
          "Engines also differ in how they write a quaternion and which way their world faces. three.js, gl-matrix and glTF put the scalar last, $[x, y, z, w]$; the constructors of GLM and Eigen take $w$ first. glTF and Unity fix $y$ as up, and Unity's world is left-handed. The figure writes the rotation out for each of them, converted wherever its world differs from this site's right-handed world with $z$ up.",
      },
    },
    between: {
      title: "Turning one direction into another",
      paragraphs: {
        intro:
          "Programs often need the rotation that turns one direction into another: point a camera at a target, turn a character towards where it walks, stand a model on a slope. For unit vectors $\\mathbf{a}$ and $\\mathbf{b}$ the shortest such rotation turns in their plane, about $\\mathbf{a}\\times\\mathbf{b}$, by the angle between them (three.js calls it setFromUnitVectors):",
        opposite:
          "The angle comes from atan2 rather than from $\\arccos(\\mathbf{a}\\cdot\\mathbf{b})$, which loses its digits near 0° and 180°. When $\\mathbf{b} = -\\mathbf{a}$ the cross product is zero and every axis perpendicular to $\\mathbf{a}$ gives a half turn onto $\\mathbf{b}$. There is no single shortest rotation, so a program has to choose one; code that forgets this case divides by zero.",
      },
    },
  },
  figures: {
    units: {
      title: "Hamilton's multiplication table",
      caption:
        "Row times column: pick a unit on the left and one on top to see their product and the rule it comes from. Compare $ij$ with $ji$.",
    },
    noncommutative: {
      title: "Order matters",
      caption:
        "Apply the same two rotations in both orders and compare where the object ends up. Then choose two rotations about the same axis: now the order makes no difference.",
    },
    product: {
      title: "Quaternion calculator",
      caption:
        "Type two quaternions in the lecture's notation, such as $[2, -2i + 3j - 4k]$, to see $q_a q_b$ and $q_b q_a$, the matrix $L(q_a)$, the sum, the difference and a scalar multiple. Start with the worked example, then swap the factors.",
    },
    properties: {
      title: "Conjugate, norm, inverse",
      caption:
        "Type any quaternion to see $q^*$, $|q|$, $q/|q|$ and $q^{-1}$, and check that $qq^{-1} = 1$. Try the zero quaternion: it has no inverse.",
    },
    rotation: {
      title: "Rotating a vector with $qpq^{-1}$",
      caption:
        "Set the axis $\\hat{\\mathbf{v}}$, the angle $\\theta$ and the vector $\\mathbf{p}$; the figure shows $\\mathbf{p}$, the axis and the rotated vector. Check the right-hand rule with a positive angle, then switch to $q^{-1}pq$ and see the turn reverse.",
    },
    matrix: {
      title: "From quaternion to matrix",
      caption:
        "Change the rotation and watch each entry of $R$ follow the formula; compare the columns of $R$ with where $i$, $j$ and $k$ go.",
    },
    composition: {
      title: "First $q_1$, then $q_2$",
      caption:
        "Choose two rotations and compare applying $q_1$ and then $q_2$ with the single quaternion $q_2 q_1$, and with the wrong order, $q_1 q_2$. The operation counts and a live timing on your device compare combining quaternions with multiplying matrices.",
    },
    slerp: {
      title: "Slerp and the double cover",
      caption:
        "Pick two orientations and move $t$ from 0 to 1 to watch the turn at constant speed. Flip the sign of $q_b$: the rotation stays the same, but without the shorter-arc rule the path would go the long way round.",
    },
    euler: {
      title: "The gimbal",
      caption:
        'Move the three angles and watch each ring turn everything inside it. Set the middle angle to 90° (or −90°): the inner and outer rings line up, and "Try it" shows that their turns now do the same thing. Change the order to see the other five gimbals.',
    },
    interpolation: {
      title: "Angles against slerp",
      caption:
        "The same two orientations, joined two ways: each Euler angle moving at a constant rate (the first view: on the left, or on top on a narrow screen) and slerp (the second). Press Play and compare the dots, one every eighth of the time: the angles bunch up and spread out, slerp's are evenly spaced along one arc.",
    },
    convert: {
      title: "One rotation, four forms",
      caption:
        "Edit any form, axis and angle, quaternion, matrix or Euler angles, and watch the other three follow. Set the middle Euler angle to 90° for gimbal lock, type a matrix that is not a rotation, and copy the rotation for your engine.",
    },
    between: {
      title: "From a to b",
      caption:
        "Drag the tip of b, or type it, and watch the nose turn onto it about a × b. Then point b straight back: a × b vanishes, and the figure shows the axis the module chooses.",
    },
  },
} satisfies LessonText;
