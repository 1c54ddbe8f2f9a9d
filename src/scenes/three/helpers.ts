/**
 * The pieces every 3D figure draws: an arrow for a vector (with a label), the labelled axes,
 * a thin polyline, and a trail that grows along a path. Vectors come in as the project's
 * `Vec3` tuples; three.js math is used only to place meshes.
 *
 * Each helper is an Object3D with `dispose()`; add it with `view.add(helper)` so the view's
 * resource tracker frees it with the figure.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
} from "three";
import type { Vec3 } from "../../math/vec3";
import { PALETTE } from "../palette";
import { DEFAULT_WORLD_PER_PIXEL, Label, type PixelSized } from "./labels";

const UP = new Vector3(0, 1, 0);
const direction = new Vector3();

function basicMaterial(colour: string, opacity: number): MeshBasicMaterial {
  return new MeshBasicMaterial({
    color: colour,
    transparent: opacity < 1,
    opacity,
    // Faint objects must not hide what is behind them.
    depthWrite: opacity >= 1,
  });
}

export interface ArrowOptions {
  colour: string;
  /** Text at the tip, e.g. "p" or "q p q⁻¹". Omit for an unlabelled arrow. */
  label?: string;
  /** 0..1; "before" states are drawn faint. */
  opacity?: number;
  /** Shaft radius in world units; never thinner on screen than about 2.5 CSS pixels. */
  radius?: number;
  headLength?: number;
  /** Label height in CSS pixels. */
  labelPixels?: number;
  /** Default: "outline" for faint arrows (readable text on a pale object), else "solid". */
  labelStyle?: "solid" | "outline";
}

/**
 * Shafts and trails are triangular prisms, not round tubes: their material is unlit, so on
 * screen either is a flat band a few pixels wide. A prism of circumradius R looks 1.5 R to
 * √3 R wide, depending on how it is turned; at R = 1.24 r that is 2r within ±7 %, as wide as
 * a cylinder of radius r (a 12-sided one: 1.93 r to 2 r).
 *
 * Why: a rasteriser pays for every scanline each triangle spans, and a long shaft is all long
 * thin triangles: a 12-sided cylinder turns about six of its sides (twelve triangles) to the
 * camera, a prism one or two. On SwiftShader (WebGL on the CPU) the split figures' 12-sided
 * axes, drawn twice a frame, cost 3.5 of slerp's 25.5 ms of CPU per frame; as prisms, 1.5
 * (bench/page). Both are built by `tubeGeometry`.
 */
export const THIN_SIDES = 3;
export const THIN_CIRCUMRADIUS = 1.24;

/** The thinnest a shaft may look, in CSS pixels of radius, however small the figure. */
const MIN_RADIUS_PIXELS = 1.25;
/** Gap between an arrow's tip and the edge of its label, in CSS pixels. */
const LABEL_GAP_PIXELS = 5;
const DEFAULT_HEAD_LENGTH = 0.16;

/**
 * An arrow's triangles at unit size: a prism shaft (THIN_SIDES) and a 20-sided cone head, each
 * running along local +y from 0 to 1, under one index, so that a whole arrow (or all three
 * axes) is one mesh and one draw call. The split figures pay every draw call twice a frame.
 */
interface ArrowTemplate {
  readonly positions: Float32Array;
  /** The shaft's vertices come first; from this one on they are the head's. */
  readonly headStart: number;
  readonly index: Uint16Array;
}

function arrowTemplate(radius: number): ArrowTemplate {
  // A trail's prism from 0 to 1 along +y. Open-ended: one end is inside the head, the other
  // too thin to see into.
  const shaft = tubeGeometry(
    [
      [0, 0, 0],
      [0, 1, 0],
    ],
    radius * THIN_CIRCUMRADIUS,
  );
  if (!shaft) throw new Error("arrowTemplate: no shaft");
  const head = new ConeGeometry(radius * 2.8, 1, 20).translate(0, 0.5, 0);
  const headStart = shaft.attributes.position.count;
  const positions = new Float32Array([...shaft.attributes.position.array, ...head.attributes.position.array]);
  const index = Uint16Array.from([
    ...(shaft.index?.array ?? []),
    ...(head.index?.array ?? []).map((vertex) => vertex + headStart),
  ]);
  shaft.dispose();
  head.dispose();
  return { positions, headStart, index };
}

