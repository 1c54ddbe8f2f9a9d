/**
 * A small airplane whose orientation reads at a glance: no two of its parts look alike, so
 * every rotation, even a half turn, visibly changes it. The nose points along +x, the tail fin
 * up along +z (the view's up), the left wing along +y and the right wing along −y, each part
 * in its own colour of the Okabe–Ito set and with dark edges, so shape tells the parts apart
 * as well as colour does (the legend names them).
 *
 * `setOrientation(q)` turns it from that rest pose by the project's quaternion q, through
 * ../math/xyzw.ts (three.js stores [x, y, z, w]).
 *
 * The parts never move against each other, so they are drawn as one mesh with a colour per
 * vertex and their edges as one set of lines: two draw calls instead of ten, which the split
 * figures (two airplanes, each drawn in its own half) would pay twice every frame.
 */
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
} from "three";
import type { Bilingual, Lang } from "../i18n/lang";
import type { Quaternion, Vec3 } from "../math/quaternion";
import { toXYZW } from "../math/xyzw";
import type { LegendItem } from "./three/legend";

export const AIRPLANE_COLOURS = {
  body: "#c5ccd3",
  nose: "#e69f00",
  leftWing: "#56b4e9",
  rightWing: "#cc79a7",
  fin: "#f0e442",
} as const;

/** The points the figures follow with trails, in the airplane's own (rest) coordinates. */
export const NOSE_TIP: Vec3 = [1.05, 0, 0];
export const FIN_TIP: Vec3 = [-0.62, 0, 0.62];

const PART_NAMES: Bilingual<Record<keyof typeof AIRPLANE_COLOURS, string>> = {
  en: {
    body: "body",
    nose: "nose (points along +x at rest)",
    leftWing: "left wing",
    rightWing: "right wing",
    fin: "tail fin (up)",
  },
  pl: {
    body: "kadłub",
    nose: "dziób (w spoczynku wzdłuż +x)",
    leftWing: "lewe skrzydło",
    rightWing: "prawe skrzydło",
    fin: "statecznik (w górę)",
  },
};

/** Legend entries for the airplane's parts (the body is plain grey and needs none). */
export function airplaneLegendItems(lang: Lang): LegendItem[] {
  const names = PART_NAMES[lang];
  return (["nose", "leftWing", "rightWing", "fin"] as const).map((part) => ({
    colour: AIRPLANE_COLOURS[part],
    label: names[part],
  }));
}

interface Part {
  geometry: BufferGeometry;
  colour: string;
  /** Where the part's own origin sits in the airplane. */
  at: Vec3;
}

/**
 * The parts as one geometry (positions, normals for the light, a colour per vertex) and their
 * edges (the same 20° crease angle as each part's own EdgesGeometry) as another. Frees the parts.
 */
