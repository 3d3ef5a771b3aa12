// @ts-check
// The static page's "import run…": a run folder as a zip (a download of this
// page's, or a `skelevo evolve --out` directory zipped) uploaded back into
// the runs list, checked by the local runner within the studio's limits
// (local/run-folder-read.js), with one line saying what came of it.
import { api } from './api.js';
import { within } from './dom.js';

/** @param {{ root: HTMLElement, runs: { refreshList: () => Promise<void> } }} o  root: the runs panel, under whose title it goes */
export function addRunUpload({ root, runs }) {
  const { part } = within(root);
  const upload = document.createElement('p');
  upload.className = 'toolbar';
  upload.innerHTML = '<label class="file" title="a run folder as a zip: a download of this page, or a skelevo evolve --out directory">import run… <input type="file" id="import-run" accept=".zip,application/zip"></label> <span id="import-run-message" class="message" role="status"></span>';
  part('runs-title').after(upload);
  const input = /** @type {HTMLInputElement} */ (upload.querySelector('input'));
  const status = part('import-run-message');
  input.onchange = async () => {
    const file = input.files?.[0];
    if (!file) return;
    input.value = ''; // the same file can be imported again
    status.textContent = `reading ${file.name}…`;
    try {
      const s = /** @type {{ id: string }} */ (await api('/api/runs/import', { zip: file }));
      status.textContent = `imported ${file.name} as run ${s.id}`;
      await runs.refreshList();
    } catch (e) {
      status.textContent = `import failed: ${e instanceof Error ? e.message : String(e)}`;
    }
  };
}
