// skelevo validate: whether a file skelevo reads is one it would accept.
import { validateFile } from '../../lib/index.js';

/** @param {import('commander').Command} program */
export function register(program) {
  program.command('validate')
    .description('check a skeleton, elite, config or checkpoint file')
    .argument('<file>', 'a JSON file skelevo reads')
    .action((file) => {
      process.stdout.write(`${file}: ${validateFile(file).summary}\n`);
    });
}
