// "Goal" means one thing: the words every output uses for the line at the
// goal distance and for reaching it, from the run's task and profile. Under
// locomotion it is a marker; a jump's and a climb's goal is the task's.
import { describe, it, expect } from 'vitest';
import { goalWords } from '../../lib/fitness/goal-words.js';
import { plotTitle } from '../../lib/node/render/plot.js';
import { overlayLines } from '../../lib/node/render/render-chunks.js';

describe('goal words', () => {
  it('calls the line a goal under the report and natural profiles, a marker under locomotion', () => {
    expect(goalWords()).toMatchObject({ subject: 'goal', done: 'goal reached', notDone: 'goal not reached', first: 'goal first reached', line: true, lineName: 'goal' });
    expect(goalWords('distance', 'natural').lineName).toBe('goal');
    for (const profile of ['locomotion', 'locomotion-v1']) {
      expect(goalWords('distance', profile)).toMatchObject({ subject: 'marker', done: 'marker passed', first: 'marker first passed', line: false, lineName: 'marker', mark: '(marker)' });
    }
    // a settings file's own profile (an object) scores the goal as the report does
    expect(goalWords('distance', { name: 'careful', terms: {} }).lineName).toBe('goal');
  });

  it("names a jump's and a climb's goal as the task's, whatever the profile", () => {
    expect(goalWords('jump', 'report')).toMatchObject({ first: 'jump height first reached', done: 'jump height reached', lineName: 'goal line' });
    expect(goalWords('climb', 'locomotion')).toMatchObject({ first: 'top of the stairs first reached', lineName: 'goal line' });
  });

  it("puts them in the plot's caption", () => {
    const gens = [{ generation: 0, goalReached: false }, { generation: 15, goalReached: true }];
    expect(plotTitle('fitness per generation', gens)).toBe('fitness per generation (goal first reached in generation 15)');
    expect(plotTitle('t', gens, goalWords('distance', 'locomotion'))).toBe('t (marker first passed in generation 15)');
    expect(plotTitle('t', gens, goalWords('jump'))).toBe('t (jump height first reached in generation 15)');
    expect(plotTitle('t', [{ generation: 0, goalReached: false }], goalWords('jump'))).toBe('t');
  });

  it("and in a replay's overlay: a marker passed, a goal reached", () => {
    // a head that moves 1 m a frame towards a line 2 m on
    const bodies = [{ kind: 'circle', id: 'head', parent: -1, radius: 0.1 }];
    const t = { bodies, frameCount: 4, steps: Int32Array.of(0, 1, 2, 3), timeStep: 0.5, poses: Float64Array.of(0, 1, 0, 1, 1, 0, 2, 1, 0, 3, 1, 0), goalX: 2, startX: 0 };
    const replay = (lineName) => ({ trajectory: t, name: 'ball', fitness: { total: 1 }, ...(lineName ? { lineName } : {}) });
    expect(overlayLines(replay(), undefined, 0).at(-1)).toBe('to goal 2.00 m');
    expect(overlayLines(replay(), undefined, 3).at(-1)).toBe('goal reached at 1.00 s');
    expect(overlayLines(replay('marker'), undefined, 0).at(-1)).toBe('to marker 2.00 m');
    expect(overlayLines(replay('marker'), undefined, 3).at(-1)).toBe('marker passed at 1.00 s');
  });
});
