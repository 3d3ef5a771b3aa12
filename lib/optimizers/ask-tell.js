// The order every optimizer keeps: ask() hands out a batch, tell() takes one
// score per chromosome of it, and a state is taken only between the two. One
// guard refuses misuse the same way in each (a bug in the caller, so a plain
// Error, not a SkelevoError: nothing a user's file can cause).

/**
 * @template {{ chromosomes: readonly unknown[] }} Batch  the chromosomes asked for and what the optimizer keeps beside them
 */
export function createAskGuard() {
  /** @type {Batch | null} */
  let held = null;
  return {
    /**
     * At ask(): the batch handed out, refused (before it is drawn) while one is out.
     * @param {() => Batch} draw
     * @returns {Batch}
     */
    asked(draw) {
      if (held) throw new Error('ask() called twice without tell()');
      held = draw();
      return held;
    },
    /**
     * At tell(): the batch these scores are for, no longer out once they are taken.
     * @param {ArrayLike<number>} scores
     * @param {(scores: ArrayLike<number>) => void} [check]  the optimizer's own refusal, before the batch is let go
     * @returns {Batch}
     */
    told(scores, check) {
      if (!held) throw new Error('tell() called without ask()');
      if (scores.length !== held.chromosomes.length) throw new RangeError(`tell() expected ${held.chromosomes.length} scores, got ${scores.length}`);
      check?.(scores);
      const batch = held;
      held = null;
      return batch;
    },
    /** At getState(): nothing may be out. */
    idle() {
      if (held) throw new Error('getState() between ask() and tell()');
    },
  };
}
