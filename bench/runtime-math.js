#!/usr/bin/env node
// Whether this Node and this machine's Chromium round Math's functions the
// same way, and whether lib/math (fdlibm, as Node 20 computes them) gives the
// same bits in both: 20,000 arguments each, compared with Object.is. Math's
// differ for a few percent of arguments (newer V8 rounds with LLVM-libc,
// Node 20's with fdlibm); the core computes with lib/math, so a run evolves
// the same in the page as in Node.
//
//   node bench/runtime-math.js
import { createServer } from 'node:http';
import { readFileSync, existsSync, statSync } from 'node:fs';
import { join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from '../test/support/browser.js';
import * as ours from '../lib/math/index.js';

const MATH = fileURLToPath(new URL('../lib/math/', import.meta.url));

// Runs where it is pasted: in Node and, as source text, in the page.
const probe = (M) => {
  const xs = [];
  let s = 12345;
  for (let i = 0; i < 20000; i++) { s = (s * 1103515245 + 12345) % 2147483648; xs.push((s / 2147483648) * 20 - 10); }
  const fns = {
    log: (x) => M.log(Math.abs(x) + 1e-3), exp: (x) => M.exp(x), pow: (x) => M.pow(Math.abs(x), 0.37), sqrt: (x) => Math.sqrt(Math.abs(x)),
    sin: M.sin, cos: M.cos, tan: M.tan, atan: M.atan, atan2: (x) => M.atan2(x, 3.1), tanh: M.tanh, expm1: M.expm1,
    asin: M.asin && ((x) => M.asin(x / 10)), acos: M.acos && ((x) => M.acos(x / 10)), sinh: M.sinh, cosh: M.cosh,
    log1p: M.log1p && ((x) => M.log1p(Math.abs(x))), log2: M.log2 && ((x) => M.log2(Math.abs(x) + 1)),
    log10: M.log10 && ((x) => M.log10(Math.abs(x) + 1)), cbrt: M.cbrt, hypot: M.hypot && ((x) => M.hypot(x, 1.3)),
  };
  return Object.fromEntries(Object.entries(fns).filter(([, f]) => f).map(([k, f]) => [k, xs.map((x) => f(x))]));
};

const server = createServer((req, res) => {
  const { pathname } = new URL(req.url, 'http://localhost');
  if (pathname === '/') { res.writeHead(200, { 'content-type': 'text/html' }); return res.end('<!doctype html><title>math</title>'); }
  const file = normalize(join(MATH, pathname.replace(/^\/lib\/math\//, '')));
  if (!pathname.startsWith('/lib/math/') || !file.startsWith(MATH) || !existsSync(file) || !statSync(file).isFile()) { res.writeHead(404); return res.end(); }
  res.writeHead(200, { 'content-type': 'text/javascript' });
  res.end(readFileSync(file));
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const url = `http://127.0.0.1:${server.address().port}/`;

const nodeMath = probe(Math);
const nodeOurs = probe(ours);
const browser = await launchChromium();
try {
  const page = await browser.newPage();
  await page.goto(url);
  const pageMath = await page.evaluate(`(${probe.toString()})(Math)`);
  const pageOurs = await page.evaluate(`import('/lib/math/index.js').then((M) => (${probe.toString()})(M))`);
  const agent = await page.evaluate(() => navigator.userAgent);
  const differs = (a, b) => Object.fromEntries(Object.keys(a).map((k) => [k, a[k].filter((v, i) => !Object.is(v, b[k][i])).length]));
  console.log(JSON.stringify({
    node: process.versions.node, v8: process.versions.v8, chromium: agent, arguments: 20000,
    differs: differs(nodeMath, pageMath),
    libMath: { nodeVsPage: differs(nodeOurs, pageOurs), nodeVsNodeMath: differs(nodeOurs, Object.fromEntries(Object.keys(nodeOurs).map((k) => [k, nodeMath[k]]))) },
  }, null, 2));
} finally {
  await browser.close();
  server.close();
}
