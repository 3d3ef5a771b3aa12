// Bad input from a careless or hostile user, at the command line: every one
// gets one line, `skelevo: <file or flag>: <field>: <what was expected>`,
// and exit code 2, in bounded time; never a stack trace, a hang, a file
// written outside the run's folder, or a user's file overwritten.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, writeFileSync, readFileSync, existsSync, readdirSync, statSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runSkelevo as skelevo, spawnSkelevo } from '../support/cli.js';

// In this process, but for the two inputs that could hang or exhaust memory
// (a mkdir under /proc, reading /dev/zero): those run in a real process,
// killed if it hangs, which also shows the exit code through the binary.
const tmp = () => mkdtempSync(join(tmpdir(), 'skelevo-inputs-'));
const worm = (o = {}) => ({
  name: 'w', head: { radius: 0.1 }, goal: { distance: 5 },
  bones: [{ id: 't', from: [0, 1], to: [1, 1], width: 0.2 }, { id: 'a', parent: 't', from: [0.5, 1], to: [0.5, 0.5], width: 0.1 }], ...o,
});

/** The answer must be exactly one line, skelevo's, with exit code 2 (and not a kill by the timeout). */
function oneLine(r) {
  expect(r.signal).toBe(null);
  expect(r.stderr).not.toMatch(/\n\s+at /);
  expect(r.stderr.split('\n').filter(Boolean)).toHaveLength(1);
  expect(r.stderr).toMatch(/^skelevo: /);
  expect(r.status).toBe(2);
  return r.stderr.trim();
}

describe('numbers beyond the limits', () => {
  it('refuses coordinates of 1e308 at validate, and evolve refuses them before the physics sees them', async () => {
    const cwd = tmp();
    writeFileSync(join(cwd, 'far.json'), JSON.stringify(worm({ bones: [{ id: 't', from: [0, 1], to: [1e308, 1], width: 0.2 }, worm().bones[1]] })));
    expect(oneLine(await skelevo(['validate', 'far.json'], cwd))).toBe("skelevo: far.json: bones[0].to: expected two numbers within ±1000 m (skelevo's limit), found [1e308, 1]");
    expect(oneLine(await skelevo(['evolve', '--skeleton', 'far.json', '--out', 'run'], cwd))).toMatch(/^skelevo: far\.json: bones\[0\]\.to: expected two numbers within/);
    expect(existsSync(join(cwd, 'run'))).toBe(false);
  });

  it('refuses --steps 9007199254740991, --population 1000000000, and an elite whose maxSteps is 2^53 - 1', async () => {
    const cwd = tmp();
    expect(oneLine(await skelevo(['evolve', '--steps', '9007199254740991', '--out', 'run'], cwd))).toBe('skelevo: --steps: expected an integer in [1, 1000000], found 9007199254740991');
    expect(oneLine(await skelevo(['evolve', '--population', '1000000000', '--out', 'run'], cwd))).toBe('skelevo: --population: expected an integer in [2, 100000], found 1000000000');
    expect((await skelevo(['evolve', '--generations', '1', '--population', '2', '--workers', '1', '--out', 'run', '--quiet'], cwd)).status).toBe(0);
    const elite = JSON.parse(readFileSync(join(cwd, 'run', 'elite.json'), 'utf8'));
    elite.config.maxSteps = 2 ** 53 - 1;
    writeFileSync(join(cwd, 'long.json'), JSON.stringify(elite));
    expect(oneLine(await skelevo(['replay', 'long.json'], cwd))).toBe('skelevo: long.json: maxSteps: expected an integer in [1, 1000000], found 9007199254740991');
  });

  it('refuses a width of 5e-324, a density of 1e300, a gravity of 1e308 and a goal 5e-324 m away, which each made every evaluation an explosion', async () => {
    const cwd = tmp();
    const cases = [
      [worm({ bones: [{ ...worm().bones[0], width: 5e-324 }, worm().bones[1]] }), 'bones[0].width'],
      [worm({ bones: [worm().bones[0], { ...worm().bones[1], density: 1e300 }] }), 'bones[1].density'],
      [worm({ world: { gravity: [0, 1e308] } }), 'world.gravity'],
      [worm({ goal: { distance: 5e-324 } }), 'goal.distance'],
    ];
    for (const [doc, field] of cases) {
      writeFileSync(join(cwd, 's.json'), JSON.stringify(doc));
      expect(oneLine(await skelevo(['evolve', '--skeleton', 's.json', '--out', 'run'], cwd))).toMatch(new RegExp(`^skelevo: s\\.json: ${field.replace(/[[\].]/g, '\\$&')}: expected .* \\(skelevo's limit\\), found`));
    }
  });
});

