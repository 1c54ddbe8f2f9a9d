/** The words of the units figure (src/scenes/units.ts), in each language. */
import type { Bilingual } from "../../i18n/lang";
import type { Reason, Unit } from "../units";

export interface UnitsText {
  left: string;
  right: string;
  tableCaption: string;
  tableHint: string;
  corner: string;
  cell: (a: Unit, b: Unit, product: string) => string;
  reason: Record<Reason, (a: Unit, b: Unit, product: string) => string>;
  swapped: (same: boolean) => string;
  asQuaternions: string;
  formulasLabel: string;
  cycleLabel: string;
  cycleRule: string;
  rulesHeading: string;
  rulesLabel: string;
  badUnit: (which: string, value: string, kept: Unit) => string;
  /** `product`: the cell's words for the chosen pair ("i times j equals k"). */
  readout: (product: string, reason: string, swapped: string) => string;
}

export const TEXT: Bilingual<UnitsText> = {
  pl: {
    left: "Lewy czynnik a (wiersz)",
    right: "Prawy czynnik b (kolumna)",
    tableCaption: "Tabliczka mnożenia jednostek: wiersz to lewy czynnik, kolumna to prawy czynnik.",
    tableHint: "Można też wybrać komórkę tabeli (strzałki przechodzą między komórkami).",
    corner: "ab",
    cell: (a, b, p) => `${a} razy ${b} równa się ${p}`,
    reason: {
      one: () => "Mnożenie przez 1 niczego nie zmienia.",
      square: (a) => `Kwadrat każdej jednostki urojonej to −1: ${a}² = −1.`,
      along: (a, b, p) =>
        `Krok ${a} → ${b} idzie zgodnie z cyklem i → j → k → i, więc wynikiem jest trzecia jednostka ze znakiem plus: +${p}.`,
      against: (a, b, p) =>
        `Krok ${a} → ${b} idzie przeciwnie do cyklu i → j → k → i, więc wynikiem jest trzecia jednostka ze znakiem minus: ${p}.`,
    },
    swapped: (same) =>
      same
        ? "W odwrotnej kolejności wynik jest ten sam:"
        : "W odwrotnej kolejności znak się zmienia, bo mnożenie nie jest przemienne:",
    asQuaternions: "To samo w postaci [s, v]:",
    formulasLabel: "Iloczyn wybranych jednostek",
    cycleLabel: "Cykl i → j → k → i; zaznaczono krok od a do b.",
    cycleRule: "Zgodnie ze strzałkami: znak +, przeciwnie: znak −.",
    rulesHeading: "Reguły Hamiltona, policzone krok po kroku",
    rulesLabel: "Obliczenie i² = j² = k² = ijk = −1",
    badUnit: (which, value, kept) =>
      `„${value}” nie jest jednostką: ${which} może być 1, i, j lub k. Zostaje ${which} = ${kept}.`,
    readout: (product, reason, swapped) => `${product}. ${reason} ${swapped}`,
  },
  en: {
    left: "Left factor a (row)",
    right: "Right factor b (column)",
    tableCaption:
      "Multiplication table of the units: the row is the left factor, the column the right factor.",
    tableHint: "You can also pick a cell of the table (the arrow keys move between cells).",
    corner: "ab",
    cell: (a, b, p) => `${a} times ${b} equals ${p}`,
    reason: {
      one: () => "Multiplying by 1 changes nothing.",
      square: (a) => `The square of every imaginary unit is −1: ${a}² = −1.`,
      along: (a, b, p) =>
        `The step ${a} → ${b} goes along the cycle i → j → k → i, so the result is the third unit with a plus sign: +${p}.`,
      against: (a, b, p) =>
        `The step ${a} → ${b} goes against the cycle i → j → k → i, so the result is the third unit with a minus sign: ${p}.`,
    },
    swapped: (same) =>
      same
        ? "In the other order the result is the same:"
        : "In the other order the sign flips, because multiplication is not commutative:",
    asQuaternions: "The same in the [s, v] form:",
    formulasLabel: "The product of the chosen units",
    cycleLabel: "The cycle i → j → k → i, with the step from a to b marked.",
    cycleRule: "Along the arrows: sign +; against them: sign −.",
    rulesHeading: "Hamilton's rules, computed step by step",
    rulesLabel: "Working out i² = j² = k² = ijk = −1",
    badUnit: (which, value, kept) =>
      `“${value}” is not a unit: ${which} can be 1, i, j or k. Keeping ${which} = ${kept}.`,
    readout: (product, reason, swapped) => `${product}. ${reason} ${swapped}`,
  },
};
