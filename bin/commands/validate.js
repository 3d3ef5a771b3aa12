// skelevo validate: whether a file skelevo reads is one it would accept.
import { validateFile } from '../../lib/index.js';

/** @param {import('commander').Command} program */
export function register(program) {
  program.command('validate')
    .description('check a file skelevo reads or writes: a skeleton, elite, config, checkpoint, animation.json or archive.json')
    .argument('<file>', 'a JSON file skelevo reads')
    .action((file) => {
      process.stdout.write(`${file}: ${validateFile(file).summary}\n`);
    });
}
