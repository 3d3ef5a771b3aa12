#!/usr/bin/env node
// Whether this Node and this machine's Chromium round Math's functions the
// same way: 20,000 arguments each, compared with Object.is. A run whose code
// calls a function that differs (CMA-ES's updates, a CPG's or SIMBICON's
// waves, the locomotion profile) evolves differently in the page than in
// Node, however identical the physics; one that calls none (the GA with the
// open-loop controller under the report's fitness) is the same to the bit.
//
//   node bench/runtime-math.js
import { launchChromium } from '../test/support/browser.js';

const probe = () => {
  const xs = [];
  let s = 12345;
  for (let i = 0; i < 20000; i++) { s = (s * 1103515245 + 12345) % 2147483648; xs.push((s / 2147483648) * 20 - 10); }
  const fns = {
    log: (x) => Math.log(Math.abs(x) + 1e-3), exp: (x) => Math.exp(x), pow: (x) => Math.pow(Math.abs(x), 0.37), sqrt: (x) => Math.sqrt(Math.abs(x)),
    sin: Math.sin, cos: Math.cos, tan: Math.tan, atan: Math.atan, atan2: (x) => Math.atan2(x, 3.1), asin: (x) => Math.asin(x / 10), acos: (x) => Math.acos(x / 10),
    sinh: Math.sinh, cosh: Math.cosh, tanh: Math.tanh, log1p: (x) => Math.log1p(Math.abs(x)), expm1: Math.expm1, log2: (x) => Math.log2(Math.abs(x) + 1),
    log10: (x) => Math.log10(Math.abs(x) + 1), cbrt: Math.cbrt, hypot: (x) => Math.hypot(x, 1.3),
  };
  return Object.fromEntries(Object.entries(fns).map(([k, f]) => [k, xs.map((x) => f(x))]));
};

const node = probe();
const browser = await launchChromium();
const page = await browser.newPage();
const inPage = await page.evaluate(`(${probe.toString()})()`);
const agent = await page.evaluate(() => navigator.userAgent);
await browser.close();
const differs = Object.fromEntries(Object.keys(node).map((k) => [k, node[k].filter((v, i) => !Object.is(v, inPage[k][i])).length]));
console.log(JSON.stringify({ node: process.versions.node, v8: process.versions.v8, chromium: agent, arguments: 20000, differs }, null, 2));
