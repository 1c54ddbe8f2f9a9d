import { describe, expect, it, vi } from "vitest";
import { Quaternion } from "../../src/math/quaternion";
import { chainMatrices, chainQuaternions, timeCompositions } from "../../src/scenes/composition-timing";

/** A clock that moves by `step` ms each time it is read, so every chunk "takes" `step` ms. */
function steppingClock(step: number): () => number {
  let t = 0;
  return () => {
    t += step;
    return t;
  };
}

const instant = () => Promise.resolve();

describe("timeCompositions (structure only: no timing is asserted)", () => {
  it("reports compositions, ns per composition for both sides and their ratio", async () => {
    const progress: number[] = [];
    const pause = vi.fn(instant);
    const result = await timeCompositions({
      chunk: 500,
      rounds: 4,
      now: steppingClock(2),
      pause,
      onProgress: (fraction) => progress.push(fraction),
    });
    expect(result).toBeDefined();
    if (!result) return;
    expect(result.compositions).toBe(2000);
    // Each timed chunk reads the clock twice, 2 ms apart: 4 chunks · 2 ms / 2000 compositions.
    expect(result.quaternionNs).toBeCloseTo((4 * 2 * 1e6) / 2000, 9);
    expect(result.matrixNs).toBeCloseTo(result.quaternionNs, 9);
    expect(result.ratio).toBeCloseTo(1, 12);
    // One pause after every chunk: 2 sides × (4 timed + 1 warm-up) rounds.
    expect(pause).toHaveBeenCalledTimes(10);
    expect(progress.at(-1)).toBe(1);
    expect(progress).toEqual([...progress].sort((a, b) => a - b));
  });

  it("uses medians, so one round slowed down by something else does not decide", async () => {
    // Chunks run in pairs per round, quaternions first in even rounds (round 0 is the warm-up);
    // quaternion chunks take 1 ms, matrix chunks 2 ms, except one matrix chunk that takes 100.
    const durations: number[] = [];
    for (let round = 0; round <= 5; round++) {
      const matrix = round === 3 ? 100 : 2;
      durations.push(...(round % 2 === 0 ? [1, matrix] : [matrix, 1]));
    }
    let reads = 0;
    let t = 0;
    const now = () => {
      if (reads % 2 === 1) t += durations[(reads - 1) / 2];
      reads += 1;
      return t;
    };
    const result = await timeCompositions({ chunk: 1000, rounds: 5, now, pause: instant });
    expect(result?.quaternionNs).toBeCloseTo(1e6 / 1000, 9);
    expect(result?.matrixNs).toBeCloseTo(2e6 / 1000, 9);
    expect(result?.ratio).toBeCloseTo(2, 12);
  });

  it("both chains end at the same rotation, so both sides did the same work", async () => {
    const result = await timeCompositions({ chunk: 300, rounds: 3, pause: instant });
    expect(result?.maxDifference).toBeLessThan(1e-10);
    expect(result?.quaternionNs).toBeGreaterThanOrEqual(0);
    expect(result?.matrixNs).toBeGreaterThanOrEqual(0);
  });

  it("stops and resolves undefined when aborted", async () => {
    const controller = new AbortController();
    let chunks = 0;
    const result = await timeCompositions({
      chunk: 100,
      rounds: 50,
      pause: () => {
        chunks += 1;
        if (chunks === 3) controller.abort();
        return Promise.resolve();
      },
      signal: controller.signal,
    });
    expect(result).toBeUndefined();
    expect(chunks).toBe(3);
  });
});

describe("the two chains compose 'then pool[i]'", () => {
  it("90° about z then 90° about x, as quaternions and as matrices, agree with q2 q1", () => {
    const q1 = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    const q2 = Quaternion.fromAxisAngle([1, 0, 0], Math.PI / 2);
    const quaternion = Float64Array.of(1, 0, 0, 0);
    chainQuaternions(quaternion, [Float64Array.from(q1.toArray()), Float64Array.from(q2.toArray())], 0, 2);
    expect(Quaternion.fromArray(quaternion).equals(q2.mul(q1), 1e-15)).toBe(true);
    const matrix = Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
    chainMatrices(matrix, [Float64Array.from(q1.toMatrix3()), Float64Array.from(q2.toMatrix3())], 0, 2);
    // (1, 0, 0) → z-turn → (0, 1, 0) → x-turn → (0, 0, 1): the first column of the chain.
    expect([matrix[0], matrix[3], matrix[6]].map((c) => Math.round(c * 1e12) / 1e12)).toEqual([0, 0, 1]);
  });
});
