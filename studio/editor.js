// @ts-check
// The skeleton editor: a canvas to draw, move and select bones, a view that
// zooms and pans, undo and redo, the JSON the CLI reads, and the library's
// own validation. Each message has one place: the validation is worked out
// again from the document after every change, undo included, and the line
// under the canvas is about the last gesture only, so that none outlives
// the edit it was about.
import { within } from './dom.js';
import { debug } from './debug.js';
import { validateSkeleton, SkelevoError } from '../lib/core.js';
import {
  emptyDoc, isEditable, isDrawable, hasEnds, boneAt, addBone, deleteBone, moveEnd, setWidth, setGoal, ends, poseOf, goalOf, boneLength, groundPoints, moveGroundPoint,
  documentOf, boneOfPath,
} from './skeleton-doc.js';
import { autoSize } from './canvas-size.js';
import { createView } from './editor-view.js';
import { drawEditor } from './editor-draw.js';
import { mirrorBone, renameBone, cycleBone, addChild, nudgeEnd } from './bone-edits.js';
import { load, save } from './storage.js';
import { download, jsonBlob } from './downloads.js';
import { parseJsonText, readJsonFile } from './json-text.js';
import { LIBRARY_LIMITS } from '../lib/support/limits.js';

/** A drag shorter than this (CSS px) draws no bone: a slip of the hand, not a 5 cm bone. */
export const MIN_DRAG_PX = 12;
/** A click this far from a bone end or the goal line still takes it. */
const GRAB_PX = 8;
const GRID = 0.05;
/** What an arrow key moves a bone's end by, m; with Shift, BIG_STEP. */
const STEP = GRID;
const BIG_STEP = 0.25;
const fmt2 = (/** @type {number} */ v) => v.toFixed(2);

/**
 * The pointer's gesture under way, from where it started (client px) and where it last was.
 * @typedef {{ client: number[], last: number[] } & ({ kind: 'pan', why?: string, tell?: string } | { kind: 'bone', from: number[], parent: number }
 *   | { kind: 'end', index: number, end: 'from' | 'to', preview?: unknown } | { kind: 'ground', index: number, preview?: unknown } | { kind: 'goal', preview?: unknown })} Drag
 */

/** @typedef {{ name: string, skeleton: object }} Preset  a preset as GET /api/presets lists it */

/**
 * @param {{ root: HTMLElement, presets: Preset[], onChange?: (doc: unknown, valid: boolean) => void,
 *   ground?: () => ({ kind: string, seed: number } | null) }} o  root: the element holding the editor's markup (the page's
 *   #editor-panel); ground: the terrain the next run will put the creature on (null: its own)
 */
