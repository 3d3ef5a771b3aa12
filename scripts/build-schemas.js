// The parts of schemas/*.json that the registries own, regenerated from them
// (lib/run/registries.js): the enums of optimizers, controllers, fitness
// profiles, tasks and terrain kinds, and each kind's settings object. The
// rest of each schema (the fields no registry owns) is edited by hand in the
// file itself; this only rewrites what it owns, and formats the file, so
// that running it twice gives the same bytes. scripts/build-validators.js
// runs it before compiling the validators; test/generated.test.js fails
// while a schema is out of date.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { registryDescriptors } from '../lib/run/registries.js';
import { OPTIMIZERS } from '../lib/optimizers/index.js';
import { LEGACY_PROFILES } from '../lib/fitness/index.js';

/**
 * JSON in the schemas' style: an object or array on one line when it holds
 * no object (a field's own schema, however long its description) or fits in
 * 100 columns, else one member a line.
 * @param {unknown} v
 * @param {string} [indent]
 * @returns {string}
 */
export function formatJson(v, indent = '') {
  if (v === null || typeof v !== 'object') return JSON.stringify(v);
  const one = oneLine(v);
  const leaf = (Array.isArray(v) ? v : Object.values(v)).every((x) => x === null || typeof x !== 'object' || (Array.isArray(x) && x.every((y) => y === null || typeof y !== 'object')));
  if (indent && (leaf || indent.length + one.length <= 100)) return one;
  const inner = `${indent}  `;
  const items = Array.isArray(v) ? v.map((x) => inner + formatJson(x, inner))
    : Object.entries(v).map(([k, x]) => `${inner}${JSON.stringify(k)}: ${formatJson(x, inner)}`);
  return Array.isArray(v) ? `[\n${items.join(',\n')}\n${indent}]` : `{\n${items.join(',\n')}\n${indent}}`;
}

/** @param {unknown} v @returns {string} */
function oneLine(v) {
  if (Array.isArray(v)) return v.length ? `[${v.map(oneLine).join(', ')}]` : '[]';
  if (v && typeof v === 'object') {
    const e = Object.entries(v);
    return e.length ? `{ ${e.map(([k, x]) => `${JSON.stringify(k)}: ${oneLine(x)}`).join(', ')} }` : '{}';
  }
  return JSON.stringify(v);
}

/** "a, b or c" */
const listed = (words) => (words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} or ${words.at(-1)}`);

/** A kind's settings as a schema object: its own keys only, each its rule's spec. */
const settingsSchema = (kind, whose) => ({
  type: 'object',
  additionalProperties: false,
  description: `the settings of ${kind.label}, with ${whose} ${JSON.stringify(kind.name)}`,
  properties: kind.settings,
});

/**
 * `properties` with `owned` replaced or added: a key already there keeps its
 * place; a new one goes after the last key of its group there, else after
 * `after`.
 * @param {Record<string, unknown>} properties
 * @param {Record<string, unknown>} owned
 * @param {string} after
 */
function placed(properties, owned, after) {
  const keys = Object.keys(properties);
  const out = { ...properties };
  let anchor = after;
  for (const [k, v] of Object.entries(owned)) {
    if (Object.hasOwn(out, k)) { out[k] = v; anchor = k; continue; }
    const at = keys.indexOf(anchor) + 1;
    keys.splice(at, 0, k);
    out[k] = v;
    anchor = k;
  }
  return Object.fromEntries(keys.map((k) => [k, out[k]]));
}

/** Each schema that lists kinds: how to bring its registry-owned parts up to date. */
const UPDATES = {
  config(schema, r) {
    const p = schema.properties;
    const byKey = (kinds, whose) => Object.fromEntries(kinds.filter((k) => k.settingsKey).map((k) => [k.settingsKey, settingsSchema(k, whose)]));
    const ga = r.optimizers.find((o) => OPTIMIZERS[o.name].topLevelSettings);
    let props = { ...p };
    if (ga) props = placed(props, ga.settings, 'populationSize');
    props.task = { enum: r.tasks.map((t) => t.name), description: `what the creature is asked to do (docs/tasks.md): ${listed(r.tasks.map((t) => `${t.name} (${t.label})`))}, the first by default` };
    props.fitness.oneOf[0].enum = [...r.fitness.map((f) => f.name), ...Object.keys(LEGACY_PROFILES)];
    props.optimizer = { enum: r.optimizers.map((o) => o.name), description: `the search (docs/optimizers.md): ${listed(r.optimizers.map((o) => o.label))}, the first by default` };
    props = placed(props, byKey(r.optimizers, 'optimizer'), 'evaluations');
    props.controller = { enum: r.controllers.map((c) => c.name), description: `what drives the joints (docs/controllers.md): ${listed(r.controllers.map((c) => c.label))}, the first by default` };
    props = placed(props, byKey(r.controllers, 'controller'), 'controller');
    props = placed(props, byKey(r.fitness, 'fitness'), 'bodyRange');
    schema.properties = props;
  },
  elite(schema, r) {
    schema.properties.controller.properties.kind = { enum: r.controllers.map((c) => c.name) };
  },
  checkpoint(schema) {
    // the GA's states name no optimizer (the report's, from before there were others)
    schema.properties.state.properties.optimizer = { enum: Object.values(OPTIMIZERS).map((o) => o.stateTag).filter(Boolean) };
  },
  skeleton(schema, r) {
    const terrain = schema.properties.world.properties.terrain;
    terrain.properties.kind = { enum: r.terrain.map((t) => t.name) };
    // one block per kind: what its world.terrain may hold (a size's default is in body lengths, not the metres given here)
    terrain.allOf = r.terrain.map((t) => ({
      if: { type: 'object', properties: { kind: { const: t.name } } },
      then: {
        type: 'object',
        description: t.label,
        additionalProperties: false,
        ...(t.required.length ? { required: t.required } : {}),
        properties: {
          kind: true,
          ...(t.seeded ? { seed: { $ref: '#/definitions/terrainSeed' }, start: { $ref: '#/definitions/terrainStart' } } : {}),
          ...Object.fromEntries(Object.entries(t.settings).map(([k, { default: _, ...spec }]) => [k, spec])),
        },
      },
    }));
  },
};

/** The names of the schemas with parts the registries own. */
export const GENERATED_SCHEMAS = Object.freeze(Object.keys(UPDATES));

/**
 * The text of each schema with parts the registries own, by absolute path,
 * from the file as it stands.
 * @param {string} dir  schemas/
 */
export function schemaFiles(dir) {
  const r = registryDescriptors();
  return Object.fromEntries(Object.entries(UPDATES).map(([name, update]) => {
    const file = join(dir, `${name}.schema.json`);
    const schema = JSON.parse(readFileSync(file, 'utf8'));
    update(schema, r);
    return [file, `${formatJson(schema)}\n`];
  }));
}
