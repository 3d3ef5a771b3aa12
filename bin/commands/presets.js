// skelevo presets: the built-in creatures, one line each.
import { listPresets, loadPreset, bodyLength, formatLength, formatMass } from '../../lib/internals.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('presets')
    .description('list the built-in creatures')
    .action(() => {
      for (const name of listPresets()) {
        const m = loadPreset(name);
        cli.out.write(`${name.padEnd(10)} ${String(m.joints.length).padStart(2)} joints, ${m.bones.length} bones, `
          + `body ${formatLength(bodyLength(m))}, ${formatMass(m.mass)}, goal ${m.goal.distance} m  ${/** @type {{ description?: string }} */ (m.document).description ?? ''}\n`);
      }
    });
}