describe('elites that claim what they did not do', () => {
  it('fails a replay of a forged fitness whose engine was deleted or changed, and of a forged end, unless another engine is asked for', async () => {
    const cwd = tmp();
    expect((await skelevo(['evolve', '--generations', '1', '--population', '2', '--workers', '1', '--out', 'run', '--quiet'], cwd)).status).toBe(0);
    const elite = JSON.parse(readFileSync(join(cwd, 'run', 'elite.json'), 'utf8'));
    const forge = (name, change) => { const d = structuredClone(elite); change(d); writeFileSync(join(cwd, name), JSON.stringify(d)); return name; };
    const rich = (d) => { d.fitness.total = 99_999_999; };
    const line = (r) => { expect(r.stderr.trim().split('\n')).toHaveLength(1); return r.stderr.trim(); };
    const noEngine = await skelevo(['replay', forge('no-engine.json', (d) => { rich(d); delete d.engine; })], cwd);
    expect(noEngine.status).toBe(1);
    expect(line(noEngine)).toMatch(/^skelevo: no-engine\.json: fitness differs from the recording: total recorded 99999999, replayed [-\d.e+]+ \(it records no engine; to compare it with another engine, name one with --engine\)$/);
    const otherVersion = await skelevo(['replay', forge('old.json', (d) => { rich(d); d.engine.version = '0.0.1'; })], cwd);
    expect(otherVersion.status).toBe(1);
    expect(line(otherVersion)).toMatch(/\(it was recorded with box2d-wasm 0\.0\.1 \(Box2D\.wasm\), and replayed with box2d-wasm [\d.]+ \(Box2D\.wasm\); to compare it with another engine, name one with --engine\)$/);
    // a comparison asked for by name is one: it says how the two differ
    expect((await skelevo(['replay', 'old.json', '--engine', 'box2d-wasm'], cwd)).status).toBe(0);
    const steps = await skelevo(['replay', forge('steps.json', (d) => { d.steps += 1000; })], cwd);
    expect([steps.status, line(steps)]).toEqual([1, expect.stringMatching(/^skelevo: steps\.json: the replay differs from the recording: steps recorded \d+, replayed \d+$/)]);
    const goal = await skelevo(['replay', forge('goal.json', (d) => { d.goalReached = !d.goalReached; })], cwd);
    expect([goal.status, line(goal)]).toEqual([1, expect.stringMatching(/goalReached recorded (true|false), replayed (true|false)$/)]);
  });
});

describe('a ground that would poison the engine', () => {
  it('refuses walls stacked at one x at validate and at evolve, before an engine builds them', async () => {
    const cwd = tmp();
    writeFileSync(join(cwd, 'walls.json'), JSON.stringify(worm({ world: { terrain: { kind: 'polyline', points: Array.from({ length: 19_999 }, (_, i) => [5, i % 2 ? 1000 : 0]) } } })));
    const line = "skelevo: walls.json: world.terrain.points: expected at most 1000 segments of ground within 0.1 m of one x (skelevo's limit): a body there meets each of them every step, "
      + 'found 20000 at x = 5 in the ground; spread its points out in x, or stack fewer walls at one x';
    expect(oneLine(await skelevo(['validate', 'walls.json'], cwd))).toBe(line);
    expect(oneLine(await skelevo(['evolve', '--skeleton', 'walls.json', '--out', 'run', '--workers', '1'], cwd))).toBe(line);
    expect(existsSync(join(cwd, 'run'))).toBe(false);
  });
});

describe('paths that are not what they seem', () => {
  it('refuses --out naming a file, or /dev/null, and leaves the file as it was', async () => {
    const cwd = tmp();
    writeFileSync(join(cwd, 'notes.txt'), 'mine');
    expect(oneLine(await skelevo(['evolve', '--out', 'notes.txt'], cwd))).toBe('skelevo: notes.txt: is not a directory (a file of that name is in the way): choose another --out');
    expect(readFileSync(join(cwd, 'notes.txt'), 'utf8')).toBe('mine');
    expect(oneLine(await skelevo(['evolve', '--out', '/dev/null'], cwd))).toBe('skelevo: /dev/null: is not a directory (a file of that name is in the way): choose another --out');
    expect(oneLine(await skelevo(['evolve', '--out', 'notes.txt/run'], cwd))).toMatch(/^skelevo: notes\.txt\/run: cannot be created: .*notes\.txt is not a directory$/);
  });

  it.runIf(existsSync('/proc/self'))('refuses --out /proc/x at once (a recursive mkdir there loops for ever)', () => {
    expect(oneLine(spawnSkelevo(['evolve', '--out', '/proc/x', '--generations', '1', '--workers', '1'], tmp()))).toMatch(/^skelevo: \/proc\/x: cannot be created \(no such file or directory\)$/);
  });

  it.runIf(existsSync('/dev/zero'))('refuses --skeleton /dev/zero before reading a byte of it: it is no file', () => {
    expect(oneLine(spawnSkelevo(['evolve', '--skeleton', '/dev/zero'], tmp()))).toBe('skelevo: /dev/zero: is a device, expected a regular file');
  });

  it("makes a skeleton's name a safe slug before it becomes a path: no ../, no NUL", async () => {
    const cwd = tmp();
    writeFileSync(join(cwd, 'escape.json'), JSON.stringify(worm({ name: '../../escape-\u0000x' })));
    const r = await skelevo(['evolve', '--skeleton', 'escape.json', '--generations', '1', '--population', '2', '--workers', '1', '--quiet'], cwd);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(readdirSync(join(cwd, 'runs'))).toEqual(['escape-x-seed1']);
    expect(readdirSync(cwd).sort()).toEqual(['escape.json', 'runs']);
    expect(statSync(join(cwd, 'runs', 'escape-x-seed1', 'elite.json')).isFile()).toBe(true);
  });
});

