#!/usr/bin/env node
// Prints the limits table of lib/support/limits.js as docs/limits.md's Markdown
// table; test/limits.test.js checks that the page holds exactly this.
import { fileURLToPath } from 'node:url';
import { LIMITS, LIMIT_PROFILES } from '../lib/support/limits.js';

const MiB = 1024 * 1024;
const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const power = (e) => `10${String(e).split('').map((d) => SUPERSCRIPT[Number(d)]).join('')}`;
/** 12,000; 10⁸ for a round power of ten; 2 MiB, 1 GiB for byte counts. */
function number(n, bytes) {
  if (bytes && n >= MiB && n % MiB === 0) return n >= 1024 * MiB ? `${n / 1024 / MiB} GiB` : `${n / MiB} MiB`;
  const e = Math.floor(Math.log10(n));
  if (n >= 1e7 && n === 10 ** e) return power(e);
  return n.toLocaleString('en-US');
}

/** One bound as the table shows it. */
function cell(l, p) {
  const v = l[p];
  if (v === null) return '—';
  if (v === 'cores') return 'the cores';
  const bytes = l.unit === 'bytes';
  const shown = `${number(v, bytes)}${l.unit && !bytes ? ` ${l.unit}` : ''}`;
  return l.min !== undefined ? `${l.min}–${shown}` : shown;
}

/** @returns {string} the Markdown table */
export function limitsTable() {
  const rows = Object.entries(LIMITS).map(([name, l]) => `| \`${name}\` | ${l.what} | ${LIMIT_PROFILES.map((p) => cell(l, p)).join(' | ')} | ${l.why} |`);
  return ['| limit | what it bounds | library and CLI | studio | queue worker | why |', '|---|---|---|---|---|---|', ...rows].join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) process.stdout.write(`${limitsTable()}\n`);
