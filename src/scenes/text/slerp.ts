/** The words of the slerp figure (src/scenes/slerp.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";

/** "qa·(−qb)", not "qa·−qb". */
const dotted = (name: string): string => (name.startsWith("−") ? `(${name})` : name);

export interface Text {
  orientation: string;
  t: string;
  play: string;
  negate: string;
  captions: readonly [string, string];
  towards: (name: string, turn: string) => string;
  describe: (d: {
    qa: string;
    qb: string;
    t: string;
    q: string;
    qRotation: string;
    negated: string | undefined;
    endName: string;
    dot: string;
    towardsNear: boolean;
    nearName: string;
    farName: string;
    shortTurn: string;
    longTurn: string;
  }) => string;
  numbersHeading: string;
  flipNote: (d: { endName: string; nearName: string; dot: string }) => string;
  straightNote: (d: { endName: string; dot: string }) => string;
  doubleCoverNote: string;
  legend: { short: string; long: string; ends: string };
  canvasLabel: string;
}

export const TEXT: Bilingual<Text> = {
  en: {
    orientation: "Orientation",
    t: "t",
    play: "Play from t = 0",
    negate: "Use −qb in place of qb (the same orientation)",
    captions: ["Short arc: slerp(qa, qb, t)", "Long arc, the other way round"],
    towards: (name, turn) => `towards ${name}, ${turn}° in all`,
    describe: (d) =>
      `qa: rotation by ${d.qa}; qb: rotation by ${d.qb}.${d.negated ? ` In place of qb the figure uses −qb = ${d.negated}: every number changes sign, the orientation does not.` : ""} At t = ${d.t}, q(t) = slerp(qa, ${d.endName}, t) = ${d.q}, a rotation by ${d.qRotation}. qa·${dotted(d.endName)} = ${d.dot}, so slerp ${d.towardsNear ? `heads straight for ${d.nearName}` : `heads for ${d.nearName} instead, the same orientation`}: the short arc, turning by ${d.shortTurn}° in all. The long arc, towards ${d.farName}, would turn by ${d.longTurn}°.`,
    numbersHeading: "The numbers",
    flipNote: (d) =>
      `qa·${dotted(d.endName)} = ${d.dot} < 0: the arc to ${d.endName} is the long one, so slerp uses ${d.nearName}, the same orientation, and takes the short arc.`,
    straightNote: (d) =>
      `qa·${dotted(d.endName)} = ${d.dot} ≥ 0: the arc to ${d.endName} is already the short one.`,
    doubleCoverNote:
      "Double cover: q and −q turn every vector alike, because q p q⁻¹ contains q twice. So every orientation has two quaternions, and between two orientations run two arcs.",
    legend: {
      short: "path of the nose tip, short arc (solid)",
      long: "path of the nose tip, long arc (dashed)",
      ends: "where the nose tip is at qa and at qb",
    },
    canvasLabel:
      "Two views of an airplane turning from orientation qa to orientation qb: in the first along the short arc that slerp takes, in the second along the long arc; each with the path of its nose tip.",
  },
  pl: {
    orientation: "Orientacja",
    t: "t",
    play: "Odtwórz od t = 0",
    negate: "Użyj −qb zamiast qb (ta sama orientacja)",
    captions: ["Krótszy łuk: slerp(qa, qb, t)", "Dłuższy łuk, w drugą stronę"],
    towards: (name, turn) => `do ${name}, łącznie ${turn}°`,
    describe: (d) =>
      `qa: obrót o ${d.qa}; qb: obrót o ${d.qb}.${d.negated ? ` Zamiast qb ilustracja używa −qb = ${d.negated}: każda liczba zmienia znak, orientacja pozostaje ta sama.` : ""} Dla t = ${d.t}: q(t) = slerp(qa, ${d.endName}, t) = ${d.q}, czyli obrót o ${d.qRotation}. qa·${dotted(d.endName)} = ${d.dot}, więc slerp ${d.towardsNear ? `zmierza wprost do ${d.nearName}` : `zmierza zamiast tego do ${d.nearName}, tej samej orientacji`}: krótszym łukiem, łącznie obrót o ${d.shortTurn}°. Dłuższy łuk, do ${d.farName}, dałby obrót o ${d.longTurn}°.`,
    numbersHeading: "Liczby",
    flipNote: (d) =>
      `qa·${dotted(d.endName)} = ${d.dot} < 0: łuk do ${d.endName} jest dłuższy, więc slerp używa ${d.nearName}, tej samej orientacji, i idzie krótszym łukiem.`,
    straightNote: (d) => `qa·${dotted(d.endName)} = ${d.dot} ≥ 0: łuk do ${d.endName} jest już krótszy.`,
    doubleCoverNote:
      "Podwójne pokrycie: q i −q obracają każdy wektor tak samo, bo w q p q⁻¹ kwaternion q występuje dwa razy. Każda orientacja ma więc dwa kwaterniony, a między dwiema orientacjami biegną dwa łuki.",
    legend: {
      short: "droga czubka dziobu, krótszy łuk (ciągła)",
      long: "droga czubka dziobu, dłuższy łuk (przerywana)",
      ends: "położenie czubka dziobu w qa i w qb",
    },
    canvasLabel:
      "Dwa widoki samolotu obracającego się od orientacji qa do orientacji qb: w pierwszym krótszym łukiem, którym idzie slerp, w drugim dłuższym łukiem; w każdym z drogą czubka dziobu.",
  },
};
