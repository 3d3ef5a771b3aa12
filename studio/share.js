// @ts-check
// The static page's share links (share-link.js) in the page: a "share link"
// button beside start that puts a link to the drawing, the form's settings
// and the elite shown into a box (and the clipboard), and a link opened that
// fills the editor, the form and the replay with what it holds, or says in
// one line why it will not.
import { debug } from './debug.js';
import { encodeShare, decodeShare, SHARE_PREFIX } from './share-link.js';

/**
 * The share box has no panel of its own: its button and its box are placed
 * in the run form's, and what it reads and fills belongs to the editor, the
 * form and the replay, each reached through what app.js passes in.
 * @param {{
 *   editor: { doc: unknown, valid: boolean, validation: string, load: (doc: unknown, what: string) => void },
 *   replay: { elite: unknown },
 *   form: Pick<ReturnType<typeof import('./run-form.js').createRunForm>, 'read' | 'showProblem' | 'show'>,
 *   showElite: (elite: unknown) => void,
 *   buttonAfter: Element, boxAfter: Element,
 * }} o  form: the run form's API (its settings read, its problem shown, filled from a link);
 *   showElite: replays an elite a link carries; buttonAfter, boxAfter: where the button (beside start) and the box go
 */
export function createShare({ editor, replay, form, showElite, buttonAfter, boxAfter }) {
  const button = document.createElement('button');
  button.type = 'button';
  button.id = 'share';
  button.textContent = 'share link';
  button.title = 'a link that opens this creature, these settings and the elite shown, in any browser';
  buttonAfter.after(button);
  const box = document.createElement('p');
  box.className = 'share';
  box.innerHTML = '<label>share link <input id="share-url" readonly spellcheck="false"></label> <span id="share-message" class="message" role="status"></span>';
  boxAfter.after(box);
  const url = /** @type {HTMLInputElement} */ (box.querySelector('input'));
  const message = /** @type {HTMLElement} */ (box.querySelector('span'));
  const say = (/** @type {string} */ text, kind = '') => {
    message.textContent = text;
    message.className = `message ${kind}`;
  };

  button.onclick = async () => {
    const { options, problem } = form.read();
    form.showProblem(problem);
    if (problem) { say('fix the settings first', 'error'); return; }
    if (!editor.valid) { say(`the skeleton is not valid yet: ${editor.validation}`, 'error'); return; }
    try {
      const elite = replay.elite;
      const hash = await encodeShare({ skeleton: editor.doc, options, elite });
      const link = `${location.href.split('#')[0]}${hash}`;
      url.value = link;
      const copied = await navigator.clipboard?.writeText(link).then(() => true, () => false);
      say(`${link.length.toLocaleString('en-US')} characters: the creature, the settings${elite ? ' and the elite shown' : ''}${copied ? ' (copied)' : ''}`, 'ok');
    } catch (e) {
      say(`no link: ${e instanceof Error ? e.message : String(e)}`, 'error');
    }
  };

  return {
    /** Opens the link the page was opened with, if it is one; its problem in one line if it is not sound. */
    async open() {
      if (!location.hash.startsWith(SHARE_PREFIX.slice(0, 7))) return null;
      const hash = location.hash;
      // read once: a reload brings back the drawing as it is then, not the link's again
      history.replaceState(null, '', location.href.split('#')[0]);
      let share;
      const t0 = performance.now();
      try {
        share = await decodeShare(hash);
      } catch (e) {
        say(String(e), 'error');
        return null;
      } finally {
        // how long the link took to read, refused or not (the tests bound it)
        debug.shareMs = performance.now() - t0;
      }
      editor.load(share.skeleton, 'opened the creature of a share link (undo brings your drawing back)');
      const terrain = share.options.terrain ? { kind: share.options.terrain, ...(Number.isInteger(share.options.terrainSeed) ? { seed: share.options.terrainSeed } : {}) } : null;
      form.show(share.config, terrain);
      if (share.elite) showElite(share.elite);
      say(`opened a share link: ${share.model.name}${share.elite ? ', with its elite in the replay' : ''}; start runs it`, 'ok');
      return share;
    },
  };
}
