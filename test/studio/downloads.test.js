// The names the page gives what it downloads (studio/downloads.js): the
// creature, the run and the generation, so that two downloads never both
// arrive as elite.json, and nothing a file system refuses.
import { describe, it, expect } from 'vitest';
import { eliteFileName } from '../../studio/downloads.js';

describe("a downloaded elite's file name", () => {
  it('names the creature, the run and the generation, without repeating a creature the run id starts with', () => {
    expect(eliteFileName({ creature: 'mudfish', run: 'cmaes-seed1', generation: 12 }, 'json')).toBe('mudfish-cmaes-seed1-generation-12.json');
    expect(eliteFileName({ creature: 'mudfish', run: 'mudfish-seed1', generation: 12 }, 'gif')).toBe('mudfish-seed1-generation-12.gif');
    expect(eliteFileName({ creature: 'mudfish', run: 'mudfish', generation: 3 }, 'json')).toBe('mudfish-generation-3.json');
  });

  it('says an imported elite is one, and a missing generation is 0', () => {
    expect(eliteFileName({ creature: 'spider', run: null }, 'json')).toBe('spider-imported-generation-0.json');
  });

  it('keeps only what a file name may hold: no slashes, spaces or leading dashes', () => {
    expect(eliteFileName({ creature: '../my creature/', run: 'a b:c', generation: 1 }, 'json')).toBe('..-my-creature-a-b-c-generation-1.json');
    expect(eliteFileName({ creature: '///', run: '', generation: 1 }, 'json')).toBe('creature-imported-generation-1.json');
  });
});
