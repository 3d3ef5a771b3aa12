// An elite whose replay no longer scores what it recorded (another engine
// build or V8, an edited file): render and export-animation refuse it, the
// line naming the flag that takes it anyway, and with --allow-mismatch they
// use the replay as it goes now and say by how much it differs.
import { describe, expect } from 'vitest';
import { itWith } from '../support/requirements.js';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo } from '../support/cli.js';

const skelevo = async (args, cwd) => {
  const r = await runSkelevo(args, cwd);
  return { code: r.status, out: r.stdout, err: r.stderr };
};

describe('a mismatched elite', () => {
  itWith(['canvas'], 'is refused naming --allow-mismatch, and rendered and exported with it, the difference noted', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-mismatch-'));
    expect((await skelevo(['evolve', '--preset', 'mudfish', '--generations', '1', '--population', '2', '--steps', '30', '--workers', '1', '--quiet', '--out', 'run'], dir)).code).toBe(0);
    const doc = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    const replayed = doc.fitness.total;
    doc.fitness.total += 1;
    writeFileSync(join(dir, 'edited.json'), JSON.stringify(doc));

    const refused = await skelevo(['render', 'edited.json', '--format', 'svg', '--out', 'frames'], dir);
    expect(refused.code).toBe(1);
    expect(refused.err.trim().split('\n')).toHaveLength(1);
    expect(refused.err).toMatch(/^skelevo: edited\.json: fitness differs from the recording, not rendering: .*; --allow-mismatch renders it all the same\n$/);
    expect(existsSync(join(dir, 'frames'))).toBe(false);

    const note = `note: edited.json: replayed to fitness ${replayed.toFixed(4)} where it recorded ${(replayed + 1).toFixed(4)}`;
    const drawn = await skelevo(['render', 'edited.json', '--format', 'svg', '--out', 'frames', '--allow-mismatch'], dir);
    expect(drawn.code).toBe(0);
    expect(drawn.err.startsWith(note)).toBe(true);
    expect(existsSync(join(dir, 'frames', 'frame-00001.svg'))).toBe(true);

    expect((await skelevo(['export-animation', 'edited.json', '--out', 'anim'], dir)).code).toBe(1);
    const exported = await skelevo(['export-animation', 'edited.json', '--out', 'anim', '--allow-mismatch'], dir);
    expect(exported.code).toBe(0);
    expect(exported.err.startsWith(note)).toBe(true);
    expect(existsSync(join(dir, 'anim', 'animation.json'))).toBe(true);

    // an elite that matches draws as ever, without a note
    const matched = await skelevo(['render', 'run', '--format', 'svg', '--out', 'ok', '--allow-mismatch'], dir);
    expect([matched.code, matched.err]).toEqual([0, '']);
  }, 60_000);
});
