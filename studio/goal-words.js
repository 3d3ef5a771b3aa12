// What "the goal" is, in the words of a run's task (lib/fitness/tasks.js), so that
// one run never says "goal reached" in one place and "not reached" in
// another: a climb is done at the top of the stairs and a jump at its
// height, whatever the head's distance to the goal line, which the gait's
// steps and the replay's clock measure and name as the goal line.

/**
 * @param {string | undefined} task  config.task
 * @returns {{ goal: string, done: string, mark: string, line: boolean, ring: string }}
 *   goal: what the task's goal is;
 *   done: the task is done, as a status says it; mark: beside an elite in a list;
 *   line: whether the task's goal is the goal line itself; ring: what an archive cell's ring says
 */
export function goalWords(task = 'distance') {
  if (task === 'climb') return { goal: 'the top of the stairs', done: 'top of the stairs reached', mark: '(top reached)', line: false, ring: 'reaches the top of the stairs' };
  if (task === 'jump') return { goal: 'every body off the ground by a quarter of its size', done: 'jump height reached', mark: '(jumped)', line: false, ring: 'jumps high enough' };
  return { goal: 'the goal line', done: 'goal reached', mark: '(goal)', line: true, ring: 'reaches the goal' };
}
