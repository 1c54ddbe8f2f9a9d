import { describe, expect, it } from "vitest";
import { type BudgetMember, ContextBudget, DEFAULT_CONTEXT_LIMIT } from "../../../src/scenes/three/budget";

/** A view as the budget sees it, recording what the budget asked of it. */
class FakeView implements BudgetMember {
  visible = true;
  live = false;
  revoked = 0;
  granted = 0;
  constructor(readonly name: string) {}
  revoke(): void {
    this.live = false;
    this.revoked += 1;
  }
  grant(): void {
    this.live = true;
    this.granted += 1;
  }
}

function views(count: number): FakeView[] {
  return Array.from({ length: count }, (_, n) => new FakeView(`v${n}`));
}

/** Asks for a slot the way ThreeView does, marking the view live when granted at once. */
function wake(budget: ContextBudget, view: FakeView): boolean {
  view.visible = true;
  const granted = budget.request(view);
  if (granted) view.live = true;
  return granted;
}

function sleep(budget: ContextBudget, view: FakeView): void {
  view.visible = false;
  budget.sleep(view);
}

describe("ContextBudget", () => {
  it("allows at most six live contexts on the page by default", () => {
    expect(DEFAULT_CONTEXT_LIMIT).toBe(6);
    const budget = new ContextBudget();
    const all = views(6);
    for (const view of all) expect(wake(budget, view)).toBe(true);
    expect(budget.live).toBe(6);
    const seventh = new FakeView("seventh");
    // All six are on screen: none may be taken away, so the seventh waits.
    expect(wake(budget, seventh)).toBe(false);
    expect(budget.live).toBe(6);
    expect(budget.isWaiting(seventh)).toBe(true);
    expect(all.every((view) => view.revoked === 0)).toBe(true);
  });

  it("takes the slot of the least recently visible sleeping view", () => {
    const budget = new ContextBudget(3);
    const [a, b, c] = views(3);
    wake(budget, a);
    wake(budget, b);
    wake(budget, c);
    // The reader scrolls past: b leaves the screen first, then a, then c.
    sleep(budget, b);
    sleep(budget, a);
    sleep(budget, c);
    const d = new FakeView("d");
    expect(wake(budget, d)).toBe(true);
    expect(b.revoked).toBe(1);
    expect(a.revoked + c.revoked).toBe(0);
    const e = new FakeView("e");
    expect(wake(budget, e)).toBe(true);
    expect(a.revoked).toBe(1);
    expect(c.revoked).toBe(0);
    expect(budget.live).toBe(3);
    expect(budget.holds(c) && budget.holds(d) && budget.holds(e)).toBe(true);
  });

  it("never takes a context from a view that is on screen", () => {
    const budget = new ContextBudget(2);
    const [a, b] = views(2);
    wake(budget, a);
    wake(budget, b);
    sleep(budget, a);
    wake(budget, a); // back on screen: it keeps its slot
    const c = new FakeView("c");
    expect(wake(budget, c)).toBe(false);
    expect(a.revoked + b.revoked).toBe(0);
  });

  it("a sleeping view keeps its context while nobody waits, so scrolling back is instant", () => {
    const budget = new ContextBudget(2);
    const [a] = views(1);
    wake(budget, a);
    sleep(budget, a);
    expect(budget.holds(a)).toBe(true);
    expect(a.revoked).toBe(0);
  });

  it("passes a slot to a waiting visible view when a holder leaves the screen or the page", () => {
    const budget = new ContextBudget(2);
    const [a, b, c, d] = views(4);
    wake(budget, a);
    wake(budget, b);
    expect(wake(budget, c)).toBe(false);
    sleep(budget, a);
    expect(a.revoked).toBe(1);
    expect(c.granted).toBe(1);
    expect(budget.holds(c)).toBe(true);
    expect(wake(budget, d)).toBe(false);
    budget.leave(b);
    expect(d.granted).toBe(1);
    expect(budget.live).toBe(2);
  });

  it("forgets a waiter that left the screen before a slot freed up", () => {
    const budget = new ContextBudget(1);
    const [a, b] = views(2);
    wake(budget, a);
    expect(wake(budget, b)).toBe(false);
    sleep(budget, b);
    budget.leave(a);
    expect(b.granted).toBe(0);
    expect(budget.live).toBe(0);
  });

  it("asking twice is harmless and counts once", () => {
    const budget = new ContextBudget(2);
    const [a] = views(1);
    wake(budget, a);
    wake(budget, a);
    expect(budget.live).toBe(1);
  });

  it("refuses a limit below one", () => {
    expect(() => new ContextBudget(0)).toThrow(RangeError);
  });
});
