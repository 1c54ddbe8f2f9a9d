/** The words of the convert figure (src/scenes/convert.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { Engine } from "../../math/engines";

/** One row of the table of engine conventions. */
export interface EngineConventions {
  /** How the constructor or the array takes the components. */
  order: string;
  /** Handedness and up axis. */
  world: string;
  /** What the library's product of two quaternions means. */
  product: string;
  /** How "first q₁, then q₂" is written. */
  sequence: string;
}

export interface Text {
  canvasLabel: string;
  legendAxis: string;
  formsHeading: string;
  axisAngle: string;
  axis: string;
  angle: string;
  quaternionForm: string;
  quaternion: string;
  matrix: string;
  euler: string;
  /** The label of the n-th Euler angle, about the axis `axis` (a letter). */
  eulerAngle(n: number, axis: string): string;
  normalised(norm: string): string;
  /** Shown when the middle Euler angle is ±90°: which turns now do the same thing. */
  locked(order: string, first: string, third: string, lock: "sum" | "difference"): string;
  numbersHeading: string;
  squaresIntro: string;
  /** Why the largest square is the one to take the root of; `name` is s, x, y or z. */
  largest(name: string, value: string): string;
  signNote: string;
  sentence(angle: string, axis: string, q: string, order: string, euler: string): string;
  copyHeading: string;
  copyIntro: string;
  copy: string;
  /** The name of a line of code that scrolls sideways, for screen readers. */
  lineRegion: string;
  copyFor(engine: string): string;
  copied(engine: string): string;
  copyFailed: string;
  engineNotes: Record<Engine, string>;
  conventionsHeading: string;
  conventionsColumns: [string, string, string, string, string];
  conventions: Record<Engine, EngineConventions>;
}

/** Names of the engines as their users write them; the same in both languages. */
export const ENGINE_NAMES: Record<Engine, string> = {
  three: "three.js",
  "gl-matrix": "gl-matrix",
  gltf: "glTF",
  glm: "GLM",
  eigen: "Eigen",
  unity: "Unity",
  css: "CSS",
};

const GREEK = ["α", "β", "γ"] as const;