/** How wide (times the template) and how long a head an arrow of `length` is drawn with. */
function arrowSize(
  length: number,
  radius: number,
  headLength: number,
  worldPerPixel: number,
): { thickness: number; head: number } {
  const thickness = Math.max(1, (MIN_RADIUS_PIXELS * worldPerPixel) / radius);
  return { thickness, head: Math.min(headLength * Math.min(thickness, 2), length * 0.5) };
}

const vertex = new Vector3();

/**
 * Writes the template, shaped as an arrow from the origin `length` long along +y (or along
 * `turn` applied to +y) with a head `head` long, into `out` from vertex `first` on.
 */
function shapeArrow(
  template: ArrowTemplate,
  out: Float32Array,
  first: number,
  size: { length: number; head: number; thickness: number },
  turn?: Quaternion,
): void {
  const source = template.positions;
  const shaft = size.length - size.head;
  for (let n = 0; n < source.length / 3; n++) {
    const y = source[3 * n + 1];
    vertex.set(
      source[3 * n] * size.thickness,
      n < template.headStart ? y * shaft : shaft + y * size.head,
      source[3 * n + 2] * size.thickness,
    );
    if (turn) vertex.applyQuaternion(turn);
    vertex.toArray(out, 3 * (first + n));
  }
}

/** The label beyond an arrow's tip: outlined for faint arrows, so it stays readable. */
function arrowLabel(
  text: string,
  colour: string,
  opacity: number,
  pixelHeight?: number,
  style: "solid" | "outline" = opacity < 1 ? "outline" : "solid",
): Label {
  return new Label(text, {
    colour,
    // An outlined label is the faint cue itself; its text stays at full strength.
    opacity: style === "outline" ? 1 : opacity,
    pixelHeight,
    style,
  });
}

/** How far beyond the tip a label's centre sits: half its larger side, so the pill never covers the head. */
function labelOffset(label: Label, worldPerPixel: number): number {
  const [width, height] = label.pixelSize;
  return (Math.max(width, height) / 2 + LABEL_GAP_PIXELS) * worldPerPixel;
}

/**
 * A vector as an arrow: a cylinder shaft and a cone head (WebGL lines are 1 pixel wide on most
 * devices, too thin to see on a phone), in one mesh, with its label beyond the tip.
 */
export class Arrow extends Group implements PixelSized {
  readonly label: Label | undefined;
  private readonly body: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly template: ArrowTemplate;
  private readonly headLength: number;
  private readonly radius: number;
  private tip: Vec3 = [0, 0, 0];
  private length = 0;
  private worldPerPixel = DEFAULT_WORLD_PER_PIXEL;
  /** The size the geometry has now: rewritten only when it changes, not when the arrow turns. */
  private shaped = { length: 0, head: 0, thickness: 0 };

  constructor(options: ArrowOptions) {
    super();
    const opacity = options.opacity ?? 1;
    this.radius = options.radius ?? 0.025;
    this.headLength = options.headLength ?? DEFAULT_HEAD_LENGTH;
    this.template = arrowTemplate(this.radius);
    const geometry = new BufferGeometry();
    geometry.setAttribute(
      "position",
      new BufferAttribute(new Float32Array(this.template.positions.length), 3),
    );
    geometry.setIndex(new BufferAttribute(this.template.index, 1));
    this.body = new Mesh(geometry, basicMaterial(options.colour, opacity));
    this.add(this.body);
    if (options.label !== undefined) {
      this.label = arrowLabel(
        options.label,
        options.colour,
        opacity,
        options.labelPixels,
        options.labelStyle,
      );
      this.add(this.label);
    }
    this.setVector([1, 0, 0]);
  }

  /** Points the arrow from `origin` (default the origin) along `v`. */
  setVector(v: Vec3, origin: Vec3 = [0, 0, 0]): void {
    this.position.set(origin[0], origin[1], origin[2]);
    direction.set(v[0], v[1], v[2]);
    const length = direction.length();
    const visible = length > 1e-9;
    this.body.visible = visible;
    this.tip = [origin[0] + v[0], origin[1] + v[1], origin[2] + v[2]];
    this.length = visible ? length : 0;
    if (visible) this.quaternion.setFromUnitVectors(UP, direction.divideScalar(length));
    else this.quaternion.identity();
    this.layout();
  }

  setPixelScale(worldPerPixel: number): void {
    this.worldPerPixel = worldPerPixel;
    this.label?.setPixelScale(worldPerPixel);
    this.layout();
  }

