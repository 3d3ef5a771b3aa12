// The file formats the docs show as examples, and how test/docs-formats.test.js
// holds each example to the file skelevo writes. docs/contributing.md is the
// convention: a ```json block right after `<!-- format: NAME -->`.
import { readFileSync } from 'node:fs';

const MARKER = /^<!-- format: (?<name>[\w.-]+) -->$/;
/** Stands for any value, or (as a key) for keys the example leaves out. */
export const ANY = '…';
/** Keys whose value is the format's identity, not an example value: they must be equal (a `version` when it is a number, not the package's). */
const EXACT = new Set(['version', 'format', 'kind', 'spine']);

/**
 * @typedef {object} FormatExample
 * @property {string} name   the format, as the marker names it (elite.json, generations.jsonl)
 * @property {string} file   README.md, docs/runs.md
 * @property {number} line   1-based line of the fence
 * @property {unknown} example  the block, parsed
 */

/**
 * The marked examples of one Markdown text, in order.
 * @param {string} text
 * @param {string} file
 * @returns {FormatExample[]}
 */
export function formatExamples(text, file) {
  const lines = text.split('\n');
  /** @type {FormatExample[]} */
  const examples = [];
  for (let i = 0; i < lines.length; i++) {
    const open = /^(`{3,})/.exec(lines[i]);
    if (open) { // an unmarked block, whose text may show a marker without being one (docs/contributing.md's)
      i++;
      while (i < lines.length && !lines[i].startsWith(open[1])) i++;
      continue;
    }
    if (!lines[i].startsWith('<!-- format')) continue;
    const marker = MARKER.exec(lines[i].trim());
    if (!marker?.groups) throw new Error(`${file}:${i + 1}: a <!-- format: NAME --> marker that does not parse`);
    if (!/^```json\s*$/.test(lines[i + 1] ?? '')) throw new Error(`${file}:${i + 1}: <!-- format --> must be followed on the next line by a \`\`\`json fence`);
    let end = i + 2;
    while (end < lines.length && !lines[end].startsWith('```')) end++;
    if (end === lines.length) throw new Error(`${file}:${i + 2}: the fence is never closed`);
    let example;
    try {
      example = JSON.parse(lines.slice(i + 2, end).join('\n'));
    } catch (error) {
      throw new Error(`${file}:${i + 2}: the ${marker.groups.name} example is not JSON: ${/** @type {Error} */ (error).message}`);
    }
    examples.push({ name: marker.groups.name, file, line: i + 2, example });
    i = end;
  }
  return examples;
}

/** @param {string | URL} root @param {string} file */
export function readFormatExamples(root, file) {
  return formatExamples(readFileSync(new URL(file, root), 'utf8'), file);
}

const typeOf = (v) => (v === null ? 'null' : Array.isArray(v) ? 'array' : typeof v);

/**
 * Where a real document departs from an example, as "path: what" lines (none: it matches).
 * - `"…"` as a value matches anything; as a key, it lets the real object hold keys the example leaves out.
 * - `null` matches null or a value: a field that is empty in the example run (`stepsToGoal` before the goal).
 * - A key ending in `?` is optional: checked when the real document has it.
 * - Any other object has exactly the example's keys.
 * - Each element of a real array must match one of the example's elements (an array of only `"…"`, or none, matches any).
 * - Other values must have the example's JSON type; `format`, `kind`, `spine` and a numeric `version` its value.
 * @param {unknown} example
 * @param {unknown} real
 * @param {string} [path]
 * @returns {string[]}
 */
export function departures(example, real, path = '') {
  if (example === ANY || example === null) return [];
  const want = typeOf(example);
  const found = typeOf(real);
  if (want !== found) return [`${path || '(the document)'}: the docs show ${want === 'array' || want === 'object' ? `an ${want}` : `a ${want}`}, the file has ${found === 'null' ? 'null' : found === 'array' || found === 'object' ? `an ${found}` : `a ${found}`}`];
  if (want === 'array') {
    const shapes = /** @type {unknown[]} */ (example).filter((e) => e !== ANY);
    if (!shapes.length) return [];
    const out = [];
    /** @type {unknown[]} */ (real).forEach((element, i) => {
      const each = shapes.map((shape) => departures(shape, element, `${path}[${i}]`));
      if (each.every((d) => d.length)) out.push(...each.reduce((a, b) => (b.length < a.length ? b : a)));
    });
    return out;
  }
  if (want === 'object') {
    const ex = /** @type {Record<string, unknown>} */ (example);
    const re = /** @type {Record<string, unknown>} */ (real);
    const out = [];
    const documented = new Set();
    for (const [rawKey, value] of Object.entries(ex)) {
      if (rawKey === ANY) continue;
      const optional = rawKey.endsWith('?');
      const key = optional ? rawKey.slice(0, -1) : rawKey;
      documented.add(key);
      const at = path ? `${path}.${key}` : key;
      if (!(key in re)) { if (!optional) out.push(`${at}: the docs show it, the file has no such field`); continue; }
      out.push(...departures(value, re[key], at));
    }
    if (!(ANY in ex)) {
      for (const key of Object.keys(re)) if (!documented.has(key)) out.push(`${path ? `${path}.${key}` : key}: the file has it, the docs do not show it`);
    }
    return out;
  }
  const key = path.split('.').pop() ?? '';
  if (EXACT.has(key) && (key !== 'version' || typeof example === 'number') && example !== real) return [`${path}: the docs show ${JSON.stringify(example)}, the file has ${JSON.stringify(real)}`];
  return [];
}