export const TEXT: Bilingual<Text> = {
  en: {
    canvasLabel:
      "3D view: the airplane turned by the rotation, its axis drawn dashed through the origin. The same rotation is written below in four forms.",
    legendAxis: "the rotation axis v̂ (dashed)",
    formsHeading: "The four forms: edit any one",
    axisAngle: "Axis and angle",
    axis: "Axis v̂",
    angle: "Angle θ",
    quaternionForm: "Quaternion",
    quaternion: "q, normalised",
    matrix: "Rotation matrix R",
    euler: "Euler angles",
    eulerAngle: (n, axis) => `${GREEK[n]} about ${axis} (°)`,
    normalised: (norm) => `|q| was ${norm}: the figure uses q/|q|, the same rotation.`,
    locked: (order, first, third, lock) =>
      `Gimbal lock: the middle angle is ±90°, so in the order ${order} the turns about ${first} and ${third} are now turns about the same axis. Only ${lock === "sum" ? "their sum" : "their difference"} matters: one degree of freedom is lost, and angles read back from q have no single answer.`,
    numbersHeading: "From the matrix back to the quaternion",
    squaresIntro:
      "Each of 4s², 4x², 4y², 4z² is 1 plus a signed sum of the diagonal of R. They add up to 4, so the largest is at least 1:",
    largest: (name, value) =>
      `The largest is 4${name}² = ${value}: its root is taken, and the other three components come from sums and differences of the off-diagonal entries divided by 4${name}. Dividing by 4${name} ≥ 2 (as the largest, 4${name}², is at least 1) keeps the rounding errors small; the trace alone (4s² = 1 + r₁₁ + r₂₂ + r₃₃) gives s → 0 near 180°, dividing by it magnifies the rounding errors, and at 180° it is 0/0.`,
    signNote: "q and −q are the same rotation (the double cover); the result is given with s ≥ 0.",
    sentence: (angle, axis, q, order, euler) =>
      `A rotation by ${angle}° about ${axis}: q = ${q}; Euler angles in the order ${order}: ${euler}.`,
    copyHeading: "Copy for your engine",
    copyIntro:
      "This site's world is right-handed with z up. Each line builds this rotation in a library or format; glTF and Unity fix a world of their own, so for them the rotation is converted:",
    copy: "Copy",
    lineRegion: "Line of code (scrolls sideways)",
    copyFor: (engine) => `Copy the line for ${engine}`,
    copied: (engine) => `Copied the line for ${engine}.`,
    copyFailed: "The browser did not allow copying: the line is selected, press Ctrl+C (⌘C on a Mac).",
    engineNotes: {
      three:
        "The numbers as they are, for a three.js scene with z up as this site's figures have it (camera.up.set(0, 0, 1)). three.js's default world has y up (Object3D.DEFAULT_UP): there, take the glTF line's four numbers, which make that change of axes.",
      "gl-matrix": "The same numbers, in gl-matrix's order [x, y, z, w].",
      gltf: "glTF is right-handed with +y up: this site's (x, y, z) is glTF's (x, z, −y).",
      glm: "GLM's constructor takes w first.",
      eigen: "Eigen's constructor takes w first (it stores x, y, z, w).",
      unity:
        "Unity is left-handed with +y up: this site's (x, y, z) is Unity's (x, z, y). That swap is a mirror, and a mirror turns every rotation the other way, so x, y and z also change sign.",
      css: "The same numbers, not converted, read in CSS's axes: x right, y down, z toward you. So this site's up axis z becomes the axis toward you, and with y down a positive angle about it turns clockwise on screen.",
    },
    conventionsHeading: "Conventions of the engines",
    conventionsColumns: ["Library", "Components", "World", "a * b in code", "First q₁, then q₂"],
    conventions: {
      three: {
        order: "new Quaternion(x, y, z, w)",
        world: "right-handed, y up by default",
        product: "a.multiply(b) is the Hamilton product ab",
        sequence: "q2.clone().multiply(q1)",
      },
      "gl-matrix": {
        order: "[x, y, z, w]",
        world: "right-handed, no fixed up",
        product: "quat.multiply(out, a, b) is ab",
        sequence: "quat.multiply(out, q2, q1)",
      },
      gltf: {
        order: '"rotation": [x, y, z, w]',
        world: "right-handed, +y up, +z forward",
        product: "— (a file format)",
        sequence: "a parent node's rotation applies after its child's: parent q₂, child q₁",
      },
      glm: {
        order: "glm::quat(w, x, y, z)",
        world: "right-handed by default",
        product: "a * b is ab",
        sequence: "q2 * q1",
      },
      eigen: {
        order: "Quaterniond(w, x, y, z); coeffs() is x, y, z, w",
        world: "right-handed",
        product: "a * b is ab",
        sequence: "q2 * q1",
      },
      unity: {
        order: "new Quaternion(x, y, z, w)",
        world: "left-handed, +y up, +z forward",
        product: "a * b: b first, then a (in the world frame)",
        sequence: "q2 * q1",
      },
      css: {
        order: "rotate3d(x, y, z, angle): an axis and an angle",
        world: "x right, y down, z toward the viewer",
        product: "transform: A B applies B first, then A",
        sequence: "transform: rotate3d(q₂) rotate3d(q₁)",
      },
    },
  },
  pl: {
    canvasLabel:
      "Widok 3D: samolot obrócony tym obrotem, z osią obrotu narysowaną linią przerywaną przez początek układu. Ten sam obrót jest zapisany poniżej w czterech postaciach.",
    legendAxis: "oś obrotu v̂ (przerywana)",
    formsHeading: "Cztery postaci: zmień dowolną",
    axisAngle: "Oś i kąt",
    axis: "Oś v̂",
    angle: "Kąt θ",
    quaternionForm: "Kwaternion",
    quaternion: "q, znormalizowany",
    matrix: "Macierz obrotu R",
    euler: "Kąty Eulera",
    eulerAngle: (n, axis) => `${GREEK[n]} wokół ${axis} (°)`,
    normalised: (norm) => `|q| wynosił ${norm}: ilustracja używa q/|q|, to ten sam obrót.`,
    locked: (order, first, third, lock) =>
      `Blokada przegubu (gimbal lock): środkowy kąt wynosi ±90°, więc w kolejności ${order} obroty wokół ${first} i wokół ${third} są teraz obrotami wokół tej samej osi. Liczy się tylko ${lock === "sum" ? "ich suma" : "ich różnica"}: jeden stopień swobody przepadł, a kąty odczytane z q nie są jednoznaczne.`,
    numbersHeading: "Z macierzy z powrotem do kwaternionu",
    squaresIntro:
      "Każda z liczb 4s², 4x², 4y², 4z² to 1 plus suma wyrazów przekątnej R ze znakami. Razem dają 4, więc największa wynosi co najmniej 1:",
    largest: (name, value) =>
      `Największa jest 4${name}² = ${value}: z niej bierzemy pierwiastek, a pozostałe trzy składowe to sumy i różnice wyrazów spoza przekątnej podzielone przez 4${name}. Dzielenie przez 4${name} ≥ 2 (bo największa, 4${name}², jest co najmniej 1) nie wzmacnia błędów zaokrągleń; sam ślad (4s² = 1 + r₁₁ + r₂₂ + r₃₃) daje s → 0 w pobliżu 180°, dzielenie przez taką liczbę wzmacnia błędy zaokrągleń, a przy 180° dzieli 0 przez 0.`,
    signNote: "q i −q to ten sam obrót (podwójne pokrycie); wynik podajemy z s ≥ 0.",
    sentence: (angle, axis, q, order, euler) =>
      `Obrót o ${angle}° wokół osi ${axis}: q = ${q}; kąty Eulera w kolejności ${order}: ${euler}.`,
    copyHeading: "Skopiuj do swojego silnika",
    copyIntro:
      "Układ współrzędnych tej strony jest prawoskrętny, z osią z w górę. Każdy wiersz tworzy ten obrót w bibliotece lub formacie; glTF i Unity mają własne układy współrzędnych, więc dla nich obrót jest przeliczony:",
    copy: "Kopiuj",
    lineRegion: "Wiersz kodu (przewijany w bok)",
    copyFor: (engine) => `Skopiuj wiersz dla ${engine}`,
    copied: (engine) => `Skopiowano wiersz dla ${engine}.`,
    copyFailed: "Przeglądarka nie pozwoliła skopiować: wiersz jest zaznaczony, naciśnij Ctrl+C (⌘C na Macu).",
    engineNotes: {
      three:
        "Liczby bez zmian, dla sceny three.js z osią z w górę, jak w ilustracjach tej strony (camera.up.set(0, 0, 1)). Domyślny świat three.js ma oś y w górę (Object3D.DEFAULT_UP): tam weź cztery liczby z wiersza glTF, które wykonują tę zamianę osi.",
      "gl-matrix": "Te same liczby, w kolejności gl-matrix [x, y, z, w].",
      gltf: "glTF jest prawoskrętny, z osią +y w górę: (x, y, z) tej strony to (x, z, −y) w glTF.",
      glm: "Konstruktor GLM przyjmuje najpierw w.",
      eigen: "Konstruktor w Eigen przyjmuje najpierw w (przechowuje x, y, z, w).",
      unity:
        "Układ współrzędnych Unity jest lewoskrętny, z osią +y w górę: (x, y, z) tej strony to (x, z, y) w Unity. Taka zamiana to odbicie lustrzane, a odbicie odwraca kierunek każdego obrotu, więc x, y i z zmieniają też znak.",
      css: "Te same liczby, bez przeliczania, czytane w osiach CSS: x w prawo, y w dół, z w stronę patrzącego. Oś z tej strony (w górę) staje się więc osią w stronę patrzącego, a ponieważ y wskazuje w dół, dodatni kąt wokół niej obraca na ekranie zgodnie z ruchem wskazówek zegara.",
    },
    conventionsHeading: "Konwencje silników",
    conventionsColumns: [
      "Biblioteka",
      "Składowe",
      "Układ współrzędnych",
      "a * b w kodzie",
      "Najpierw q₁, potem q₂",
    ],
    conventions: {
      three: {
        order: "new Quaternion(x, y, z, w)",
        world: "prawoskrętny, domyślnie y w górę",
        product: "a.multiply(b) to iloczyn Hamiltona ab",
        sequence: "q2.clone().multiply(q1)",
      },
      "gl-matrix": {
        order: "[x, y, z, w]",
        world: "prawoskrętny, bez ustalonej osi w górę",
        product: "quat.multiply(out, a, b) to ab",
        sequence: "quat.multiply(out, q2, q1)",
      },
      gltf: {
        order: '"rotation": [x, y, z, w]',
        world: "prawoskrętny, +y w górę, +z do przodu",
        product: "— (format pliku)",
        sequence: "obrót węzła nadrzędnego działa po obrocie podrzędnego: nadrzędny q₂, podrzędny q₁",
      },
      glm: {
        order: "glm::quat(w, x, y, z)",
        world: "domyślnie prawoskrętny",
        product: "a * b to ab",
        sequence: "q2 * q1",
      },
      eigen: {
        order: "Quaterniond(w, x, y, z); coeffs() to x, y, z, w",
        world: "prawoskrętny",
        product: "a * b to ab",
        sequence: "q2 * q1",
      },
      unity: {
        order: "new Quaternion(x, y, z, w)",
        world: "lewoskrętny, +y w górę, +z do przodu",
        product: "a * b: najpierw b, potem a (w układzie świata)",
        sequence: "q2 * q1",
      },
      css: {
        order: "rotate3d(x, y, z, kąt): oś i kąt",
        world: "x w prawo, y w dół, z w stronę patrzącego",
        product: "transform: A B stosuje najpierw B, potem A",
        sequence: "transform: rotate3d(q₂) rotate3d(q₁)",
      },
    },
  },
};