export function createEditor({ root, presets, onChange = () => {}, ground = () => null }) {
  const { part: $, partOf } = within(root);
  const input = (/** @type {string} */ id) => partOf(id, HTMLInputElement);
  const button = (/** @type {string} */ id) => partOf(id, HTMLButtonElement);
  const canvas = partOf('editor', HTMLCanvasElement);
  const stored = load('local', 'doc');
  // any JSON value as typed or opened: the mouse edits it only once isEditable says it can
  /** @type {any} */
  let doc = stored !== undefined && stored !== null && typeof stored === 'object' ? stored : emptyDoc();
  const history = [JSON.stringify(doc)];
  /** @type {string[]} */
  let future = [];
  /** @type {string | null} */
  let lastSource = null;
  let selected = -1;
  /** @type {Drag | null} */
  let drag = null;
  /** @type {string | null} why the text in the box is not the document: the validation line says it */
  let jsonError = null;
  let bad = -1;
  let valid = false;
  /** the pan has been explained once: a user who pans on purpose is not told again */
  let panTold = false;
  // The width field shows the selected bone's width, but new bones take the
  // width last set for them: selecting a fat bone must not make the next ones fat.
  let newWidth = Number(input('width').value) > 0 ? Number(input('width').value) : 0.1;
  const size = autoSize(canvas, () => { if (view.auto) fit(); else draw(); });
  const view = createView(canvas, size, () => draw());

  // ---------- messages: each in its place ----------
  const message = (text = '', kind = '') => { $('editor-message').textContent = text; $('editor-message').className = `message ${kind}`; };

  function validate() {
    const show = (/** @type {boolean} */ ok, /** @type {string} */ text, /** @type {string} */ kind) => { valid = ok; $('validation').textContent = text; $('validation').className = `validation ${kind}`; };
    bad = -1;
    let where = '';
    if (jsonError) {
      show(false, jsonError, 'error');
    } else if (isEditable(doc) && doc.bones.length === 0) {
      show(false, 'draw a torso to start', '');
    } else {
      try {
        const m = validateSkeleton(doc, { file: 'skeleton' });
        show(true, `valid: ${m.bones.length} bone${m.bones.length === 1 ? '' : 's'}, ${m.joints.length} joint${m.joints.length === 1 ? '' : 's'}`, 'ok');
      } catch (e) {
        if (!(e instanceof SkelevoError)) throw e; // a bug, not a bad skeleton: let it surface
        // a torso alone is the next step of a drawing, not a mistake: say what to do, in the editor's words
        if (e.path === 'bones' && isEditable(doc) && doc.bones.length === 1) {
          show(false, `now draw a limb from the torso: start a drag on "${doc.bones[0].id}"`, 'hint');
          $('validation-bone').textContent = '';
          return;
        }
        show(false, String(e), 'error');
        bad = boneOfPath(e.path);
        const b = isEditable(doc) ? doc.bones[bad] : undefined;
        if (b) {
          const id = typeof b.id === 'string' ? `bone "${b.id}"` : 'a bone without an id';
          where = `bones[${bad}] is ${id}${hasEnds(b) ? ', marked in red on the canvas' : ''}`;
        }
      }
    }
    $('validation-bone').textContent = where;
  }

  // ---------- view and drawing ----------
  const { toWorld, toScreen, fit: fitView, zoomAt, pan } = view;
  const fit = () => { fitView(poseOf(doc)); draw(); };
  const clientOf = (/** @type {PointerEvent} */ e) => [e.clientX, e.clientY];
  /** @param {unknown} [preview]  a document the gesture would make, drawn in place of the document */
  function draw(preview) {
    drawEditor(size, view, preview ?? doc, { selected, bad: preview ? -1 : bad, handles: mode() === 'move', ground: ground() });
  }

  // ---------- changes ----------
  function refresh({ keepText = false } = {}) {
    if (!isEditable(doc) || selected >= doc.bones.length) selected = -1;
    // the text first: a parse error of text that is replaced no longer holds
    if (!keepText) { partOf('json', HTMLTextAreaElement).value = JSON.stringify(doc, null, 2); jsonError = null; }
    validate();
    draw();
    const g = goalOf(doc);
    if (Number.isFinite(g)) input('goal').value = String(g);
    input('width').value = String(selected >= 0 && Number.isFinite(doc.bones[selected].width) ? doc.bones[selected].width : newWidth);
    button('undo').disabled = history.length <= 1 && !jsonError;
    button('redo').disabled = future.length === 0;
    button('delete').disabled = selected <= 0;
    button('mirror').disabled = selected <= 0;
    const name = input('bone-name');
    name.disabled = selected < 0;
    name.value = selected >= 0 ? String(doc.bones[selected].id ?? '') : '';
    name.removeAttribute('aria-invalid');
    describePreset();
    save('local', 'doc', doc);
    debug.doc = doc;
    debug.valid = valid;
    onChange(doc, valid);
  }

  /**
   * A new version of the document. Consecutive edits of the JSON text are
   * one step of undo, not one per keystroke.
   * @param {unknown} next
   * @param {{ source?: string, keepText?: boolean }} [o]
   */
  function commit(next, { source = 'canvas', keepText = false } = {}) {
    if (source === 'json' && lastSource === 'json' && history.length > 1) history[history.length - 1] = JSON.stringify(next);
    else history.push(JSON.stringify(next));
    lastSource = source;
    future = [];
    doc = next;
    refresh({ keepText });
  }
  function undo() {
    if (jsonError) {
      // what is to undo is the typing that broke the JSON: back to the last text that parsed
      refresh();
      message('the JSON is back to its last version that parsed');
      return;
    }
    if (history.length <= 1) return;
    shift(history, future);
  }
  function redo() {
    if (!future.length) return;
    shift(future, history);
  }
  /**
   * Undo and redo alike: a version goes from one stack to the other, and the
   * document becomes the one on top of the history.
   * @param {string[]} from  never empty (history keeps one version besides the popped one)
   * @param {string[]} to
   */
  function shift(from, to) {
    to.push(/** @type {string} */ (from.pop()));
    doc = JSON.parse(/** @type {string} */ (history.at(-1)));
    lastSource = null;
    message();
    refresh();
  }
  /**
   * Replaces the drawing (a preset, a file): undo brings the old one back, and the message says so.
   * @param {unknown} next
   * @param {string} what
   */
  function replace(next, what) {
    const hadDrawing = isEditable(doc) && doc.bones.length > 0 && JSON.stringify(doc) !== JSON.stringify(next);
    selected = -1;
    commit(next);
    fit();
    message(hadDrawing ? `${what}. Undo (Ctrl+Z) brings your drawing back.` : `${what}.`);
  }

  // ---------- the preset menu says what is loaded ----------
  function describePreset() {
    const sel = partOf('preset', HTMLSelectElement);
    const text = JSON.stringify(doc);
    const match = presets.find((p) => JSON.stringify(p.skeleton) === text);
    const name = doc && typeof doc === 'object' && typeof doc.name === 'string' ? doc.name : null;
    const own = sel.options[0];
    if (match) { own.textContent = 'choose a preset'; sel.value = match.name; return; }
    sel.value = '';
    if (isEditable(doc) && doc.bones.length === 0) own.textContent = 'choose a preset';
    else if (presets.some((p) => p.name === name)) own.textContent = `${name} (edited)`;
    else own.textContent = name ? `${name} (your own)` : 'your own';
  }

  // ---------- the mouse ----------
  const mode = () => /** @type {HTMLInputElement} */ (root.querySelector('input[name=mode]:checked')).value;
  /**
   * @param {number[]} p
   * @returns {number[]}
   */
  function snap(p) {
    if (!(input('snap').checked)) return p;
    for (const [, , q] of ends(doc)) if (Math.hypot((q[0] - p[0]) * view.scale, (q[1] - p[1]) * view.scale) < GRAB_PX) return [...q];
    return p.map((v) => Math.round(v / GRID) * GRID);
  }
  const widthValue = () => newWidth;
  // asked during a drag only
  const travelled = (/** @type {PointerEvent} */ e) => Math.hypot(e.clientX - /** @type {Drag} */ (drag).client[0], e.clientY - /** @type {Drag} */ (drag).client[1]);

  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 && e.button !== 1) return;
    canvas.setPointerCapture(e.pointerId);
    canvas.focus({ preventScroll: true });
    const p = toWorld(e);
    const base = { client: clientOf(e), last: clientOf(e) };
    if (e.button === 1 || e.shiftKey) { drag = { kind: 'pan', ...base }; return; }
    const t = poseOf(doc);
    const editable = isEditable(doc);
    if (editable && Number.isFinite(t.goalX) && Math.abs(toScreen([t.goalX, 0])[0] - toScreen(p)[0]) < GRAB_PX / 2 + 2) {
      drag = { kind: 'goal', ...base };
      return;
    }
    if (!editable) {
      message('the JSON is not a skeleton the mouse can edit: fix it, or undo', 'hint');
      drag = { kind: 'pan', ...base };
      return;
    }
    if (mode() === 'draw') {
      // on a bone, or just off its far end: a drag from a bone's end adds a bone there, though the
      // pointer's pixel may fall a hair outside the box
      const inside = boneAt(doc, p);
      const end = inside >= 0 ? undefined : ends(doc).findLast(([i, e, q]) => e === 'to' && isDrawable(doc.bones[i])
        && Math.hypot((q[0] - p[0]) * view.scale, (q[1] - p[1]) * view.scale) < GRAB_PX);
      const parent = end ? end[0] : inside;
      if (doc.bones.length === 0 || parent >= 0) drag = { kind: 'bone', from: end ? [...end[2]] : snap(p), parent, ...base };
      else drag = { kind: 'pan', ...base, why: 'to add a bone, start the drag on an existing one (it is jointed there); a drag on empty space pans the view',
        tell: 'a drag on empty space pans the view; to add a bone, start the drag on an existing one (or select it and press A)' };
    } else if (mode() === 'move') {
      const near = (/** @type {number[]} */ q) => Math.hypot((q[0] - p[0]) * view.scale, (q[1] - p[1]) * view.scale) < GRAB_PX;
      const hit = ends(doc).find(([, , q]) => near(q));
      // a bone end first, then a point of the skeleton's own ground (a polyline)
      const ground = hit ? -1 : groundPoints(doc).findIndex(near);
      drag = hit ? { kind: 'end', index: hit[0], end: hit[1], ...base }
        : ground >= 0 ? { kind: 'ground', index: ground, ...base }
          : { kind: 'pan', ...base, tell: 'a drag on empty space pans the view; to move a point, start the drag on its square' };
    } else {
      selected = boneAt(doc, p);
      message();
      refresh();
      drag = selected < 0 ? { kind: 'pan', ...base, tell: 'a drag on empty space pans the view; a click on a bone selects it' } : null;
    }
  });

  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const p = snap(toWorld(e));
    if (drag.kind === 'pan') {
      pan(e.clientX - drag.last[0], e.clientY - drag.last[1]);
      drag.last = clientOf(e);
      canvas.classList.add('panning');
      if (drag.tell && !panTold && travelled(e) >= 3) { panTold = true; message(drag.tell, 'hint'); }
    } else if (drag.kind === 'bone') {
      draw(travelled(e) >= MIN_DRAG_PX ? addBone(doc, drag.from, p, drag.parent, widthValue()) : undefined);
    } else if (drag.kind === 'end') {
      drag.preview = moveEnd(doc, drag.index, drag.end, p);
      draw(drag.preview);
    } else if (drag.kind === 'ground') {
      drag.preview = moveGroundPoint(doc, drag.index, p);
      draw(drag.preview);
    } else if (drag.kind === 'goal') {
      drag.preview = setGoal(doc, Math.max(0.1, toWorld(e)[0] - poseOf(doc).startX));
      draw(drag.preview);
    }
  });

  const endDrag = (/** @type {PointerEvent} */ e) => {
    if (!drag) return;
    const d = drag;
    drag = null;
    canvas.classList.remove('panning');
    const px = Math.hypot(e.clientX - d.client[0], e.clientY - d.client[1]);
    if (d.kind === 'bone') {
      const to = snap(toWorld(e));
      const len = Math.hypot(to[0] - d.from[0], to[1] - d.from[1]);
      if (px < MIN_DRAG_PX || len === 0) {
        draw();
        message(px < 3 && d.parent >= 0
          ? `to add a bone jointed to "${doc.bones[d.parent].id}", drag from it`
          : `too short for a bone: drag at least ${MIN_DRAG_PX} px (that was ${Math.round(px)} px)`, 'hint');
        return;
      }
      const next = addBone(doc, d.from, to, d.parent, widthValue());
      selected = next.bones.length - 1;
      const b = next.bones[selected];
      commit(next);
      message(d.parent < 0
        ? `added the torso "${b.id}", ${boneLength(b).toFixed(2)} m: its head is at the end you released`
        : `added "${b.id}", ${boneLength(b).toFixed(2)} m, jointed to "${doc.bones[d.parent].id}" (selected: its width can be changed)`);
    } else if (d.kind === 'end' || d.kind === 'goal' || d.kind === 'ground') {
      if (d.preview && JSON.stringify(d.preview) !== JSON.stringify(doc)) {
        commit(d.preview);
        const q = d.kind === 'ground' ? groundPoints(doc)[d.index] : null;
        message(d.kind === 'goal' ? `goal at ${goalOf(doc)} m` : q ? `ground point ${d.index} at [${q[0]}, ${q[1]}]` : '');
      } else draw();
    } else if (d.kind === 'pan' && px < 3 && d.why) {
      message(d.why, 'hint');
    }
  };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', () => { drag = null; draw(); });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const [ox, oy] = view.origin();
    zoomAt(Math.exp(-e.deltaY * 0.0015), [e.clientX - ox, e.clientY - oy]);
  }, { passive: false });
  canvas.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const px = 40;
    const m = e.shiftKey ? BIG_STEP : STEP;
    // with a bone selected the arrows shape it; with none they move the view
    const arrows = selected >= 0 && isEditable(doc)
      ? { ArrowLeft: () => nudge(-m, 0), ArrowRight: () => nudge(m, 0), ArrowUp: () => nudge(0, m), ArrowDown: () => nudge(0, -m) }
      : { ArrowLeft: () => pan(px, 0), ArrowRight: () => pan(-px, 0), ArrowUp: () => pan(0, px), ArrowDown: () => pan(0, -px) };
    const keys = { ...arrows,
      '+': () => zoomAt(1.25, [size.width / 2, size.height / 2]), '=': () => zoomAt(1.25, [size.width / 2, size.height / 2]),
      '-': () => zoomAt(0.8, [size.width / 2, size.height / 2]),
      '[': () => select(-1), ']': () => select(1), a: addFromKeys, m: mirrorSelected,
      Escape: () => { if (selected >= 0) { selected = -1; refresh(); message('no bone selected: the arrows pan the view'); } } };
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    const act = /** @type {Record<string, (() => void) | undefined>} */ (keys)[key];
    if (act) { e.preventDefault(); act(); }
  });
  /** The keyboard's edits are refused, with the reason, on JSON that is not a skeleton. */
  const editable = () => {
    if (isEditable(doc)) return true;
    message('the JSON is not a skeleton the keyboard can edit: fix it, or undo', 'hint');
    return false;
  };
  /** @param {1 | -1} step */
  function select(step) {
    if (!editable()) return;
    const next = cycleBone(doc, selected, step);
    if (next < 0) { message('no bones yet: A adds the torso', 'hint'); return; }
    selected = next;
    refresh();
    const b = doc.bones[selected];
    const joint = selected === 0 ? ', the torso' : typeof b.parent === 'string' ? `, jointed to ${b.parent}` : ', with no parent';
    message(`selected ${b.id} (bone ${selected + 1} of ${doc.bones.length}${joint})`);
  }
  function addFromKeys() {
    if (!editable()) return;
    const parent = selected >= 0 ? selected : doc.bones.length ? -1 : 0;
    const r = addChild(doc, parent, newWidth);
    if ('problem' in r) { message(r.problem, 'hint'); return; }
    selected = r.index;
    commit(r.doc);
    const b = doc.bones[selected];
    message(selected === 0 ? `added the torso ${b.id}, its head on top: A adds a bone at its hips` : `added bone ${b.id} to ${b.parent}`);
  }
  /**
   * @param {number} dx
   * @param {number} dy
   */
  function nudge(dx, dy) {
    const b = doc.bones[selected];
    if (!hasEnds(b)) { message(`bone "${b.id}" has no ends to move: fix it in the JSON`, 'hint'); return; }
    commit(nudgeEnd(doc, selected, dx, dy));
    const to = doc.bones[selected].to;
    message(`moved end of ${b.id} to (${fmt2(to[0])}, ${fmt2(to[1])}) m`);
  }
  function mirrorSelected() {
    if (!editable()) return;
    const r = mirrorBone(doc, selected);
    if ('problem' in r) { message(r.problem, 'hint'); return; }
    const from = doc.bones[selected].id;
    selected = r.doc.bones.length - r.ids.length;
    commit(r.doc);
    message(`mirrored ${from}${r.ids.length > 1 ? ` and the ${r.ids.length - 1} bones below it` : ''}: added ${r.ids.join(', ')}`);
  }

  // ---------- the keyboard and the toolbar ----------
  // undo, redo and delete answer anywhere on the page, not only under the root: the last edit is the drawing's wherever the focus went
  document.addEventListener('keydown', (e) => {
    if (['TEXTAREA', 'INPUT', 'SELECT'].includes(/** @type {HTMLElement} */ (e.target).tagName)) return;
    const k = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && k === 'z') { e.preventDefault(); if (e.shiftKey) redo(); else undo(); }
    else if ((e.ctrlKey || e.metaKey) && k === 'y') { e.preventDefault(); redo(); }
    else if ((e.key === 'Delete' || e.key === 'Backspace') && selected >= 0) { e.preventDefault(); removeSelected(); }
  });
  function removeSelected() {
    if (selected < 0) return;
    if (selected === 0) { message('the torso carries every other bone: clear starts a new drawing', 'hint'); return; }
    const id = doc.bones[selected].id;
    const next = deleteBone(doc, selected);
    const gone = doc.bones.length - next.bones.length;
    selected = -1;
    commit(next);
    message(`deleted "${id}"${gone > 1 ? ` and the ${gone - 1} bones below it` : ''}. Undo brings it back.`);
  }
  $('undo').onclick = undo;
  $('redo').onclick = redo;
  $('delete').onclick = removeSelected;
  $('mirror').onclick = mirrorSelected;
  $('bone-name').onchange = () => {
    const field = input('bone-name');
    if (selected < 0 || !isEditable(doc)) return;
    const old = doc.bones[selected].id;
    if (field.value === old) return;
    const r = renameBone(doc, selected, field.value);
    if ('problem' in r) { field.setAttribute('aria-invalid', 'true'); message(r.problem, 'error'); return; }
    commit(r.doc);
    message(`renamed ${old} to ${field.value}`);
  };
  input('width').onchange = () => {
    const w = Number(input('width').value);
    input('width').setAttribute('aria-invalid', String(!(w > 0)));
    if (!(w > 0)) { message(`width: expected a number > 0 (m), found ${input('width').value || 'nothing'}`, 'error'); return; }
    // in the draw tool the field is the pen's width too: the bone just drawn and the next ones
    const pen = selected < 0 || mode() === 'draw';
    if (pen) newWidth = w;
    if (selected >= 0) { commit(setWidth(doc, selected, w)); message(`"${doc.bones[selected].id}" is ${w} m wide${pen ? ', as new bones will be' : ''}`); } else message(`new bones will be ${w} m wide`);
  };
  input('goal').onchange = () => {
    const g = Number(input('goal').value);
    input('goal').setAttribute('aria-invalid', String(!(g > 0)));
    if (!(g > 0)) { message(`goal: expected a distance > 0 (m), found ${input('goal').value || 'nothing'}`, 'error'); return; }
    if (isEditable(doc)) { commit(setGoal(doc, g)); message(`goal at ${g} m`); }
  };
  $('clear').onclick = () => replace(emptyDoc(Number.isFinite(goalOf(doc)) ? goalOf(doc) : 8), 'cleared');
  $('fit').onclick = () => fit();
  for (const r of root.querySelectorAll('input[name=mode]')) /** @type {HTMLInputElement} */ (r).onchange = () => {
    message();
    // back to drawing: the field goes back to the width new bones get, not the last selected bone's
    if (mode() === 'draw' && selected >= 0) { selected = -1; refresh(); } else draw();
  };
  $('json').addEventListener('input', () => {
    message(); // what the last gesture said (a preset loaded, say) is not about this text
    // the editor checks a skeleton with the library's limits, and so bounds the text it reads
    const read = parseJsonText(partOf('json', HTMLTextAreaElement).value, LIBRARY_LIMITS);
    if ('problem' in read) {
      jsonError = read.syntax !== undefined ? `the JSON does not parse: ${read.syntax}` : `the JSON ${read.problem}`;
      validate();
      button('undo').disabled = false;
      return;
    }
    jsonError = null;
    const { doc: next, elite } = documentOf(read.value);
    selected = -1;
    commit(next, { source: 'json', keepText: !elite });
    if (elite) message(`that was an elite (generation ${elite.generation}): its skeleton is loaded`);
  });
  for (const p of presets) $('preset').append(new Option(p.name, p.name));
  $('preset').onchange = () => {
    const p = presets.find((x) => x.name === partOf('preset', HTMLSelectElement).value);
    if (p) replace(structuredClone(p.skeleton), `loaded the ${p.name} preset`);
  };
  $('open-file').onchange = async (e) => {
    const input = /** @type {HTMLInputElement} */ (e.target);
    const f = input.files?.[0];
    if (!f) return;
    input.value = ''; // the same file can be opened again
    const read = await readJsonFile(f, LIBRARY_LIMITS);
    if ('problem' in read) { message(`${f.name}: ${read.problem}`, 'error'); return; }
    const { doc: next, elite } = documentOf(read.value);
    replace(next, elite ? `opened the skeleton of the elite in ${f.name} (generation ${elite.generation})` : `opened ${f.name}`);
  };
  $('save').onclick = () => download(jsonBlob(doc), `${typeof doc?.name === 'string' ? doc.name : 'skeleton'}.json`);

  debug.editorView = () => ({ scale: view.scale, left: view.left, groundY: view.groundY });
  refresh();
  fit();
  if (stored !== undefined && isEditable(doc) && doc.bones.length) message('your drawing from last time (clear starts a new one)');
  return {
    get doc() { return doc; },
    get valid() { return valid; },
    /** What the validation line says: why the skeleton is not valid yet, when it is not. */
    get validation() { return $('validation').textContent ?? ''; },
    /** Draws again: the ground the form asks for changed. */
    redraw: () => draw(),
    /** Loads a skeleton from elsewhere (a run's creature). */
    load: (/** @type {unknown} */ next, /** @type {string} */ what) => replace(structuredClone(next), what),
  };
}
