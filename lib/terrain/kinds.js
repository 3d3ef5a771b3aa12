// The terrain kinds and what each one is. Code outside lib/terrain/ asks
// these questions instead of comparing kind names, so a new generator is its
// own file plus its line in GENERATORS. Flat ground, the plane y = 0, has no
// generator and so no file: it is FLAT here. The user's own ground (a
// generator that declares USER_GROUND) is drawn point by point. It has no
// seed, and a run cannot switch to it by name.
import * as hills from './hills.js';
import * as stairs from './stairs.js';
import * as gaps from './gaps.js';
import * as stumps from './stumps.js';
import * as course from './course.js';
import * as polyline from './polyline.js';

/** The kind of the plane y = 0, the ground of a skeleton that names no terrain. */
export const FLAT = 'flat';

/** The generated kinds, by name. */
export const GENERATORS = Object.freeze({ hills, stairs, gaps, stumps, course, polyline });

export const TERRAIN_KINDS = Object.freeze([FLAT, ...Object.keys(GENERATORS)]);

/**
 * What a kind's module declares about itself, read by name (a kind that is not a generator has none).
 * @param {string | undefined} kind
 * @returns {{ USER_GROUND?: boolean, WORDS?: string } | undefined}
 */
const declared = (kind) => (kind !== undefined && Object.hasOwn(GENERATORS, kind)
  ? /** @type {Record<string, { USER_GROUND?: boolean, WORDS?: string }>} */ (GENERATORS)[kind] : undefined);

/** Flat ground: this kind, or none (a skeleton without world.terrain). @param {string | undefined} kind */
export const isFlat = (kind) => (kind ?? FLAT) === FLAT;

/** The user's own ground: the same every time, given only in the skeleton (never chosen by name). @param {string | undefined} kind */
export const isUserGround = (kind) => declared(kind)?.USER_GROUND === true;

/** Kinds drawn from a seed: every generator but the user's own ground (flat ground is the same every time). */
export const SEEDED_KINDS = Object.freeze(Object.keys(GENERATORS).filter((k) => !isUserGround(k)));

/** Whether a kind is drawn from a seed. @param {string | undefined} kind */
export const hasSeed = (kind) => kind !== undefined && SEEDED_KINDS.includes(kind);

/** The kinds a run can be put on by name (--terrain, the studio's menu): all but the user's own ground. */
export const OFFERED_KINDS = Object.freeze(TERRAIN_KINDS.filter((k) => !isUserGround(k)));

/**
 * A kind's name in a sentence ("flat ground has no seed", "a polyline has no seed").
 * @param {string | undefined} kind
 */
export const groundWords = (kind) => (isFlat(kind) ? 'flat ground' : declared(kind)?.WORDS ?? `the ${kind}`);

/**
 * The ground a skeleton document stands on, as a run's summary shows it: its
 * world.terrain's kind and seed, flat without one; null for no document.
 * @param {unknown} doc  as read or posted: anything
 * @returns {{ kind: string, seed?: number } | null}
 */
export function groundOfDocument(doc) {
  if (doc === null || typeof doc !== 'object') return null;
  // (each part is checked before it is used)
  const t = /** @type {{ world?: { terrain?: { kind?: unknown, seed?: unknown } | null } }} */ (doc).world?.terrain;
  if (t === null || typeof t !== 'object' || typeof t.kind !== 'string') return { kind: FLAT };
  return Number.isInteger(t.seed) ? { kind: t.kind, seed: /** @type {number} */ (t.seed) } : { kind: t.kind };
}
