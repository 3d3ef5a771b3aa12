// @ts-check
// Files the page hands to the browser, named for what they hold: the
// creature, the run and the generation, so that two downloads never both
// arrive as elite.json.

const part = (/** @type {unknown} */ s) => String(s).replace(/[^\w.-]+/g, '-').replace(/^-+|-+$/g, '');

/**
 * `mudfish-seed1-generation-12`: a run id that already starts with the
 * creature's name (the studio's and the CLI's do) is not repeated.
 * @param {{ creature: string, run?: string | null, generation?: number | null }} o  run: absent for an imported elite
 * @param {string} ext  the file's extension, without its dot
 */
export function eliteFileName({ creature, run, generation }, ext) {
  const c = part(creature) || 'creature';
  const r = run ? part(run) : 'imported';
  const stem = r.startsWith(`${c}-`) || r === c ? r : `${c}-${r}`;
  return `${stem}-generation-${generation ?? 0}.${ext}`;
}

/**
 * @param {Blob} blob
 * @param {string} name  the file name the browser saves it as
 */
export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

export const jsonBlob = (/** @type {unknown} */ value) => new Blob([`${JSON.stringify(value, null, 2)}\n`], { type: 'application/json' });
