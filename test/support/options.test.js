// A rule's spec must say what the rule itself accepts: the schemas, the CLI's
// help and the docs' tables are derived from specs, so a spec that drifted
// from its rule would publish bounds the library does not keep.
import { describe, it, expect } from 'vitest';
import Ajv from 'ajv';
import fc from 'fast-check';
import { integerIn, numberIn, boolean, oneOf, plainObject, withSpec } from '../../lib/support/options.js';

const ajv = new Ajv({ strict: true });
const accepts = (rule) => ajv.compile({ ...rule.spec, description: undefined, default: undefined });
const values = fc.oneof(fc.integer({ min: -20, max: 20 }), fc.double({ min: -20, max: 20, noNaN: true }), fc.constantFrom(0, 1, 3, 10, -0, 0.5, 'x', 'rank', true, null, {}, []));

describe('rules carry their spec', () => {
  it.each([
    ['integerIn(1, 10)', integerIn(1, 10), { type: 'integer', minimum: 1, maximum: 10 }],
    ['integerIn(0) (no top)', integerIn(0), { type: 'integer', minimum: 0 }],
    ['numberIn(0, 3)', numberIn(0, 3), { type: 'number', minimum: 0, maximum: 3 }],
    ['numberIn(0, 10, openMin)', numberIn(0, 10, { openMin: true }), { type: 'number', exclusiveMinimum: 0, maximum: 10 }],
    ['boolean', boolean, { type: 'boolean' }],
    ['oneOf', oneOf(['roulette', 'rank']), { enum: ['roulette', 'rank'] }],
    ['plainObject', plainObject, { type: 'object' }],
  ])('%s: its spec, and JSON Schema judging by it agrees with the rule on every value', (_, rule, spec) => {
    expect(rule.spec).toEqual(spec);
    const schema = accepts(rule);
    fc.assert(fc.property(values, (v) => { expect(schema(v)).toBe(rule(v) === null); }), { numRuns: 300, seed: 3 });
  });

  it('keep their messages', () => {
    expect(integerIn(1, 10)(11)).toBe('expected an integer in [1, 10]');
    expect(numberIn(0, 10, { openMin: true })(0)).toBe('expected a number in (0, 10]');
    expect(oneOf(['a', 'b'])('c')).toBe('expected one of "a", "b"');
    expect(boolean(1)).toBe('expected true or false');
    expect(plainObject([])).toBe('expected an object');
  });

  it('withSpec adds to a rule\'s spec without changing what it accepts', () => {
    const rule = withSpec(numberIn(0, 3), { default: 0.3, description: 'rad' });
    expect(rule.spec).toEqual({ type: 'number', minimum: 0, maximum: 3, default: 0.3, description: 'rad' });
    expect(rule(4)).toBe('expected a number in [0, 3]');
    expect(rule(1)).toBe(null);
  });
});
