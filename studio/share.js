// @ts-check
// The static page's share links (share-link.js) in the page: a "share link"
// button beside start that puts a link to the drawing, the form's settings
// and the elite shown into a box (and the clipboard), and a link opened that
// fills the editor, the form and the replay with what it holds, or says in
// one line why it will not.
import { debug } from './debug.js';
import { encodeShare, decodeShare, SHARE_PREFIX } from './share-link.js';

import { byId, byIdOf } from './dom.js';

const $ = byId;

/**
 * @param {{ editor: { doc: unknown, valid: boolean, load: (doc: unknown, what: string) => void }, replay: { elite: unknown },
 *   form: Pick<ReturnType<typeof import('./run-form.js').createRunForm>, 'read' | 'showProblem' | 'show'> }} o  form: the Evolve form's API
 */
export function createShare({ editor, replay, form }) {
  const button = document.createElement('button');
  button.type = 'button';
  button.id = 'share';
  button.textContent = 'share link';
  button.title = 'a link that opens this creature, these settings and the elite shown, in any browser';
  $('stop').after(button);
  const box = document.createElement('p');
  box.className = 'share';
  box.innerHTML = '<label>share link <input id="share-url" readonly spellcheck="false"></label> <span id="share-message" class="message" role="status"></span>';
  $('start-error').after(box);
  const say = (/** @type {string} */ text, kind = '') => {
    const m = $('share-message');
    m.textContent = text;
    m.className = `message ${kind}`;
  };

  button.onclick = async () => {
    const { options, problem } = form.read();
    form.showProblem(problem);
    if (problem) { say('fix the settings first', 'error'); return; }
    if (!editor.valid) { say(`the skeleton is not valid yet: ${$('validation').textContent}`, 'error'); return; }
    try {
      const elite = replay.elite;
      const hash = await encodeShare({ skeleton: editor.doc, options, elite });
      const url = `${location.href.split('#')[0]}${hash}`;
      byIdOf('share-url', HTMLInputElement).value = url;
      const copied = await navigator.clipboard?.writeText(url).then(() => true, () => false);
      say(`${url.length.toLocaleString('en-US')} characters: the creature, the settings${elite ? ' and the elite shown' : ''}${copied ? ' (copied)' : ''}`, 'ok');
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
      if (share.elite) {
        byIdOf('elite-json', HTMLTextAreaElement).value = JSON.stringify(share.elite, null, 2);
        $('import').click();
      }
      say(`opened a share link: ${share.model.name}${share.elite ? ', with its elite in the replay' : ''}; start runs it`, 'ok');
      return share;
    },
  };
}
