/**
 * A page-wide cap on live WebGL contexts.
 *
 * Browsers allow only a handful of WebGL contexts per page (Chrome 16, Safari fewer, some
 * phones 8) and, past the limit, silently kill the oldest one. A lesson with many figures
 * would lose figures at random. Instead, views ask this budget for a slot before they create
 * a renderer; when the budget is full, the view that was visible least recently and is now
 * off screen gives its context back (it keeps its scene graph and recreates a renderer when
 * it is scrolled to again).
 *
 * Pure bookkeeping, no DOM and no WebGL, so the policy is unit-tested directly.
 */

/** A view as the budget sees it. */
export interface BudgetMember {
  /** On screen (or within the wake margin) right now. */
  readonly visible: boolean;
  /** The budget took this member's slot back: free the renderer and its context now. */
  revoke(): void;
  /** A member that was waiting got a slot: create the renderer now. */
  grant(): void;
}

/** The cap used for the page: well under every browser's own limit. */
export const DEFAULT_CONTEXT_LIMIT = 6;

export class ContextBudget {
  private readonly holders = new Set<BudgetMember>();
  /** Visible members that asked while the budget was full and no holder was asleep. */
  private readonly waiting = new Set<BudgetMember>();
  /** member → a counter value of the last moment it was seen visible (larger = more recent). */
  private readonly lastSeen = new Map<BudgetMember, number>();
  private clock = 0;

  constructor(readonly limit: number = DEFAULT_CONTEXT_LIMIT) {
    if (!Number.isInteger(limit) || limit < 1) throw new RangeError("The context limit must be at least 1");
  }

  /** How many members hold a context now. */
  get live(): number {
    return this.holders.size;
  }

  holds(member: BudgetMember): boolean {
    return this.holders.has(member);
  }

  isWaiting(member: BudgetMember): boolean {
    return this.waiting.has(member);
  }

  /** Records that `member` is visible at this moment (call on every wake and every sleep). */
  seen(member: BudgetMember): void {
    this.clock += 1;
    this.lastSeen.set(member, this.clock);
  }

  /**
   * Asks for a slot. True when the member holds one (it may create its renderer now); false
   * when it must wait, in which case `grant()` is called once a slot frees up.
   */
  request(member: BudgetMember): boolean {
    this.seen(member);
    if (this.holders.has(member)) return true;
    if (this.holders.size < this.limit) {
      this.holders.add(member);
      this.waiting.delete(member);
      return true;
    }
    const victim = this.leastRecentlySeen([...this.holders].filter((holder) => !holder.visible));
    if (victim) {
      this.holders.delete(victim);
      victim.revoke();
      this.holders.add(member);
      this.waiting.delete(member);
      return true;
    }
    this.waiting.add(member);
    return false;
  }

  /**
   * The member went off screen. It keeps its context (scrolling back is then instant) unless
   * a visible member is waiting for one, in which case the slot passes on at once.
   */
  sleep(member: BudgetMember): void {
    this.seen(member);
    this.waiting.delete(member);
    if (this.holders.has(member) && this.firstVisibleWaiter()) {
      this.holders.delete(member);
      member.revoke();
      this.fill();
    }
  }

  /** The member is gone (disposed, or its renderer could not be made): free its slot. */
  leave(member: BudgetMember): void {
    this.holders.delete(member);
    this.waiting.delete(member);
    this.lastSeen.delete(member);
    this.fill();
  }

  private fill(): void {
    for (;;) {
      if (this.holders.size >= this.limit) return;
      const next = this.firstVisibleWaiter();
      if (!next) return;
      this.waiting.delete(next);
      this.holders.add(next);
      next.grant();
    }
  }

  /** The most recently seen visible waiter: the figure the reader is looking at. */
  private firstVisibleWaiter(): BudgetMember | undefined {
    let best: BudgetMember | undefined;
    for (const member of this.waiting) {
      if (!member.visible) continue;
      if (!best || this.when(member) > this.when(best)) best = member;
    }
    return best;
  }

  private leastRecentlySeen(members: BudgetMember[]): BudgetMember | undefined {
    let oldest: BudgetMember | undefined;
    for (const member of members) {
      if (!oldest || this.when(member) < this.when(oldest)) oldest = member;
    }
    return oldest;
  }

  private when(member: BudgetMember): number {
    return this.lastSeen.get(member) ?? 0;
  }
}

/** The one budget every view on the page shares (tests pass their own). */
export const pageBudget = new ContextBudget();