  private layout(): void {
    const length = this.length;
    const size = { length, ...arrowSize(length, this.radius, this.headLength, this.worldPerPixel) };
    const shaped = this.shaped;
    if (
      length > 0 &&
      (size.length !== shaped.length || size.head !== shaped.head || size.thickness !== shaped.thickness)
    ) {
      const geometry = this.body.geometry;
      const positions = geometry.attributes.position as BufferAttribute;
      shapeArrow(this.template, positions.array as Float32Array, 0, size);
      positions.needsUpdate = true;
      geometry.computeBoundingSphere();
      this.shaped = size;
    }
    if (this.label) this.label.position.set(0, length + labelOffset(this.label, this.worldPerPixel), 0);
  }

  /** Where the tip is now, in the parent's coordinates. */
  get tipPosition(): Vec3 {
    return this.tip;
  }

  override dispose(): void {
    super.dispose();
    this.body.geometry.dispose();
    this.body.material.dispose();
    this.label?.dispose();
  }
}

export interface AxesOptions {
  /** Length of each positive half-axis. */
  length?: number;
  /** Draw the negative halves as faint dashed lines, so the origin reads as a centre. */
  negative?: boolean;
  /** Axis labels; x, y, z unless told otherwise. */
  labels?: readonly [string, string, string];
  opacity?: number;
  radius?: number;
}

/** The colours of x, y and z in the theme shown now, for figures that colour other things the same way. */
export function axisColours(): readonly [string, string, string] {
  return [PALETTE.axisX, PALETTE.axisY, PALETTE.axisZ];
}

/** The turn from an arrow's own +y onto each of x, y and z, as Arrow.setVector makes it. */
const AXIS_TURNS = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
].map(([x, y, z]) => new Quaternion().setFromUnitVectors(UP, new Vector3(x, y, z)));

/** The point `at` along coordinate axis n (0: x, 1: y, 2: z). */
function alongAxis(n: number, at: number): Vec3 {
  return [n === 0 ? at : 0, n === 1 ? at : 0, n === 2 ? at : 0];
}

/** The dashes of dashed lines, in world units. */
const DASHES = { dashSize: 0.08, gapSize: 0.06 } as const;

/**
 * Right-handed axes x, y, z as labelled arrows in the palette's axis colours. They look like
 * three Arrows and three dashed Polylines, but never move, so the arrows are one mesh with a
 * colour per vertex and the negative halves one set of dashed lines: two draw calls (and a
 * label each) instead of nine, in every figure.
 */
export class Axes extends Group implements PixelSized {
  /** The labels of x, y and z, in order. */
  readonly labels: readonly [Label, Label, Label];
  /** The tips of the positive half-axes, in the parent's coordinates. */
  readonly tipPositions: readonly [Vec3, Vec3, Vec3];
  private readonly body: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly negatives: LineSegments<BufferGeometry, LineDashedMaterial> | undefined;
  private readonly template: ArrowTemplate;
  private readonly length: number;
  private readonly radius: number;
  private shaped = { head: 0, thickness: 0 };

