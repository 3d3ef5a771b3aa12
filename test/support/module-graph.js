// The static import graph of an ES module, as V8 itself parses it: every
// module reachable from an entry file, each with its import specifiers
// exactly as written. V8's parser (vm.SourceTextModule) is only exposed
// behind --experimental-vm-modules, so the graph is built in a child process
// started with that flag.
import { spawnSync } from 'node:child_process';
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';

const SELF = fileURLToPath(import.meta.url);

/**
 * @param {string} entry  absolute path of an ES module
 * @returns {Record<string, string[]>}  absolute path of each reachable module → its import specifiers
 */
export function moduleGraph(entry) {
  const r = spawnSync(process.execPath, ['--experimental-vm-modules', '--no-warnings', SELF, entry], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`could not parse the modules reachable from ${entry}:\n${r.stderr}`);
  return JSON.parse(r.stdout);
}

/**
 * Source text without its comments, so that JSDoc's `import('./x.js')` type
 * references are not mistaken for code. Strings are kept whole, since they may
 * hold comment-like text (URLs in the compiled schemas).
 */
export function withoutComments(source) {
  return source.replace(/(["'`])(?:\\[\s\S]|(?!\1)[^\\])*\1|\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (m, quote) => (quote ? m : ' '));
}

async function walk(entry) {
  const { SourceTextModule } = await import('node:vm');
  const graph = {};
  const pending = [entry];
  while (pending.length) {
    const file = pending.pop();
    if (graph[file]) continue;
    graph[file] = new SourceTextModule(readFileSync(file, 'utf8'), { identifier: file }).dependencySpecifiers;
    for (const spec of graph[file]) {
      if (!spec.startsWith('./') && !spec.startsWith('../')) continue;
      const target = fileURLToPath(new URL(spec, pathToFileURL(file)));
      if (target.endsWith('.js') && existsSync(target)) pending.push(target);
    }
  }
  return graph;
}

if (process.argv[1] === SELF) process.stdout.write(JSON.stringify(await walk(process.argv[2])));
