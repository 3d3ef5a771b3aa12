import { describe, it, expect } from 'vitest';
import { listPresets, loadPreset } from '../lib/node/runs/presets.js';
import { bodyLength } from '../lib/creature/skeleton.js';

describe('built-in creatures', () => {
  it("are the report's four and two harder ones for the optimizers (chain, strider)", () => {
    expect(listPresets()).toEqual(['chain', 'human', 'mudfish', 'snake', 'spider', 'strider']);
  });

  it.each(listPresets())('%s is a valid skeleton with its goal at least five body lengths ahead', (name) => {
    const m = loadPreset(name);
    expect(m.name).toBe(name);
    expect(m.joints.length).toBeGreaterThanOrEqual(3);
    // (1e-9: 5 × 1.62 is 8.100000000000001 in floating point)
    expect(m.goal.distance).toBeGreaterThanOrEqual(5 * bodyLength(m) - 1e-9);
  });

  it('has many joints on the snake, and the spider is the human without its lower torso', () => {
    expect(loadPreset('snake').joints.length).toBeGreaterThanOrEqual(6);
    const human = loadPreset('human').bones.map((b) => b.id);
    const spider = loadPreset('spider').bones.map((b) => b.id);
    expect(human).toContain('abdomen');
    expect(spider).not.toContain('abdomen');
    expect(spider.filter((id) => id !== 'torso')).toEqual(human.filter((id) => id !== 'chest' && id !== 'abdomen'));
  });

  it('names the known presets when asked for an unknown one', () => {
    expect(() => loadPreset('dragon')).toThrow('unknown preset "dragon" (presets: chain, human, mudfish, snake, spider, strider)');
  });
});
