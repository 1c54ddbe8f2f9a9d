/** The words of the composition figure (src/scenes/composition.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { CompositionCosts } from "../composition-counts";

export interface Text {
  rotation: string;
  vector: string;
  play: string;
  describe: (parts: {
    p: string;
    q1: string;
    q2: string;
    afterFirst: string;
    stepwise: string;
    q2q1: string;
    combined: string;
    single: string;
    agree: boolean;
    wrong: string;
    wrongDiffers: boolean;
  }) => string;
  zeroVector: string;
  numbersHeading: string;
  agree: (difference: string) => string;
  agreeExactly: string;
  disagree: (difference: string) => string;
  combined: (rotation: string) => string;
  costHeading: string;
  costIntro: string;
  costColumns: readonly [string, string, string, string];
  /** Column names short enough for a phone: the symbols the note explains. */
  costSymbols: readonly [string, string, string];
  costRows: Record<keyof CompositionCosts, string>;
  costNote: string;
  timingHeading: string;
  timingIntro: (compositions: string) => string;
  measure: string;
  measuring: (percent: string) => string;
  timingResult: (r: {
    quaternion: string;
    matrix: string;
    ratio: string;
    compositions: string;
    rounds: string;
    difference: string;
    agree: boolean;
  }) => string;
  tooFast: string;
  legend: {
    p: string;
    first: string;
    second: string;
    single: string;
    afterFirst: string;
    wrong: string;
    axes: string;
  };
  canvasLabel: string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    rotation: "Rotation",
    vector: "Vector p",
    play: "Play",
    describe: (d) =>
      `p = ${d.p}. First q₁: rotation by ${d.q1}, then q₂: rotation by ${d.q2}. Step by step, q₁ takes p to ${d.afterFirst} and q₂ takes that to ${d.stepwise}. In one step, q₂q₁ = ${d.q2q1}, ${d.combined}, takes p to ${d.single}: ${d.agree ? "the same vector" : "a different vector, which should never happen"}. The other order, q₁q₂, takes p to ${d.wrong}${d.wrongDiffers ? ", a different vector: the order matters" : ", the same vector: these two rotations commute"}.`,
    zeroVector: "p is the zero vector, which every rotation leaves where it is.",
    numbersHeading: "Two rotations in turn, and one composed rotation",
    agree: (d) => `The same vector both ways (largest difference ${d}, rounding only).`,
    agreeExactly: "Exactly the same vector both ways.",
    disagree: (d) => `The two ways differ by ${d}: this is a bug, please report it.`,
    combined: (r) => `one rotation by ${r}`,
    costHeading: "What composing costs",
    costIntro:
      "The lecture: converting the quaternions to matrices and multiplying the matrices is not the most efficient way to combine rotations; better combine them as quaternions and convert the result to a matrix once.",
    costColumns: ["Operation", "Multiplications", "Additions", "Doublings"],
    costSymbols: ["×", "+", "2·"],
    costRows: {
      quaternionProduct: "Quaternion product q₂q₁",
      matrixProduct: "3×3 matrix product R₂R₁",
      toMatrix: "Quaternion to rotation matrix",
      viaQuaternions: "Two rotations to one matrix, as quaternions: q₂q₁, then one conversion",
      viaMatrices: "Two rotations to one matrix, as matrices: two conversions, then R₂R₁",
    },
    costNote:
      "× multiplications, + additions (subtractions count as additions), 2· doublings. Counted by running each formula on numbers that count every operation they take part in, not copied from a book.",
    timingHeading: "Measured in this browser",
    timingIntro: (n) =>
      `The measurement chains ${n} random rotations each way: as quaternions (Hamilton's product, computed in place without new objects) and as 3×3 matrices (a plain matrix product), in small interleaved rounds so the page stays responsive. Times follow the counts only roughly: a processor overlaps independent operations, and loads, stores and the loop cost time too.`,
    measure: "Measure",
    measuring: (percent) => `Measuring… ${percent} done.`,
    timingResult: (r) =>
      `Quaternions: ${r.quaternion} ns per composition. 3×3 matrices: ${r.matrix} ns per composition. The matrices took ${r.ratio}× as long. ${r.compositions} compositions each way in ${r.rounds} interleaved rounds, medians over the rounds; ${r.agree ? `both chains reached the same rotation (largest difference ${r.difference}).` : `the chains differ by ${r.difference}, so the figures are not comparable.`} Figures vary between runs and machines; the ratio is the point.`,
    tooFast: "The browser's clock was too coarse to time this; try again.",
    legend: {
      p: "p",
      afterFirst: "p₁ = q₁ p q₁⁻¹",
      first: "turn by q₁",
      second: "then by q₂, ending at p₂",
      single: "one turn by q₂q₁, ending at p′ (faint, wide)",
      wrong: "p″ = (q₁q₂) p (q₁q₂)⁻¹, the wrong order (grey)",
      axes: "rotation axes (dashed)",
    },
    canvasLabel:
      "The vector p turned first by q₁ and then by q₂ along two arcs, and turned once by q₂q₁ along one arc, ending at the same vector.",
  },
  pl: {
    rotation: "Obrót",
    vector: "Wektor p",
    play: "Odtwórz",
    describe: (d) =>
      `p = ${d.p}. Najpierw q₁: obrót o ${d.q1}, potem q₂: obrót o ${d.q2}. Krok po kroku: q₁ przenosi p na ${d.afterFirst}, a q₂ przenosi ten wektor na ${d.stepwise}. Jednym obrotem: q₂q₁ = ${d.q2q1}, ${d.combined}, przenosi p na ${d.single}: ${d.agree ? "ten sam wektor" : "inny wektor, co nie powinno się nigdy zdarzyć"}. Odwrotna kolejność, q₁q₂, przenosi p na ${d.wrong}${d.wrongDiffers ? ", inny wektor: kolejność ma znaczenie" : ", ten sam wektor: te dwa obroty są przemienne"}.`,
    zeroVector: "p jest wektorem zerowym, którego żaden obrót nie przesuwa.",
    numbersHeading: "Dwa obroty po kolei i jeden obrót złożony",
    agree: (d) => `Oba sposoby dają ten sam wektor (największa różnica ${d}, to tylko zaokrąglenia).`,
    agreeExactly: "Oba sposoby dają dokładnie ten sam wektor.",
    disagree: (d) => `Oba sposoby różnią się o ${d}: to błąd, prosimy o zgłoszenie.`,
    combined: (r) => `czyli jeden obrót o ${r}`,
    costHeading: "Ile kosztuje złożenie obrotów",
    costIntro:
      "Z wykładu: przekonwertowanie kwaternionów na macierze i wymnożenie macierzy nie jest najbardziej efektywnym sposobem składania obrotów; lepiej składać je jako kwaterniony, a otrzymany kwaternion przekonwertować na macierz raz.",
    costColumns: ["Działanie", "Mnożenia", "Dodawania", "Podwojenia"],
    costSymbols: ["×", "+", "2·"],
    costRows: {
      quaternionProduct: "Iloczyn kwaternionów q₂q₁",
      matrixProduct: "Iloczyn macierzy 3×3 R₂R₁",
      toMatrix: "Kwaternion na macierz obrotu",
      viaQuaternions: "Dwa obroty w jedną macierz przez kwaterniony: q₂q₁, potem jedna konwersja",
      viaMatrices: "Dwa obroty w jedną macierz przez macierze: dwie konwersje, potem R₂R₁",
    },
    costNote:
      "× mnożenia, + dodawania (odejmowania liczą się jako dodawania), 2· podwojenia. Policzone przez wykonanie każdego wzoru na liczbach, które zliczają każde działanie, w którym biorą udział, a nie przepisane z książki.",
    timingHeading: "Zmierzone w tej przeglądarce",
    timingIntro: (n) =>
      `Pomiar składa ${n} losowych obrotów na dwa sposoby: jako kwaterniony (iloczyn Hamiltona liczony w miejscu, bez tworzenia nowych obiektów) i jako macierze 3×3 (zwykły iloczyn macierzy), w małych przeplatanych rundach, żeby strona nie przestała odpowiadać. Czas tylko z grubsza odpowiada liczbie działań: procesor wykonuje niezależne działania równocześnie, a odczyty, zapisy i sama pętla też zajmują czas.`,
    measure: "Zmierz",
    measuring: (percent) => `Trwa pomiar… ukończono ${percent}.`,
    timingResult: (r) =>
      `Kwaterniony: ${r.quaternion} ns na złożenie. Macierze 3×3: ${r.matrix} ns na złożenie. Macierze zajęły ${r.ratio} raza więcej czasu. ${r.compositions} złożeń każdym sposobem w ${r.rounds} przeplatanych rundach, mediany z rund; ${r.agree ? `oba łańcuchy doszły do tego samego obrotu (największa różnica ${r.difference}).` : `łańcuchy różnią się o ${r.difference}, więc wyników nie da się porównać.`} Wyniki zmieniają się między pomiarami i komputerami; liczy się stosunek.`,
    tooFast: "Zegar przeglądarki był zbyt mało dokładny, by to zmierzyć; spróbuj ponownie.",
    legend: {
      p: "p",
      afterFirst: "p₁ = q₁ p q₁⁻¹",
      first: "obrót kwaternionem q₁",
      second: "potem kwaternionem q₂, do p₂",
      single: "jeden obrót kwaternionem q₂q₁, do p′ (blady, szeroki)",
      wrong: "p″ = (q₁q₂) p (q₁q₂)⁻¹, odwrotna kolejność (szary)",
      axes: "osie obrotów (przerywane)",
    },
    canvasLabel:
      "Wektor p obrócony najpierw przez q₁, potem przez q₂ wzdłuż dwóch łuków, oraz obrócony raz przez q₂q₁ wzdłuż jednego łuku; oba kończą w tym samym wektorze.",
  },
};
