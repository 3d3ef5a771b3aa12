// skelevo presets: the built-in creatures, one line each.
import { listPresets, loadPreset, bodyLength, formatLength, formatMass } from '../../lib/internals.js';

/** @param {import('commander').Command} program */
export function register(program) {
  program.command('presets')
    .description('list the built-in creatures')
    .action(() => {
      for (const name of listPresets()) {
        const m = loadPreset(name);
        process.stdout.write(`${name.padEnd(10)} ${String(m.joints.length).padStart(2)} joints, ${m.bones.length} bones, `
          + `body ${formatLength(bodyLength(m))}, ${formatMass(m.mass)}, goal ${m.goal.distance} m  ${/** @type {{ description?: string }} */ (m.document).description ?? ''}\n`);
      }
    });
}