  constructor(options: AxesOptions = {}) {
    super();
    const length = options.length ?? 1.5;
    const names = options.labels ?? (["x", "y", "z"] as const);
    const opacity = options.opacity ?? 1;
    this.length = length;
    this.radius = options.radius ?? 0.014;
    this.template = arrowTemplate(this.radius);
    const perArrow = this.template.positions.length / 3;
    const colours = axisColours().map((colour) => new Color(colour));
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(new Float32Array(3 * 3 * perArrow), 3));
    const colour = new Float32Array(3 * 3 * perArrow);
    for (let n = 0; n < 3 * perArrow; n++) colours[Math.floor(n / perArrow)].toArray(colour, 3 * n);
    geometry.setAttribute("color", new BufferAttribute(colour, 3));
    const index = this.template.index;
    geometry.setIndex(
      new BufferAttribute(
        Uint16Array.from(
          { length: 3 * index.length },
          (_, n) => index[n % index.length] + Math.floor(n / index.length) * perArrow,
        ),
        1,
      ),
    );
    const material = basicMaterial("#ffffff", opacity);
    material.vertexColors = true;
    this.body = new Mesh(geometry, material);
    this.add(this.body);
    this.tipPositions = [alongAxis(0, length), alongAxis(1, length), alongAxis(2, length)];
    const labels = axisColours().map((colour, n) => arrowLabel(names[n], colour, opacity));
    this.labels = [labels[0], labels[1], labels[2]];
    this.add(...labels);
    if (options.negative ?? true) {
      const lines = new BufferGeometry();
      lines.setAttribute(
        "position",
        new BufferAttribute(
          new Float32Array([0, 1, 2].flatMap((n) => [0, 0, 0, ...alongAxis(n, -length)])),
          3,
        ),
      );
      lines.setAttribute(
        "color",
        new BufferAttribute(new Float32Array(colours.flatMap((c) => [c.r, c.g, c.b, c.r, c.g, c.b])), 3),
      );
      const dashed = new LineDashedMaterial({
        color: "#ffffff",
        vertexColors: true,
        transparent: true,
        opacity: 0.45 * opacity,
        depthWrite: false,
        ...DASHES,
      });
      // Dashes counted from the origin on each half-axis, as on three separate lines (three's
      // computeLineDistances would carry the distance on from one segment to the next).
      lines.setAttribute(
        "lineDistance",
        new BufferAttribute(new Float32Array([0, length, 0, length, 0, length]), 1),
      );
      this.negatives = new LineSegments(lines, dashed);
      this.add(this.negatives);
    }
    this.setPixelScale(DEFAULT_WORLD_PER_PIXEL);
  }

  setPixelScale(worldPerPixel: number): void {
    const size = arrowSize(this.length, this.radius, DEFAULT_HEAD_LENGTH, worldPerPixel);
    if (size.head !== this.shaped.head || size.thickness !== this.shaped.thickness) {
      const geometry = this.body.geometry;
      const positions = geometry.attributes.position as BufferAttribute;
      const perArrow = this.template.positions.length / 3;
      AXIS_TURNS.forEach((turn, n) => {
        shapeArrow(
          this.template,
          positions.array as Float32Array,
          n * perArrow,
          { length: this.length, ...size },
          turn,
        );
      });
      positions.needsUpdate = true;
      geometry.computeBoundingSphere();
      this.shaped = size;
    }
    this.labels.forEach((label, n) => {
      label.setPixelScale(worldPerPixel);
      label.position.set(...alongAxis(n, this.length + labelOffset(label, worldPerPixel)));
    });
  }

  override dispose(): void {
    super.dispose();
    this.body.geometry.dispose();
    this.body.material.dispose();
    this.negatives?.geometry.dispose();
    this.negatives?.material.dispose();
    for (const label of this.labels) label.dispose();
  }
}

export interface PolylineOptions {
  colour: string;
  opacity?: number;
  /** Dashed, so the line differs from solid ones by more than colour. */
  dashed?: boolean;
  /** Most points the line will ever hold; the buffer is allocated once. */
  capacity?: number;
}

/** A thin (1 pixel) line through points: guides, circles, faint references. */
export class Polyline extends Line<BufferGeometry, LineBasicMaterial | LineDashedMaterial> {
  private readonly positions: Float32Array;
  private readonly dashed: boolean;

  constructor(options: PolylineOptions) {
    const capacity = options.capacity ?? 2;
    const positions = new Float32Array(capacity * 3);
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(positions, 3));
    const opacity = options.opacity ?? 1;
    const common = { color: options.colour, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 };
    const material = options.dashed
      ? new LineDashedMaterial({ ...common, ...DASHES })
      : new LineBasicMaterial(common);
    super(geometry, material);
    this.positions = positions;
    this.dashed = options.dashed ?? false;
    geometry.setDrawRange(0, 0);
  }

  /** Replaces the points; extra points beyond the capacity are dropped. */
  setPoints(points: readonly Vec3[]): void {
    const count = Math.min(points.length, this.positions.length / 3);
    for (let n = 0; n < count; n++) {
      this.positions[3 * n] = points[n][0];
      this.positions[3 * n + 1] = points[n][1];
      this.positions[3 * n + 2] = points[n][2];
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.setDrawRange(0, count);
    this.geometry.computeBoundingSphere();
    if (this.dashed) this.computeLineDistances();
  }

  override dispose(): void {
    super.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }
}

export interface TrailOptions {
  colour: string;
  /**
   * As wide as a round tube of this radius, in world units: thin, but thicker than a 1-pixel
   * line so phones show it.
   */
  radius?: number;
  opacity?: number;
}

const turnAxis = new Vector3();
const binormal = new Vector3();
const offset = new Vector3();

/**
 * Indexed geometries as one, with the attributes of the first (every part must have them,
 * with the same item sizes) and the indices shifted past the vertices before them. Groups,
 * morphs and non-indexed parts are not handled: the figures' parts (boxes, cones, spheres)
 * never have them. The parts are left as they were: free them yourself.
 *
 * Why not three.js's `mergeGeometries`: it handles every case, and its module costs every 3D
 * page 1.5 kB of gzip JS for the two merges the figures need.
 */
