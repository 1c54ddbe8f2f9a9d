/** The words of the gimbal figure (src/scenes/euler.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

export interface Text {
  canvasLabel: string;
  /** "outer ring, about Z" */
  ring(n: number, axis: string): string;
  legendLost: string;
  /** The colour the outer and inner rings take when their axes coincide. */
  legendLockedRings: string;
  /** The label on the lost axis in the picture. */
  lostLabel: string;
  legendNose: string;
  legendFin: string;
  order: string;
  /** The slider of the n-th angle, about `axis`, turning the n-th ring. */
  angle(n: number, axis: string): string;
  anglesHeading: string;
  numbersHeading: string;
  /** Shown at the lock: which turns now do the same thing. */
  locked(first: string, third: string, lock: "sum" | "difference"): string;
  free: string;
  tryIt: string;
  /** `fin`: the inner ring turns about the nose itself, so the path is the fin's tip. */
  tryDone(first: string, third: string, fin: boolean): string;
  sentence(order: string, angles: string, q: string): string;
  sentenceLocked(first: string, third: string): string;
  intrinsic(order: string, first: string, second: string, third: string): string;
}

const GREEK = ["α", "β", "γ"] as const;
const RING_EN = ["outer", "middle", "inner"] as const;
const RING_PL = ["zewnętrzny", "środkowy", "wewnętrzny"] as const;

export const TEXT: Bilingual<Text> = {
  en: {
    canvasLabel:
      "3D view: the airplane held by three nested rings. The outer ring turns about the first axis of the order, the middle ring about the second, the inner ring about the third; each ring turns everything inside it. The same angles and their quaternion are written out below.",
    ring: (n, axis) => `${RING_EN[n]} ring: ${GREEK[n]} about ${axis}`,
    legendLost: "the lost axis at gimbal lock (dashed)",
    legendLockedRings: "at gimbal lock: the outer and inner ring, on one axis",
    lostLabel: "lost axis",
    legendNose: "the path of the nose",
    legendFin: "the path of the tail fin's tip",
    order: "Order",
    angle: (n, axis) => `${GREEK[n]}: ${RING_EN[n]} ring, about ${axis}`,
    anglesHeading: "The three angles",
    numbersHeading: "The same orientation as a quaternion",
    locked: (first, third, lock) =>
      `Gimbal lock: the middle ring stands at ±90°, so the inner ring's axis now lies along the outer ring's. Turning the outer ring (about ${first}) and turning the inner ring (about ${third}) do the same thing: only ${lock === "sum" ? "α + γ" : "α − γ"} matters. No ring can turn the airplane about the dashed red axis.`,
    free: "The three ring axes point in three different directions: the rings can turn the airplane any way.",
    tryIt: "Try it: turn the outer ring, then the inner ring",
    tryDone: (first, third, fin) =>
      `${fin ? "The inner ring turns about the nose itself, so the nose stays where it is; the tip of the tail fin shows the turns. Both turns moved it" : "Both turns moved the nose"} along the same circle: the turn about ${first} and the turn about ${third} are now turns about one axis.`,
    sentence: (order, angles, q) => `Euler angles ${order} ${angles}: q = ${q}.`,
    sentenceLocked: (first, third) => ` Gimbal lock: the turns about ${first} and ${third} coincide.`,
    intrinsic: (order, first, second, third) =>
      `In the order ${order}: first the outer ring turns about ${first}, then the middle ring about the new ${second}, then the inner ring about the newest ${third}.`,
  },
  pl: {
    canvasLabel:
      "Widok 3D: samolot w trzech zagnieżdżonych pierścieniach. Pierścień zewnętrzny obraca się wokół pierwszej osi kolejności, środkowy wokół drugiej, wewnętrzny wokół trzeciej; każdy pierścień obraca wszystko, co jest w nim. Te same kąty i ich kwaternion są wypisane poniżej.",
    ring: (n, axis) => `pierścień ${RING_PL[n]}: ${GREEK[n]} wokół ${axis}`,
    legendLost: "oś utracona przy blokadzie przegubu (przerywana)",
    legendLockedRings: "przy blokadzie: pierścień zewnętrzny i wewnętrzny na jednej osi",
    lostLabel: "utracona oś",
    legendNose: "droga dziobu",
    legendFin: "droga czubka statecznika",
    order: "Kolejność",
    angle: (n, axis) => `${GREEK[n]}: pierścień ${RING_PL[n]}, wokół ${axis}`,
    anglesHeading: "Trzy kąty",
    numbersHeading: "Ta sama orientacja jako kwaternion",
    locked: (first, third, lock) =>
      `Blokada przegubu (gimbal lock): pierścień środkowy stoi pod kątem ±90°, więc oś pierścienia wewnętrznego leży teraz wzdłuż osi zewnętrznego. Obrót pierścienia zewnętrznego (wokół ${first}) i obrót wewnętrznego (wokół ${third}) dają to samo: liczy się tylko ${lock === "sum" ? "α + γ" : "α − γ"}. Żaden pierścień nie obróci samolotu wokół czerwonej przerywanej osi.`,
    free: "Osie trzech pierścieni wskazują trzy różne kierunki: pierścienie mogą obrócić samolot w dowolny sposób.",
    tryIt: "Wypróbuj: obróć pierścień zewnętrzny, a potem wewnętrzny",
    tryDone: (first, third, fin) =>
      `${fin ? "Pierścień wewnętrzny obraca wokół samego dziobu, więc dziób zostaje na miejscu; obroty widać na czubku statecznika. Oba obroty przesunęły go" : "Oba obroty przesunęły dziób"} po tym samym okręgu: obrót wokół ${first} i obrót wokół ${third} są teraz obrotami wokół jednej osi.`,
    sentence: (order, angles, q) => `Kąty Eulera ${order} ${angles}: q = ${q}.`,
    sentenceLocked: (first, third) => ` Blokada przegubu: obroty wokół ${first} i ${third} pokrywają się.`,
    intrinsic: (order, first, second, third) =>
      `W kolejności ${order}: najpierw pierścień zewnętrzny obraca się wokół ${first}, potem środkowy wokół nowej osi ${second}, potem wewnętrzny wokół najnowszej osi ${third}.`,
  },
};
