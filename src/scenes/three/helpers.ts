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
  CatmullRomCurve3,
  ConeGeometry,
  CylinderGeometry,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  Mesh,
  MeshBasicMaterial,
  TubeGeometry,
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

/** The thinnest a shaft may look, in CSS pixels of radius, however small the figure. */
const MIN_RADIUS_PIXELS = 1.25;
/** Gap between an arrow's tip and the edge of its label, in CSS pixels. */
const LABEL_GAP_PIXELS = 5;

/**
 * A vector as an arrow: a cylinder shaft and a cone head (WebGL lines are 1 pixel wide on most
 * devices, too thin to see on a phone), with its label beyond the tip.
 */
export class Arrow extends Group implements PixelSized {
  readonly label: Label | undefined;
  private readonly shaft: Mesh<CylinderGeometry, MeshBasicMaterial>;
  private readonly head: Mesh<ConeGeometry, MeshBasicMaterial>;
  private readonly headLength: number;
  private readonly radius: number;
  private tip: Vec3 = [0, 0, 0];
  private length = 0;
  private worldPerPixel = DEFAULT_WORLD_PER_PIXEL;

  constructor(options: ArrowOptions) {
    super();
    const opacity = options.opacity ?? 1;
    const radius = options.radius ?? 0.025;
    this.radius = radius;
    this.headLength = options.headLength ?? 0.16;
    const shaftGeometry = new CylinderGeometry(radius, radius, 1, 12);
    shaftGeometry.translate(0, 0.5, 0);
    const headGeometry = new ConeGeometry(radius * 2.8, 1, 20);
    headGeometry.translate(0, 0.5, 0);
    this.shaft = new Mesh(shaftGeometry, basicMaterial(options.colour, opacity));
    this.head = new Mesh(headGeometry, basicMaterial(options.colour, opacity));
    this.add(this.shaft, this.head);
    if (options.label !== undefined) {
      const style = options.labelStyle ?? (opacity < 1 ? "outline" : "solid");
      this.label = new Label(options.label, {
        colour: options.colour,
        // An outlined label is the faint cue itself; its text stays at full strength.
        opacity: style === "outline" ? 1 : opacity,
        pixelHeight: options.labelPixels,
        style,
      });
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
    this.shaft.visible = visible;
    this.head.visible = visible;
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
    const thickness = Math.max(1, (MIN_RADIUS_PIXELS * this.worldPerPixel) / this.radius);
    const head = Math.min(this.headLength * Math.min(thickness, 2), length * 0.5);
    this.shaft.scale.set(thickness, length - head, thickness);
    this.head.scale.set(thickness, head, thickness);
    this.head.position.set(0, length - head, 0);
    if (this.label) {
      // Beyond the tip by half the label's larger side, so the pill never covers the head.
      const [width, height] = this.label.pixelSize;
      const offset = (Math.max(width, height) / 2 + LABEL_GAP_PIXELS) * this.worldPerPixel;
      this.label.position.set(0, length + offset, 0);
    }
  }

  /** Where the tip is now, in the parent's coordinates. */
  get tipPosition(): Vec3 {
    return this.tip;
  }

  override dispose(): void {
    super.dispose();
    for (const mesh of [this.shaft, this.head]) {
      mesh.geometry.dispose();
      mesh.material.dispose();
    }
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

/** The colours of x, y and z, in order, for figures that colour other things the same way. */
export const AXIS_COLOURS = [PALETTE.axisX, PALETTE.axisY, PALETTE.axisZ] as const;

/** Right-handed axes x, y, z as labelled arrows in the palette's axis colours. */
export class Axes extends Group {
  readonly arrows: readonly [Arrow, Arrow, Arrow];
  private readonly lines: Polyline[] = [];

  constructor(options: AxesOptions = {}) {
    super();
    const length = options.length ?? 1.5;
    const labels = options.labels ?? (["x", "y", "z"] as const);
    const opacity = options.opacity ?? 1;
    const arrows = AXIS_COLOURS.map((colour, n) => {
      const arrow = new Arrow({ colour, label: labels[n], opacity, radius: options.radius ?? 0.014 });
      const v: [number, number, number] = [0, 0, 0];
      v[n] = length;
      arrow.setVector(v);
      this.add(arrow);
      return arrow;
    });
    this.arrows = [arrows[0], arrows[1], arrows[2]];
    if (options.negative ?? true) {
      AXIS_COLOURS.forEach((colour, n) => {
        const end: [number, number, number] = [0, 0, 0];
        end[n] = -length;
        const line = new Polyline({ colour, opacity: 0.45 * opacity, dashed: true });
        line.setPoints([[0, 0, 0], end]);
        this.lines.push(line);
        this.add(line);
      });
    }
  }

  override dispose(): void {
    super.dispose();
    for (const arrow of this.arrows) arrow.dispose();
    for (const line of this.lines) line.dispose();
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
      ? new LineDashedMaterial({ ...common, dashSize: 0.08, gapSize: 0.06 })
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
  /** Tube radius in world units: thin, but thicker than a 1-pixel line so phones show it. */
  radius?: number;
  opacity?: number;
  /** Tube segments along the whole path; `setProgress` reveals whole segments. */
  segments?: number;
}

/**
 * The path a moving point leaves behind: a thin tube along a fixed path, of which
 * `setProgress(t)` shows the first fraction t, so an animation costs no geometry per frame.
 */
export class Trail extends Mesh<BufferGeometry, MeshBasicMaterial> {
  private readonly radius: number;
  private readonly segments: number;
  private readonly radialSegments = 6;
  private progress = 1;

  constructor(options: TrailOptions) {
    super(new BufferGeometry(), basicMaterial(options.colour, options.opacity ?? 1));
    this.radius = options.radius ?? 0.012;
    this.segments = options.segments ?? 96;
  }

  /** A new path (at least two points; fewer hides the trail). Keeps the current progress. */
  setPath(points: readonly Vec3[]): void {
    const old = this.geometry;
    if (points.length < 2) {
      this.geometry = new BufferGeometry();
    } else {
      const curve = new CatmullRomCurve3(points.map((p) => new Vector3(p[0], p[1], p[2])));
      this.geometry = new TubeGeometry(curve, this.segments, this.radius, this.radialSegments, false);
    }
    old.dispose();
    this.setProgress(this.progress);
  }

  /** Shows the first fraction `t` (0..1) of the path. */
  setProgress(t: number): void {
    this.progress = Math.min(1, Math.max(0, t));
    const index = this.geometry.index;
    if (!index) {
      this.visible = false;
      return;
    }
    const perSegment = this.radialSegments * 6;
    const shown = Math.round(this.progress * this.segments);
    this.visible = shown > 0;
    this.geometry.setDrawRange(0, shown * perSegment);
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