export function mergeIndexed(parts: readonly BufferGeometry[]): BufferGeometry {
  const merged = new BufferGeometry();
  if (parts.length === 0) return merged;
  for (const [name, first] of Object.entries(parts[0].attributes)) {
    const arrays = parts.map((part) => part.getAttribute(name).array as Float32Array);
    const array = new Float32Array(arrays.reduce((total, a) => total + a.length, 0));
    let at = 0;
    for (const a of arrays) {
      array.set(a, at);
      at += a.length;
    }
    merged.setAttribute(name, new BufferAttribute(array, first.itemSize, first.normalized));
  }
  const indices: number[] = [];
  let offset = 0;
  for (const part of parts) {
    const index = part.index as BufferAttribute;
    for (let n = 0; n < index.count; n++) indices.push(index.getX(n) + offset);
    offset += part.getAttribute("position").count;
  }
  merged.setIndex(indices);
  return merged;
}

/**
 * A tube along the polyline `points`: a ring of `sides` vertices at `radius` around each point,
 * perpendicular to the path there, and `sides` × 2 triangles for each step, step after step in
 * the index, so a draw range of the first k × sides × 6 indices shows the first k steps. No
 * caps, normals or UVs: the trail's material is unlit and its ends are too thin to see into.
 *
 * The rings are oriented by parallel transport: the first ring's "normal" is any direction
 * square to the path; each next one is the previous one turned by the turn of the tangent,
 * so the tube never twists or collapses, whether the path is straight or runs along any
 * fixed direction. Undefined for fewer than two points or a path that goes nowhere.
 */
export function tubeGeometry(
  points: readonly Vec3[],
  radius: number,
  sides = THIN_SIDES,
): BufferGeometry | undefined {
  const count = points.length;
  if (count < 2) return undefined;
  // Tangents by central differences (one-sided at the ends); a step of no length borrows its
  // neighbour's direction.
  const tangents: (Vector3 | undefined)[] = points.map((_, n) => {
    const [a, b] = [points[Math.max(0, n - 1)], points[Math.min(count - 1, n + 1)]];
    const tangent = new Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const length = tangent.length();
    return length > 1e-12 ? tangent.divideScalar(length) : undefined;
  });
  const known = tangents.findIndex((tangent) => tangent !== undefined);
  if (known < 0) return undefined;
  for (let n = known - 1; n >= 0; n--) tangents[n] = tangents[n + 1];
  for (let n = known + 1; n < count; n++) tangents[n] ??= tangents[n - 1];
  const along = tangents as Vector3[];

  // The first normal: the coordinate axis least along the tangent, made square to it.
  const first = along[0];
  const [ax, ay, az] = [Math.abs(first.x), Math.abs(first.y), Math.abs(first.z)];
  const normal = new Vector3(
    ax <= ay && ax <= az ? 1 : 0,
    ay < ax && ay <= az ? 1 : 0,
    az < ax && az < ay ? 1 : 0,
  );
  normal.addScaledVector(first, -normal.dot(first)).normalize();

  const positions = new Float32Array(count * sides * 3);
  for (let n = 0; n < count; n++) {
    const tangent = along[n];
    if (n > 0) {
      const previous = along[n - 1];
      turnAxis.crossVectors(previous, tangent);
      const sine = turnAxis.length();
      if (sine > 1e-12) {
        normal.applyAxisAngle(turnAxis.divideScalar(sine), Math.atan2(sine, previous.dot(tangent)));
      }
      // Against rounding drift, and for a path that doubles back (no turn axis).
      normal.addScaledVector(tangent, -normal.dot(tangent)).normalize();
    }
    binormal.crossVectors(tangent, normal);
    const p = points[n];
    for (let k = 0; k < sides; k++) {
      const angle = (2 * Math.PI * k) / sides;
      offset.copy(normal).multiplyScalar(Math.cos(angle)).addScaledVector(binormal, Math.sin(angle));
      const at = 3 * (n * sides + k);
      positions[at] = p[0] + radius * offset.x;
      positions[at + 1] = p[1] + radius * offset.y;
      positions[at + 2] = p[2] + radius * offset.z;
    }
  }
  const index = new (count * sides > 65535 ? Uint32Array : Uint16Array)((count - 1) * sides * 6);
  for (let n = 0; n < count - 1; n++) {
    for (let k = 0; k < sides; k++) {
      const a = n * sides + k;
      const b = (n + 1) * sides + k;
      const c = (n + 1) * sides + ((k + 1) % sides);
      const d = n * sides + ((k + 1) % sides);
      // Counter-clockwise seen from outside: the front faces face out.
      index.set([a, d, b, d, c, b], 6 * (n * sides + k));
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(positions, 3));
  geometry.setIndex(new BufferAttribute(index, 1));
  return geometry;
}

/**
 * The path a moving point leaves behind: a thin tube along a fixed path, of which
 * `setProgress(t)` shows the first fraction t, so an animation costs no geometry per frame.
 *
 * The tube is built by `tubeGeometry` above rather than by three.js's TubeGeometry along a
 * CatmullRomCurve3: those two and the Curve code behind them were 8 kB of minified three.js
 * (2 kB gzip) in every 3D figure's bundle, only to smooth paths that the figures already give
 * as dense polylines (circleAbout: 96 steps, the nose paths: 64).
 */
export class Trail extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly radius: number;
  /** Steps of the path drawn now, one tube segment each: what `setProgress` reveals a fraction of. */
  private steps = 0;
  private progress = 1;

  constructor(options: TrailOptions) {
    super(new BufferGeometry(), basicMaterial(options.colour, options.opacity ?? 1));
    this.radius = options.radius ?? 0.012;
  }

  /** A new path (at least two points; fewer hides the trail). Keeps the current progress. */
  setPath(points: readonly Vec3[]): void {
    const old = this.geometry;
    const tube = tubeGeometry(points, this.radius * THIN_CIRCUMRADIUS);
    this.geometry = tube ?? new BufferGeometry();
    this.steps = tube ? points.length - 1 : 0;
    old.dispose();
    this.setProgress(this.progress);
  }

  /** Shows the first fraction `t` (0..1) of the path. */
  setProgress(t: number): void {
    this.progress = Math.min(1, Math.max(0, t));
    const shown = Math.round(this.progress * this.steps);
    this.visible = shown > 0;
    this.geometry.setDrawRange(0, shown * THIN_SIDES * 6);
  }

  override dispose(): void {
    super.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }
}

