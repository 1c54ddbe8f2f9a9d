/**
 * Three-component vectors as plain readonly tuples, `[x, y, z]`.
 *
 * These are the `v` of the lecture's scalar–vector form `q = [s, v]`. The helpers are the
 * pieces of the product formula `[s_a s_b − a·b, s_a b + s_b a + a × b]`, exported so the
 * lesson can show each term on its own.
 */
export type Vec3 = readonly [number, number, number];

export function dot3(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** a × b, right-handed: (1,0,0) × (0,1,0) = (0,0,1), just as ij = k. */
export function cross3(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function add3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function sub3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function scale3(a: Vec3, k: number): Vec3 {
  return [a[0] * k, a[1] * k, a[2] * k];
}

/**
 * ‖a‖ without overflow or underflow: the components are divided by the largest of them
 * before squaring, so (1e200, 1e200, 0) gives 1.414e200 rather than Infinity.
 */
export function norm3(a: Vec3): number {
  return scaledHypot(a[0], a[1], a[2], 0);
}

/** √(a² + b² + c² + d²) computed as m·√Σ(·/m)² with m the largest magnitude. */
export function scaledHypot(a: number, b: number, c: number, d: number): number {
  const m = Math.max(Math.abs(a), Math.abs(b), Math.abs(c), Math.abs(d));
  if (m === 0 || !Number.isFinite(m)) return m;
  const p = a / m;
  const q = b / m;
  const r = c / m;
  const t = d / m;
  return m * Math.sqrt(p * p + q * q + r * r + t * t);
}