describe('messages that say what happened', () => {
  it('a name as long as the system allows, a loop of links, 1e999, a byte-order mark, an engine named like a property of every object: one line each', async () => {
    const cwd = tmp();
    const long = `${'a'.repeat(5000)}.json`;
    const tooLong = oneLine(await skelevo(['validate', long], cwd));
    expect(tooLong.length).toBeLessThan(300);
    expect(tooLong).toMatch(/^skelevo: a{99}…a{95}\.json: cannot be read \(the name is too long\)$/);
    symlinkSync(join(cwd, 'b'), join(cwd, 'a'));
    symlinkSync(join(cwd, 'a'), join(cwd, 'b'));
    expect(oneLine(await skelevo(['validate', 'a'], cwd))).toBe('skelevo: a: cannot be read (a loop of symbolic links)');
    expect(oneLine(await skelevo(['evolve', '--out', 'a/run', '--generations', '1', '--workers', '1'], cwd))).toBe('skelevo: a/run: cannot be looked at (a loop of symbolic links)');
    writeFileSync(join(cwd, 'huge.json'), JSON.stringify(worm()).replace('"radius":0.1', '"radius":1e999'));
    expect(oneLine(await skelevo(['validate', 'huge.json'], cwd))).toBe('skelevo: huge.json: head.radius: expected number, found Infinity (a number too large for a double, such as 1e999)');
    writeFileSync(join(cwd, 'bom.json'), `\ufeff${JSON.stringify(worm())}`);
    expect((await skelevo(['validate', 'bom.json'], cwd)).status).toBe(0);
    expect((await skelevo(['evolve', '--generations', '1', '--population', '2', '--workers', '1', '--out', 'run', '--quiet'], cwd)).status).toBe(0);
    for (const name of ['constructor', '__proto__', 'toString']) {
      const elite = JSON.parse(readFileSync(join(cwd, 'run', 'elite.json'), 'utf8'));
      elite.engine.name = name;
      writeFileSync(join(cwd, 'e.json'), JSON.stringify(elite));
      const r = await skelevo(['replay', 'e.json'], cwd);
      expect(r.status).toBe(1);
      expect(r.stderr).toBe(`skelevo: e.json: engine: recorded with engine "${name}", which is not built in: give its adapter module (--engine PATH)\n`);
    }
  });

  it('an evaluation time limit too short for anything says so, and does not blame the engine', async () => {
    const cwd = tmp();
    // A slab lying flat, its head off the ground, never ends an evaluation
    // early (the report's profile ends one at head contact): its 20,000 steps
    // take tens of ms, so no creature answers within the 1 ms however late a
    // loaded machine fires the timer. A random creature that fell at once
    // could, and carry the run past generation 0 (a CI run under load saw it).
    writeFileSync(join(cwd, 'slab.json'), JSON.stringify(worm({
      head: { radius: 0.05 },
      bones: [{ id: 't', from: [0, 0.1], to: [2, 0.1], width: 0.2 }, { id: 'a', parent: 't', from: [1, 0.2], to: [1, 0.5], width: 0.05 }],
    })));
    const line = oneLine(await skelevo(['evolve', '--skeleton', 'slab.json', '--eval-timeout', '1', '--steps', '20000', '--workers', '2', '--population', '4', '--generations', '2', '--out', 'run', '--quiet'], cwd));
    expect(line).toBe('skelevo: --eval-timeout: every evaluation of generation 0 ran out of time (timeout: evaluation took longer than 1 ms): raise the time limit of one evaluation');
    // a run that failed before its first generation leaves nothing
    expect(existsSync(join(cwd, 'run'))).toBe(false);
  });

  it("a one-bone skeleton names its real fault before its bone count", async () => {
    const cwd = tmp();
    writeFileSync(join(cwd, 'one.json'), JSON.stringify(worm({ bones: [{ id: 't', from: [0, 1], to: [1, 1], width: -0.2 }] })));
    expect(oneLine(await skelevo(['validate', 'one.json'], cwd))).toBe('skelevo: one.json: bones[0].width: expected a number > 0, found number -0.2');
  });
});
