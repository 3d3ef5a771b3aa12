// @ts-check
// What "the goal" is, in the words of a run's task and profile: the
// library's (lib/fitness/goal-words.js), so that the studio says what the CLI
// and the plot say.
export { goalWords } from '../lib/fitness/goal-words.js';
