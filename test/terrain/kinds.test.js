// What each terrain kind is, as code outside lib/terrain/ asks it (it never
// compares a kind's name): flat ground, the seeded kinds, the user's own.
import { describe, it, expect } from 'vitest';
import {
  FLAT, TERRAIN_KINDS, SEEDED_KINDS, OFFERED_KINDS, GENERATORS, isFlat, isUserGround, hasSeed, groundWords, groundOfDocument,
} from '../../lib/terrain/index.js';

describe('terrain kinds', () => {
  it('are flat ground first, then every generator; no document kind, or none, is flat', () => {
    expect(TERRAIN_KINDS).toEqual([FLAT, ...Object.keys(GENERATORS)]);
    expect(isFlat(FLAT)).toBe(true);
    expect(isFlat(undefined)).toBe(true);
    for (const k of TERRAIN_KINDS.slice(1)) expect(isFlat(k), k).toBe(false);
  });

  it('draw from a seed unless flat or the user\'s own points; the user\'s own cannot be chosen by name', () => {
    expect(SEEDED_KINDS).toEqual(['hills', 'stairs', 'gaps', 'stumps', 'course']);
    expect(TERRAIN_KINDS.filter(isUserGround)).toEqual(['polyline']);
    expect(TERRAIN_KINDS.filter(hasSeed)).toEqual(SEEDED_KINDS);
    expect(hasSeed(undefined)).toBe(false);
    expect(hasSeed('toString')).toBe(false);
    expect(isUserGround('toString')).toBe(false);
    expect(OFFERED_KINDS).toEqual(TERRAIN_KINDS.filter((k) => !isUserGround(k)));
  });

  it('are named in a sentence as the messages have always said them', () => {
    expect(groundWords(FLAT)).toBe('flat ground');
    expect(groundWords(undefined)).toBe('flat ground');
    expect(groundWords('polyline')).toBe('a polyline');
    expect(groundWords('hills')).toBe('the hills');
  });

  it('read from any document as a run summary shows them: flat without world.terrain, a seed only when an integer, null for no document', () => {
    expect(groundOfDocument(null)).toBeNull();
    expect(groundOfDocument('a string')).toBeNull();
    expect(groundOfDocument({})).toEqual({ kind: FLAT });
    expect(groundOfDocument({ world: { terrain: null } })).toEqual({ kind: FLAT });
    expect(groundOfDocument({ world: { terrain: { kind: 3 } } })).toEqual({ kind: FLAT });
    expect(groundOfDocument({ world: { terrain: { kind: 'hills', seed: 7 } } })).toEqual({ kind: 'hills', seed: 7 });
    expect(groundOfDocument({ world: { terrain: { kind: 'hills', seed: 7.5 } } })).toEqual({ kind: 'hills' });
  });
});
