// skelevo doctor finds a running Redis at the URL it is given. Starts a
// redis-server of its own, so it is in npm run test:all's redis project.
import { describe, expect } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { createServer } from 'node:net';
import { itWith } from '../support/requirements.js';

const BIN = fileURLToPath(new URL('../../bin/skelevo.js', import.meta.url));
const doctor = (args) => {
  const r = spawnSync(process.execPath, [BIN, 'doctor', ...args], { encoding: 'utf8' });
  return { code: r.status, out: r.stdout, err: r.stderr };
};
const freePort = () => new Promise((resolve) => { const s = createServer().listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); }); });

describe('skelevo doctor with a Redis', () => {
  itWith(['redis'], 'says that a running Redis answers, at the URL given', async () => {
    const port = await freePort();
    const server = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
    try {
      let r;
      for (let i = 0; i < 50; i++) {
        await new Promise((resolve) => setTimeout(resolve, 100));
        r = doctor(['--queue', `redis://127.0.0.1:${port}`]);
        if (/a Redis answers/.test(r.out)) break;
      }
      expect(r.out).toMatch(new RegExp(`^ok +redis +a Redis answers at 127\\.0\\.0\\.1:${port}: evolve --queue and skelevo worker work$`, 'm'));
    } finally {
      server.kill();
    }
  });
});
