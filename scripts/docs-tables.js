// The docs' tables of kinds and their settings, generated from the registries
// (lib/run/registries.js): each sits between `<!-- generated: NAME -->` and
// `<!-- /generated: NAME -->` in its page, and only what lies between is
// rewritten, so the prose around it stays the writers'. scripts/build-validators.js
// writes them with the schemas; test/generated.test.js fails while one is out of date.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { registryDescriptors } from '../lib/run/registries.js';

/** A number as the docs write it: 1e14, not 100000000000000. */
const num = (x) => (typeof x !== 'number' ? String(x) : Math.abs(x) >= 1e6 ? x.toExponential().replace('e+', 'e') : String(x));

/**
 * What a setting's spec accepts, in a few words: `[0, 3]`, `(0, 10] or 1 to 8 of them`.
 * @param {Record<string, any>} spec
 * @returns {string}
 */
export function specRange(spec) {
  if (spec.enum) return spec.enum.map((v) => `\`${v}\``).join(', ');
  if (spec.oneOf) return spec.oneOf.map(specRange).join(', or ');
  const types = [spec.type].flat();
  if (types.includes('integer') || types.includes('number')) {
    const low = spec.exclusiveMinimum !== undefined ? `(${num(spec.exclusiveMinimum)}` : `[${num(spec.minimum ?? '−∞')}`;
    const high = spec.maximum !== undefined ? `${num(spec.maximum)}]` : '∞)';
    return `${types.includes('integer') ? 'an integer' : 'a number'} in ${low}, ${high}`;
  }
  if (types.includes('array')) return `${spec.minItems ?? 0} to ${spec.maxItems ?? 'any number'} of ${spec.items ? specRange(spec.items) : 'values'}`;
  if (types.includes('boolean')) return 'true or false';
  if (spec.type === 'object') return 'an object';
  return types.map((t) => (t === 'null' ? 'null' : `a ${t}`)).join(' or ');
}

const cell = (s) => String(s).replace(/\|/g, '\\|').replace(/\n/g, ' ');
const table = (head, rows) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.map(cell).join(' | ')} |`)].join('\n');
// a default that is the problem's or the run's (CMA-ES's λ) is said in the meaning
const shown = (v) => (v === undefined ? 'see meaning' : typeof v === 'number' ? num(v) : `\`${JSON.stringify(v)}\``);

/** A kind's settings: one row each, in its rules' order. */
const settingsTable = (kind, where) => (Object.keys(kind.settings).length
  ? table([`setting (${where})`, 'default', 'accepts', 'meaning'], Object.entries(kind.settings)
    .map(([k, s]) => [`\`${k}\``, shown(s.default), specRange(s), s.description ?? '']))
  : `${kind.label} has no settings.`);

/** A registry's kinds: one row each, the first the default. */
const kindsTable = (flag, kinds) => table([flag, 'label', 'what it is'], kinds.map((k, i) => [`\`${k.name}\`${i === 0 ? ' (default)' : ''}`, k.label, k.description]));

/** Every generated table by name, with the page it sits in. */
export function docsTables() {
  const r = registryDescriptors();
  const where = (k, whose) => (k.settingsKey ? `\`config.${k.settingsKey}\`` : `the config's top level, with ${whose} ${k.name}`);
  return {
    'optimizers.md': {
      optimizers: kindsTable('`--optimizer`', r.optimizers),
      ...Object.fromEntries(r.optimizers.map((o) => [`optimizer-settings-${o.name}`, settingsTable(o, where(o, 'optimizer'))])),
    },
    'controllers.md': {
      controllers: kindsTable('`--controller`', r.controllers),
      ...Object.fromEntries(r.controllers.map((c) => [`controller-settings-${c.name}`, settingsTable(c, where(c, 'controller'))])),
    },
    'fitness.md': {
      'fitness-profiles': kindsTable('`--fitness`', r.fitness),
      ...Object.fromEntries(r.fitness.filter((p) => p.settingsKey).map((p) => [`fitness-settings-${p.name}`, settingsTable(p, where(p, 'fitness'))])),
      tasks: kindsTable('`--task`', r.tasks),
    },
    'terrain.md': {
      terrain: table(['`world.terrain.kind`', 'what it is', 'sizes (default: in body lengths; difficulty, a factor)'], r.terrain.map((t) => [`\`${t.name}\`${t.name === 'flat' ? ' (default)' : ''}`, t.description,
        Object.entries(t.settings).map(([k, s]) => (s.default === undefined ? `\`${k}\`` : `\`${k}\` ${s.default}`)).join(', ') || '—'])),
    },
  };
}

/**
 * The text of each page with generated tables, by absolute path: each
 * marked block's content replaced by its table; a table the page has no
 * marks for yet goes at its end under its marks, and marks of a table no
 * longer generated are refused (a kind removed leaves no stale table).
 * @param {string} dir  docs/
 */
export function docsFiles(dir) {
  return Object.fromEntries(Object.entries(docsTables()).map(([page, tables]) => {
    const file = join(dir, page);
    let text = readFileSync(file, 'utf8');
    for (const m of text.matchAll(/<!-- generated: ([\w-]+) -->/g)) {
      if (!Object.hasOwn(tables, m[1])) throw new Error(`docs/${page}: no table is generated as "${m[1]}" any more: remove its block`);
    }
    for (const [name, body] of Object.entries(tables)) {
      const open = `<!-- generated: ${name} -->`;
      const close = `<!-- /generated: ${name} -->`;
      const block = `${open}\n${body}\n${close}`;
      const at = text.indexOf(open);
      const end = text.indexOf(close);
      if (at < 0) text = `${text.replace(/\n*$/, '')}\n\n${block}\n`;
      else if (end < at) throw new Error(`docs/${page}: "${open}" has no "${close}" after it`);
      else text = text.slice(0, at) + block + text.slice(end + close.length);
    }
    return [file, text];
  }));
}
