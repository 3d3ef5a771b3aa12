// skelevo plot: a run's fitness per generation, and its elite's gait, as a PNG.
import { basename, extname } from 'node:path';
import { SkelevoError, readGenerations, plotGenerations, goalLevelOf, goalWordsOf, runFile } from '../../lib/internals.js';
import { integerIn } from '../parse.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('plot')
    .description('plot elite, best, mean and worst fitness per generation to a PNG, and the elite\'s gait below when the run measured it')
    .argument('<path>', 'generations.jsonl, or a run directory (its generations.jsonl)')
    .requiredOption('--out <file>', 'PNG file to write, named .png (required)')
    .option('--width <px>', 'image width', integerIn(100, 8192), 900)
    .option('--height <px>', 'image height (default 500, or 700 with the gait panel)', integerIn(100, 8192))
    .option('--title <text>', 'chart title', 'fitness per generation')
    .action(async (path, o) => {
      // before reading the run: the plot is PNG bytes, and a .jpg holding them would lie
      if (extname(o.out).toLowerCase() !== '.png') throw new SkelevoError(`expected a .png file name (the plot is a PNG), found "${basename(o.out)}"`, { path: '--out' });
      const file = runFile(path, 'generations.jsonl');
      const generations = readGenerations(file);
      await plotGenerations(generations, o.out, { width: o.width, height: o.height, title: o.title, goal: goalLevelOf(file), words: goalWordsOf(file) });
      cli.out.write(`wrote ${o.out} (${generations.length} generations)\n`);
    });
}
