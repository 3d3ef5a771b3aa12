// The goal of declaring kinds once (issue 33), for an optimizer: a throwaway
// random search is added as one file and its line in the registry, and it
// then evolves, replays exactly, resumes to the same elite as an unbroken run,
// has its settings checked with one-line errors, and appears in the schemas,
// the registry listing and the studio's form, with nothing else hand-edited.
import { describe, it, expect, afterAll } from 'vitest';
import { rmSync } from 'node:fs';
import { copyWithKind, evolveReplayResume } from '../support/package-copy.js';

const dirs = [];
afterAll(() => { for (const d of dirs) rmSync(d, { recursive: true, force: true }); });

const KIND = `// A throwaway optimizer: every generation a fresh uniform draw over the genes.
import { randomGenes } from '../genome/chromosome.js';
import { checkOptions, integerIn, withSpec } from '../support/options.js';
import { defineOptimizer } from './define.js';

const DEFAULTS = Object.freeze({ draws: 1 });
const RULES = { draws: withSpec(integerIn(1, 3), { description: 'draws per individual, the last kept' }) };

// what it shares with most optimizers (its states tagged with its name, no archive, ...) defineOptimizer fills in
export const randomSearch = defineOptimizer({
  name: 'random', label: 'random search', settingsKey: 'randomSearch',
  description: 'a fresh uniform draw over the genes every generation',
  settings: { defaults: DEFAULTS, rules: RULES },
  resolveSettings: (settings, where = {}) => checkOptions(RULES, DEFAULTS, settings, where),
  population: 'the individuals drawn per generation', populationKey: 'populationSize',
  stateSize: ({ genes }) => ({ numbers: 0, individuals: 1, why: \`one individual of \${genes} genes\`, path: 'populationSize' }),
  create({ genes, random, state, settings, populationSize }) {
    let generation = state?.generation ?? 0, evaluations = state?.evaluations ?? 0;
    // a state's best is a list, best first (every optimizer's: checkpoints read it)
    let best = state?.best[0] ?? null;
    let pending = null;
    const draw = () => { let c; for (let k = 0; k < settings.draws; k++) c = randomGenes(genes, random); return c; };
    return {
      name: 'random',
      get generation() { return generation; },
      get evaluations() { return evaluations; },
      get elites() { return best ? [best] : []; },
      ask() { pending = Array.from({ length: populationSize }, draw); return pending.map((c) => c.slice()); },
      tell(scores, details) {
        const evaluated = pending.map((chromosome, k) => ({ chromosome, score: scores[k], generation, details: details?.[k] }));
        pending = null;
        for (const i of evaluated) if (!best || i.score > best.score) best = i;
        evaluations += evaluated.length;
        return { generation: generation++, evaluated, elite: best };
      },
      getState: () => ({ optimizer: 'random', generation, evaluations, best: best ? [best] : [], random: random.getState() }),
    };
  },
});
`;

describe('a new optimizer: one file and its registry line', () => {
  it('evolves, replays, resumes and reaches the schemas, the listing and the form, with nothing else hand-edited', () => {
    const copy = copyWithKind({
      file: 'lib/optimizers/random-search.js', text: KIND, registry: 'lib/optimizers/index.js',
      edits: [["import { mapElites } from './map-elites/index.js';\n", "import { mapElites } from './map-elites/index.js';\nimport { randomSearch } from './random-search.js';\n"],
        ["  'map-elites': mapElites,\n});", "  'map-elites': mapElites,\n  random: randomSearch,\n});"]],
    });
    dirs.push(copy.dir);
    expect(copy.added).toBe(2); // its import and its line in the registry
    expect(copy.build.status, copy.build.stderr).toBe(0);
    expect(copy.changed.filter((f) => !copy.generated.has(f))).toEqual(['lib/optimizers/index.js', 'lib/optimizers/random-search.js']);
    const config = JSON.parse(copy.after['schemas/config.schema.json']);
    expect(config.properties.optimizer.enum).toContain('random');
    expect(config.properties.randomSearch.properties.draws).toMatchObject({ type: 'integer', minimum: 1, maximum: 3, default: 1 });

    const listed = copy.node(['--input-type=module', '-e', `
      const { registryDescriptors, resolveConfig } = await import('./lib/core-internals.js');
      let refused;
      try { resolveConfig({ optimizer: 'random', randomSearch: { draws: 4 } }); } catch (e) { refused = \`\${e.path}: \${e.message}\`; }
      const { RUN_FIELDS } = await import('./studio/run-options.js');
      const kind = registryDescriptors().optimizers.find((c) => c.name === 'random');
      console.log(JSON.stringify({ kind, choices: RUN_FIELDS.find((f) => f.key === 'optimizer').choices.map((c) => c.value), refused }));`]);
    expect(listed.status, listed.stderr).toBe(0);
    const { kind, choices, refused } = JSON.parse(listed.stdout);
    expect(refused).toBe('randomSearch.draws: expected an integer in [1, 3], found 4');
    expect(kind).toMatchObject({ label: 'random search', settingsKey: 'randomSearch', settings: { draws: { default: 1 } } });
    expect(choices).toContain('random');

    const run = evolveReplayResume(copy, ['--optimizer', 'random']);
    expect(run.step, run.result?.stderr).toBe('done');
    expect(run.part.config).toMatchObject({ optimizer: 'random', randomSearch: { draws: 1 } });
    expect([run.part.chromosome, run.part.fitness]).toEqual([run.whole.chromosome, run.whole.fitness]);
  });
});
