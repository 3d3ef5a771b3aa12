// The CI recipe of docs/ci.md is the one .ci/run runs (scripts/ci-recipe.sh):
// the workflow's skelevo commands and the script's are the same, in order.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';

const read = (p) => readFileSync(new URL(`../${p}`, import.meta.url), 'utf8');

describe('the CI recipe', () => {
  it('runs the same skelevo commands in docs/ci.md\'s workflow and in scripts/ci-recipe.sh', () => {
    const workflow = /```yaml\n([^]*?)```/.exec(read('docs/ci.md'))[1];
    const fromDocs = [...workflow.matchAll(/npx skelevo (.+)$/gm)].map((m) => m[1].trim());
    const script = /# recipe:begin\n([^]*?)# recipe:end/.exec(read('scripts/ci-recipe.sh'))[1];
    const fromScript = script.split('\n').filter((l) => l.startsWith('skelevo ')).map((l) => l.slice('skelevo '.length).trim());
    expect(fromDocs.length).toBeGreaterThanOrEqual(6);
    expect(fromDocs).toEqual(fromScript);
  });

  it('is run by .ci/run, which still ends with its one summary line', () => {
    const ci = read('.ci/run');
    expect(ci).toMatch(/scripts\/ci-recipe\.sh/);
    // every test, not npm test's quick project alone
    expect(ci).toMatch(/^npm run test:all -- /m);
    expect(JSON.parse(read('package.json')).scripts['test:all']).toBe('vitest run');
    expect(ci.trim().split('\n').at(-1)).toBe('exit "$status"');
    expect(ci).toMatch(/console\.log\(`tests: \$\{[^}]+\} passed, \$\{[^}]+\} failed`\)/);
  });
});