/** Points on the circle through `p` about the unit axis `axis` (for "the orbit of p" guides). */
export function circleAbout(axis: Vec3, p: Vec3, count = 96): Vec3[] {
  const [ax, ay, az] = axis;
  const along = ax * p[0] + ay * p[1] + az * p[2];
  const centre: Vec3 = [ax * along, ay * along, az * along];
  const u: Vec3 = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
  // w = axis × u completes the right-handed frame of the circle's plane.
  const w: Vec3 = [ay * u[2] - az * u[1], az * u[0] - ax * u[2], ax * u[1] - ay * u[0]];
  const points: Vec3[] = [];
  for (let n = 0; n <= count; n++) {
    const a = (2 * Math.PI * n) / count;
    const c = Math.cos(a);
    const s = Math.sin(a);
    points.push([
      centre[0] + c * u[0] + s * w[0],
      centre[1] + c * u[1] + s * w[1],
      centre[2] + c * u[2] + s * w[2],
    ]);
  }
  return points;
}

/**
 * A dashed line along a rotation axis through the origin, from −length·v̂ to length·v̂, named
 * just beyond its far end (`labelGap` further out, clear of the coordinate axes' own labels).
 */
export class AxisLine {
  readonly line: Polyline;
  readonly label: Label;
  constructor(
    name: string,
    private readonly options: { colour: string; length: number; labelGap: number; opacity: number },
  ) {
    this.line = new Polyline({ colour: options.colour, dashed: true, opacity: options.opacity });
    // A little smaller than the coordinate axes' labels, which an axis along x, y or z sits beside.
    this.label = new Label(name, { colour: options.colour, pixelHeight: 18 });
  }

  /** Points the line along `axis` (any non-zero length). */
  set(axis: Vec3): void {
    const n = Math.hypot(axis[0], axis[1], axis[2]);
    const u: Vec3 = [axis[0] / n, axis[1] / n, axis[2] / n];
    const { length, labelGap } = this.options;
    this.line.setPoints([
      [-length * u[0], -length * u[1], -length * u[2]],
      [length * u[0], length * u[1], length * u[2]],
    ]);
    const at = length + labelGap;
    this.label.position.set(at * u[0], at * u[1], at * u[2]);
  }

  set visible(visible: boolean) {
    this.line.visible = visible;
    this.label.visible = visible;
  }

  get objects(): [Polyline, Label] {
    return [this.line, this.label];
  }
}
