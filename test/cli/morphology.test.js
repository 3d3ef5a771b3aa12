// --body and --body-range as a user runs them: an evolving body's elite,
// replay --json printing both bodies' sizes, and one-line errors for ranges
// a body cannot keep.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo } from '../support/cli.js';

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('skelevo CLI: an evolving body', () => {
  it('evolves with --body symmetric-proportions --body-range 0.3, and replay --json prints the drawn and the evolved body', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-body-cli-'));
    const run = await skelevo(['evolve', '--preset', 'human', '--body', 'symmetric-proportions', '--body-range', '0.3', '--generations', '2', '--population', '6',
      '--steps', '120', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect(run.err).toBe('');
    expect(run.code).toBe(0);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite.config).toMatchObject({ body: 'symmetric-proportions', bodyRange: 0.3 });
    const json = await skelevo(['replay', 'run/elite.json', '--json'], dir);
    expect(json.code).toBe(0);
    const j = JSON.parse(json.out);
    expect(j.matches).toBe(true);
    expect(j.body.mode).toBe('symmetric-proportions');
    expect(Object.keys(j.body.drawn.bones)).toEqual(Object.keys(j.body.evolved.bones));
    expect(j.body.drawn.bones['left-thigh'].length).toBeCloseTo(Math.hypot(0.1, 0.35), 4);
    expect(j.body.evolved.bones['left-thigh']).toEqual(j.body.evolved.bones['right-thigh']);
    const ratio = j.body.evolved.bones['left-thigh'].length / j.body.drawn.bones['left-thigh'].length;
    expect(ratio).toBeGreaterThanOrEqual(0.7 - 1e-3);
    expect(ratio).toBeLessThanOrEqual(1.3 + 1e-3);
    // the text replay says which body it replayed: the whole, then each bone against the drawn one, in one format ("0.49 kg")
    const text = await skelevo(['replay', 'run/elite.json'], dir);
    expect(text.code).toBe(0);
    const lines = text.out.split('\n');
    const kg = (x) => `${x < 1 ? x.toPrecision(2) : x.toFixed(2)} kg`;
    expect(lines[1]).toBe(`body: evolved (symmetric-proportions, within ±30% of the drawn), mass ${kg(j.body.evolved.mass)} (drawn 0.49 kg), size ${j.body.evolved.size.toFixed(2)} m (drawn ${j.body.drawn.size.toFixed(2)} m)`);
    const thigh = lines.find((l) => l.trim().startsWith('left-thigh'));
    expect(thigh.trim().split(/\s+/)).toEqual(['left-thigh', `${j.body.evolved.bones['left-thigh'].length.toPrecision(2)}`, 'm', '(0.36', 'm)',
      j.body.evolved.bones['left-thigh'].width.toPrecision(2), 'm', `(${j.body.drawn.bones['left-thigh'].width.toPrecision(2)}`, 'm)',
      j.body.evolved.bones['left-thigh'].mass.toPrecision(2), 'kg', `(${j.body.drawn.bones['left-thigh'].mass.toPrecision(2)}`, 'kg)']);
    expect(lines.filter((l) => /^ {2}\S/.test(l) && / kg \(/.test(l))).toHaveLength(Object.keys(j.body.drawn.bones).length);
  }, 60_000);

  it('refuses a range that could shrink a bone to nothing, and a range without a body that evolves, in one line', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-body-cli-'));
    const wide = await skelevo(['evolve', '--preset', 'human', '--body', 'proportions', '--body-range', '0.95', '--generations', '1', '--out', 'run'], dir);
    expect(wide.code).toBe(2);
    expect(wide.err.trim()).toBe('skelevo: --body-range: expected a number in (0, 0.9], found 0.95');
    const alone = await skelevo(['evolve', '--preset', 'human', '--body-range', '0.3', '--generations', '1', '--out', 'run'], dir);
    expect(alone.code).toBe(2);
    expect(alone.err.trim()).toBe('skelevo: --body-range: a body range is for a body that evolves: set body to "proportions" or "symmetric-proportions"');
  }, 60_000);
});
