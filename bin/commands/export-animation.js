// skelevo export-animation: an elite's bones as keyframes, in skelevo's
// format and Spine's.
import { SkelevoError, readEliteFile, engineForElite, writeAnimationFiles, runFile, LOOP_DEFAULTS } from '../../lib/internals.js';
import { real, positive, directory } from '../parse.js';
import { namingFlags } from '../exits.js';
import { Option } from 'commander';
import { gaitLoopOf, LOOP_CUTS } from '../print.js';
import { preparedOrNamed, noteMismatch } from './render.js';

/**
 * @param {import('commander').Command} program
 * @param {import('../program.js').Cli} cli  where this run's output and exit code go
 */
export function register(program, cli) {
  program.command('export-animation')
    .description('re-simulate an elite, check its fitness, and write its bones\' keyframes: animation.json (skelevo\'s format, docs/animation.md) and animation.spine.json (Spine JSON)')
    .argument('<path>', 'elite.json, or a run directory (its elite.json)')
    .requiredOption('--out <dir>', 'output directory (required)', directory)
    .option('--loop', 'one seamless gait cycle, in place (as render --loop cuts it); refused when the motion has no cycle', false)
    .addOption(new Option('--loop-cut <where>', 'with --loop: cut the loop from the motion past the goal (the simulation run on with the goal out of reach) or from the recorded replay, before the goal')
      .choices(LOOP_CUTS).default('past-goal'))
    .option('--seam-tolerance <share>', 'with --loop: the largest seam pose error accepted, as a share of the creature\'s size', real(0.0001, 1), LOOP_DEFAULTS.tolerance)
    .option('--position-tolerance <m>', 'keep only the keys needed to re-create every frame within this many metres (0: every frame)', real(0, 10), 0)
    .option('--rotation-tolerance <deg>', 'and within this many degrees (0: every frame)', real(0, 180), 0)
    .option('--scale <px>', 'Spine units per metre', positive, 100)
    .option('--engine <name|path>', 'physics adapter (default: the one the elite records)')
    .option('--allow-mismatch', 'export an elite whose replay no longer scores what it recorded (another engine build or runtime, an edited file), saying by how much, rather than refusing it', false)
    .action((path, o, cmd) => namingFlags(async () => {
      // as render: a flag that would do nothing without --loop is refused, not ignored
      for (const [key, flag] of [['seamTolerance', '--seam-tolerance'], ['loopCut', '--loop-cut']]) {
        if (cmd.getOptionValueSource(key) === 'cli' && !o.loop) throw new SkelevoError('is for --loop (a gait loop): give --loop, or leave it out', { path: flag });
      }
      const file = runFile(path, 'elite.json');
      const elite = readEliteFile(file);
      const engine = await engineForElite(elite, o.engine);
      const replay = preparedOrNamed(elite, engine, { file, allowMismatch: o.allowMismatch, pastTheGoal: o.loop && o.loopCut === 'past-goal' });
      if (o.allowMismatch) noteMismatch(cli.err, elite, engine, replay, file);
      const loop = o.loop ? gaitLoopOf(cli.out, replay, file, o.seamTolerance) : null;
      const r = writeAnimationFiles(replay, o.out, { loop, position: o.positionTolerance, rotation: (o.rotationTolerance * Math.PI) / 180, scale: o.scale });
      cli.out.write(`wrote ${r.files.join(' and ')} (${r.doc.bones.length} bones, ${r.doc.frames} frames over ${r.doc.duration.toFixed(2)} s; `
        + `${r.keys} keys, ${r.spineKeys} Spine keys)\n`);
    }, { engine: '--engine', scale: '--scale', position: '--position-tolerance', rotation: '--rotation-tolerance' }));
}
