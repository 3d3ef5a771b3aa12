// A flag that sets a kind's own setting says what the kind's rule says of it:
// its help and default are the registry's, not a copy that could drift.
import { describe, it, expect } from 'vitest';
import { RUN_FLAGS } from '../../lib/run/run-flags.js';
import { registryDescriptors } from '../../lib/run/registries.js';

const kinds = Object.values(registryDescriptors()).flat();
/** The setting a config key names, with the kind that has it: `locomotion.seconds`, or a top-level one (the GA's). */
function settingAt(key) {
  const [head, tail] = key.split('.');
  const kind = tail ? kinds.find((k) => k.settingsKey === head) : kinds.find((k) => k.settingsKey === null && Object.hasOwn(k.settings, head));
  return kind && { kind, spec: kind.settings[tail ?? head] };
}

describe('RUN_FLAGS', () => {
  const rows = RUN_FLAGS.filter((r) => r.key && settingAt(r.key));

  it('has flags for kinds\' own settings (the GA\'s, the locomotion profile\'s)', () => {
    expect(rows.map((r) => r.flag)).toEqual(expect.arrayContaining(['mutation-rate', 'elites', 'selection', 'seconds', 'froude']));
  });

  it.each(rows.map((r) => [r.flag, r]))('--%s: the setting\'s own help and default', (_, row) => {
    const { spec } = settingAt(/** @type {string} */ (row.key));
    expect(row.help).toContain(spec.description);
    if (row.default !== undefined) expect(row.default).toEqual(spec.default);
    else expect(row.help).toContain(`(default ${spec.default})`);
  });
});
