/** A short name for each figure, for an embed page's title and an iframe's `title`. */
import type { Bilingual } from "../i18n/lang";
import type { SceneId } from "./registry";

export const SCENE_TITLES: Bilingual<Record<SceneId, string>> = {
  pl: {
    units: "Reguły Hamiltona: iloczyny jednostek 1, i, j, k",
    product: "Kalkulator iloczynu kwaternionów",
    properties: "Sprzężenie, norma, normalizacja i odwrotność kwaternionu",
    rotation: "Obrót wektora: q p q⁻¹",
    matrix: "Macierz obrotu z kwaternionu",
    noncommutative: "Mnożenie nie jest przemienne: kolejność obrotów",
    composition: "Złożenie obrotów: q₂ q₁",
    slerp: "Podwójne pokrycie i interpolacja sferyczna (slerp)",
    euler: "Kąty Eulera i blokada przegubu (gimbal lock)",
    interpolation: "Interpolacja kątów Eulera a slerp",
    between: "Obrót jednego kierunku na drugi",
    convert: "Jeden obrót w czterech postaciach: oś i kąt, kwaternion, macierz, kąty Eulera",
  },
  en: {
    units: "Hamilton's rules: products of the units 1, i, j, k",
    product: "Quaternion product calculator",
    properties: "Conjugate, norm, normalised form and inverse of a quaternion",
    rotation: "Rotating a vector: q p q⁻¹",
    matrix: "The rotation matrix of a quaternion",
    noncommutative: "Multiplication is not commutative: the order of rotations",
    composition: "Composing rotations: q₂ q₁",
    slerp: "The double cover and spherical interpolation (slerp)",
    euler: "Euler angles and gimbal lock",
    interpolation: "Interpolating Euler angles against slerp",
    between: "Turning one direction into another",
    convert: "One rotation in four forms: axis and angle, quaternion, matrix, Euler angles",
  },
};