function mergeParts(parts: readonly Part[]): { surface: BufferGeometry; outline: BufferGeometry } {
  const outlines = parts.map((part) => new EdgesGeometry(part.geometry, 20));
  const total = (counts: number[]): number => counts.reduce((a, b) => a + b, 0);
  const vertices = total(parts.map((part) => part.geometry.attributes.position.count));
  const indices = total(
    parts.map((part) => part.geometry.index?.count ?? part.geometry.attributes.position.count),
  );
  const position = new Float32Array(3 * vertices);
  const normal = new Float32Array(3 * vertices);
  const colour = new Float32Array(3 * vertices);
  const index = new Uint16Array(indices);
  const edges = new Float32Array(3 * total(outlines.map((outline) => outline.attributes.position.count)));
  let vertex = 0;
  let corner = 0;
  let edge = 0;
  parts.forEach(({ geometry, colour: hex, at }, n) => {
    const from = geometry.attributes.position;
    const normals = geometry.attributes.normal;
    const rgb = new Color(hex);
    for (let k = 0; k < from.count; k++) {
      const v = 3 * (vertex + k);
      position.set([from.getX(k) + at[0], from.getY(k) + at[1], from.getZ(k) + at[2]], v);
      normal.set([normals.getX(k), normals.getY(k), normals.getZ(k)], v);
      rgb.toArray(colour, v);
    }
    const own = geometry.index;
    const count = own?.count ?? from.count;
    for (let k = 0; k < count; k++) index[corner + k] = vertex + (own ? own.getX(k) : k);
    const line = outlines[n].attributes.position;
    for (let k = 0; k < line.count; k++) {
      edges.set([line.getX(k) + at[0], line.getY(k) + at[1], line.getZ(k) + at[2]], 3 * (edge + k));
    }
    vertex += from.count;
    corner += count;
    edge += line.count;
    geometry.dispose();
    outlines[n].dispose();
  });
  const surface = new BufferGeometry();
  surface.setAttribute("position", new BufferAttribute(position, 3));
  surface.setAttribute("normal", new BufferAttribute(normal, 3));
  surface.setAttribute("color", new BufferAttribute(colour, 3));
  surface.setIndex(new BufferAttribute(index, 1));
  const outline = new BufferGeometry();
  outline.setAttribute("position", new BufferAttribute(edges, 3));
  return { surface, outline };
}

export class Airplane extends Group {
  private readonly geometries: BufferGeometry[] = [];
  private readonly materials: (MeshLambertMaterial | LineBasicMaterial)[] = [];

  /** `opacity` below 1 draws a faint "ghost", e.g. of the starting orientation. */
  constructor(options: { opacity?: number } = {}) {
    super();
    const opacity = options.opacity ?? 1;
    const edges = new LineBasicMaterial({
      color: "#1b1f24",
      transparent: true,
      opacity: 0.55 * opacity,
      depthWrite: opacity >= 1,
    });
    const material = new MeshLambertMaterial({
      color: "#ffffff",
      vertexColors: true,
      transparent: opacity < 1,
      opacity,
      depthWrite: opacity >= 1,
    });
    // The cone's axis is its local y; turned a quarter turn so that it points along +x.
    const nose = new ConeGeometry(0.17, 0.45, 16);
    nose.rotateZ(-Math.PI / 2);
    const { surface, outline } = mergeParts([
      { geometry: new BoxGeometry(1.3, 0.26, 0.26), colour: AIRPLANE_COLOURS.body, at: [0, 0, 0] },
      { geometry: nose, colour: AIRPLANE_COLOURS.nose, at: [0.875, 0, 0] },
      { geometry: new BoxGeometry(0.42, 0.9, 0.06), colour: AIRPLANE_COLOURS.leftWing, at: [0.05, 0.58, 0] },
      {
        geometry: new BoxGeometry(0.42, 0.9, 0.06),
        colour: AIRPLANE_COLOURS.rightWing,
        at: [0.05, -0.58, 0],
      },
      { geometry: new BoxGeometry(0.3, 0.06, 0.5), colour: AIRPLANE_COLOURS.fin, at: [-0.5, 0, 0.38] },
    ]);
    this.geometries.push(surface, outline);
    this.materials.push(material, edges);
    this.add(new Mesh(surface, material), new LineSegments(outline, edges));
  }

  /** Turns the airplane from its rest pose by q (any non-zero q; three.js wants it unit). */
  setOrientation(q: Quaternion): void {
    const [x, y, z, w] = toXYZW(q.normalize());
    this.quaternion.set(x, y, z, w);
  }

  override dispose(): void {
    for (const geometry of this.geometries) geometry.dispose();
    for (const material of this.materials) material.dispose();
  }
}

/** Soft light from above and the front, so the faces of the boxes shade differently. */
export function airplaneLights(): Group {
  const lights = new Group();
  lights.add(new AmbientLight("#ffffff", 1.6));
  const sun = new DirectionalLight("#ffffff", 2.2);
  sun.position.set(3, 2, 5);
  lights.add(sun);
  return lights;
}
