// The terrain generators, without physics: each kind's ground has the sizes
// asked for, in the creature's body lengths by default; it is level up to
// where its features start, and runs past the goal line; a seed gives the
// same ground every time.
import { describe, it, expect } from 'vitest';
import { buildTerrain, resolveTerrainSpec, SEEDED_KINDS, FAR, END_MARGIN } from '../../lib/terrain/index.js';
import { heightAt } from '../../lib/terrain/geometry.js';

const L = 2;
const frame = { goalX: 20, L };
const build = (doc, seed) => buildTerrain(resolveTerrainSpec(doc, { L, front: 1 }), frame, seed);
/** Consecutive points as segments [x0, y0, x1, y1]. */
const segments = (p) => Array.from({ length: p.length / 2 - 1 }, (_, i) => [p[2 * i], p[2 * i + 1], p[2 * i + 2], p[2 * i + 3]]);
const walls = (p) => segments(p).filter(([x0, , x1]) => x0 === x1).map(([, y0, , y1]) => y1 - y0);

describe('terrain generators', () => {
  it.each(SEEDED_KINDS)('%s: level up to its start (0.5 L ahead of the front), features to past the goal, x never decreasing', (kind) => {
    const t = build({ kind, seed: 3 });
    const g = t.ground;
    expect([g[0], g[1]]).toEqual([-FAR, 0]);
    expect(g[g.length - 2]).toBe(FAR);
    for (let i = 2; i < g.length; i += 2) expect(g[i]).toBeGreaterThanOrEqual(g[i - 2]);
    for (let x = -5; x < 1 + 0.5 * L; x += 0.25) expect(heightAt(t.surface, x)).toBe(0);
    // features run past the goal line, and stop within END_MARGIN L (and a feature) of it
    const lastChange = segments(t.surface).filter(([, y0, , y1]) => y0 !== y1).at(-1);
    expect(lastChange[2]).toBeGreaterThan(frame.goalX);
    expect(lastChange[2]).toBeLessThan(frame.goalX + (END_MARGIN + 2.5) * L);
    expect(Array.from(build({ kind, seed: 3 }).ground)).toEqual(Array.from(g));
  });

  it('hills: no higher or lower than the amplitude (0.1 L by default)', () => {
    for (const [doc, amplitude] of [[{ kind: 'hills' }, 0.1 * L], [{ kind: 'hills', amplitude: 0.5 }, 0.5]]) {
      const ys = Array.from(build(doc, 1).ground).filter((_, i) => i % 2 === 1);
      expect(Math.max(...ys.map(Math.abs))).toBeLessThanOrEqual(amplitude + 1e-12);
      expect(Math.max(...ys.map(Math.abs))).toBeGreaterThan(amplitude / 2);
    }
  });

  it('stairs: every wall a step of stepHeight (0.1 L), flights of 3–5 up then down, every tread stepDepth (0.3 L)', () => {
    const t = build({ kind: 'stairs' }, 2);
    const w = walls(t.ground);
    for (const dy of w) expect(Math.abs(Math.abs(dy) - 0.1 * L)).toBeLessThan(1e-12);
    // runs of walls the same way: the flights
    const flights = [];
    for (const dy of w) if (flights.length && Math.sign(flights.at(-1)[0]) === Math.sign(dy)) flights.at(-1).push(dy); else flights.push([dy]);
    expect(flights[0][0]).toBeGreaterThan(0);
    for (const f of flights) expect(f.length >= 3 && f.length <= 5).toBe(true);
    const treads = segments(t.ground).filter(([x0, y0, x1, y1]) => y0 === y1 && x1 > x0 && x0 > 2 && x1 < 20);
    expect(treads.filter(([x0, , x1]) => Math.abs(x1 - x0 - 0.3 * L) < 1e-9).length).toBeGreaterThan(treads.length / 2);
  });

  it('gaps: pits width wide and depth deep', () => {
    const t = build({ kind: 'gaps', width: 0.4, depth: 0.3 }, 1);
    const w = walls(t.ground);
    expect(w.length).toBeGreaterThan(2);
    for (const dy of w) expect(Math.abs(Math.abs(dy) - 0.3)).toBeLessThan(1e-12);
    const bottoms = segments(t.ground).filter(([x0, y0, x1, y1]) => y0 === -0.3 && y1 === -0.3 && x1 > x0);
    for (const [x0, , x1] of bottoms) expect(x1 - x0).toBeCloseTo(0.4, 12);
  });

  it('stumps: obstacles of the given height on level ground, measured into the surface', () => {
    const t = build({ kind: 'stumps' }, 1);
    expect(t.obstacles.length).toBeGreaterThan(3);
    for (const o of t.obstacles) {
      expect(o[3] - o[1]).toBeCloseTo(0.1 * L, 12);
      expect(heightAt(t.surface, (o[0] + o[4]) / 2)).toBeCloseTo(0.1 * L, 12);
      expect(heightAt(t.ground, (o[0] + o[4]) / 2)).toBe(0);
    }
  });

  it('course: its features grow from 0.4× their size at the start to 1× at the goal line', () => {
    // over many seeds, the largest step, pit or stump in the first third is smaller than in the last
    const sizes = (t, from, to) => walls(t.ground.filter(() => true)).length && segments(t.ground)
      .filter(([x0, y0, x1, y1]) => x0 === x1 && x0 >= from && x0 < to).map(([, y0, , y1]) => Math.abs(y1 - y0));
    let early = 0;
    let late = 0;
    for (let seed = 1; seed <= 20; seed++) {
      const t = build({ kind: 'course' }, seed);
      early = Math.max(early, ...sizes(t, 2, 8));
      late = Math.max(late, ...sizes(t, 14, 20));
    }
    expect(early).toBeLessThan(late);
    expect(late).toBeLessThanOrEqual(0.25 * L + 1e-12); // the largest feature at full size, a pit's depth
  });
});

describe('terrain the engine can build', () => {
  it("refuses obstacles with an edge shorter than a segment of ground, which the engine's own check refused mid-simulation", () => {
    // a stump of the smallest size, and a course's stumps at the smallest difficulty
    for (const doc of [{ kind: 'stumps', height: 0.001 }, { kind: 'course', difficulty: 0.001 }]) {
      expect(() => build(doc, 1)).toThrow(/^the (stumps|course) terrain's obstacle 1 would have an edge of [\d.]+ mm, shorter than the 5 mm a segment of ground needs: make its features larger$/);
    }
    expect(build({ kind: 'stumps', height: 0.01, width: 0.01 }, 1).obstacles.length).toBeGreaterThan(0);
  });
});
