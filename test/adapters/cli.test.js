// The adapter seam from the command line: a second built-in engine, a
// user's adapter module, the conformance check, and cross-engine replay.
import { describe, it, expect } from 'vitest';
import { itLong } from '../support/requirements.js';
import { conformanceCases } from '../../lib/node/testing/conformance.js';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runSkelevo, spawnSkelevo } from '../support/cli.js';

const fixture = (f) => fileURLToPath(new URL(`../fixtures/${f}`, import.meta.url));
const answer = (r) => ({ code: r.status, out: r.stdout, err: r.stderr });
// in this process (runCli), but for the failed check's exit code through the real binary
const skelevo = async (args, cwd) => answer(await runSkelevo(args, cwd));

describe('engines from the command line', () => {
  // box2d-wasm, which runs the suite in seconds (test/adapters/planck.test.js runs it on planck, in npm run test:all)
  it('check-adapter passes a built-in engine and fails a broken adapter, naming the failed case', async () => {
    const ok = await skelevo(['check-adapter', 'box2d-wasm']);
    expect(ok.code).toBe(0);
    expect(ok.out).toMatch(new RegExp(`box2d-wasm \\d+\\.\\d+\\.\\d+: ${conformanceCases.length} passed, 0 failed`));
    const bad = await skelevo(['check-adapter', fixture('broken-adapter.js')]);
    expect(bad.code).toBe(2); // a user's adapter that fails is bad input, as docs/cli.md's exit codes say
    // its motor cannot be reversed, so the lower joint limit is never reached
    expect(bad.out).toMatch(/FAIL holds joint limits under a motor pushing against them/);
    expect(bad.out).toMatch(/broken \d+\.\d+\.\d+: \d+ passed, [1-9]\d* failed/);
    // the command's own exit code is runCli's answer, not left behind in process.exitCode for whatever runs next
    expect(process.exitCode).toBeUndefined();
    expect(answer(spawnSkelevo(['check-adapter', fixture('broken-adapter.js')]))).toEqual({ ...bad, err: '' });
  });

  itLong('evolves on planck in worker threads, records the engine, and replays exactly on it', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-planck-'));
    const r = await skelevo(['evolve', '--engine', 'planck', '--generations', '2', '--workers', '2', '--out', 'run', '--quiet'], dir);
    expect(r.code).toBe(0);
    const elite = JSON.parse(readFileSync(join(dir, 'run', 'elite.json'), 'utf8'));
    expect(elite.engine).toEqual({ name: 'planck', version: expect.stringMatching(/^\d+\.\d+\.\d+$/) });
    const same = await skelevo(['replay', 'run/elite.json'], dir);
    expect(same.code).toBe(0);
    expect(same.out).toMatch(/fitness matches the recording exactly/);
    // on the other engine the result differs, which is reported, not failed
    const other = await skelevo(['replay', 'run/elite.json', '--engine', 'box2d-wasm'], dir);
    expect(other.code).toBe(0);
    expect(other.err).toMatch(/recorded with planck .*replaying with box2d-wasm/);
    expect(other.out).toMatch(/recorded \(planck\)\s+replayed \(box2d-wasm\)\s+difference/);
  });

  it('runs a user adapter given by path, and names a missing one clearly', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skelevo-user-adapter-'));
    const r = await skelevo(['evolve', '--engine', fixture('exploding-adapter.js'), '--generations', '1', '--workers', '1', '--out', 'run', '--quiet'], dir);
    expect(r.code).toBe(0);
    const lines = readFileSync(join(dir, 'run', 'generations.jsonl'), 'utf8').trim().split('\n').map(JSON.parse);
    expect(lines[0].failed.length).toBeGreaterThan(0); // the exploding adapter's individuals are marked failed
    const missing = await skelevo(['evolve', '--engine', './nope.js', '--out', 'x'], dir);
    expect(missing.code).toBe(1);
    expect(missing.err).toMatch(/^skelevo: --engine: cannot load engine "\.\/nope\.js": /);
    const unknown = await skelevo(['evolve', '--engine', 'havok', '--out', 'x'], dir);
    expect(unknown.err).toMatch(/unknown engine "havok" \(built in: box2d-wasm, planck; or give a path/);
  });
});
