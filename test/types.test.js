// The JSDoc types are checked, not decoration: tsc --checkJs over lib/,
// adapters/ and bin/ (tsconfig.json) must find nothing. The declarations
// users get are built from the same comments (npm run build:types, run by
// npm pack); test/package.test.js compiles a --strict consumer against them.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const ROOT = fileURLToPath(new URL('../', import.meta.url));

describe('types', () => {
  it('type-checks the JavaScript with tsc --checkJs, with no errors', () => {
    const r = spawnSync(process.execPath, [join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc'), '-p', join(ROOT, 'tsconfig.json')], { cwd: ROOT, encoding: 'utf8' });
    expect(r.stdout + r.stderr).toBe('');
    expect(r.status).toBe(0);
  });
});
