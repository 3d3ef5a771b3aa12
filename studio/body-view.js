// @ts-check
// An evolved body beside the body as drawn, each standing in its drawn pose
// at one scale, so that what grew and what shrank shows at a glance (the
// body table beside it gives the numbers). Drawn by the renderer's own code.
import { drawFrame } from '../lib/render/draw.js';
import { poseOf } from './skeleton-doc.js';
import { STYLE } from './editor-draw.js';

const GAP = 12;

/**
 * The box around a skeleton document's bones and head, m.
 * @param {{ bones: import('./skeleton-doc.js').Bone[], head?: { radius?: number } }} doc  valid: the run's drawn or evolved body
 */
function extent(doc) {
  const xs = [], ys = [];
  for (const b of doc.bones) for (const p of [b.from, b.to]) { xs.push(p[0]); ys.push(p[1]); }
  const t = doc.bones[0].to, r = doc.head?.radius ?? 0;
  xs.push(t[0] - r, t[0] + r); ys.push(t[1] + r);
  return { left: Math.min(...xs), right: Math.max(...xs), bottom: Math.min(0, ...ys), top: Math.max(...ys) };
}

/**
 * Draws `documents.drawn` and `documents.evolved` side by side on `canvas`,
 * or hides it when the elite's body is the drawn one.
 * @param {HTMLCanvasElement} canvas
 * @param {{ drawn: any, evolved: any } | null | undefined} documents
 */
export function drawBodies(canvas, documents) {
  canvas.hidden = !documents;
  if (!documents) return;
  const dpr = window.devicePixelRatio || 1;
  const W = canvas.clientWidth || 480, H = canvas.clientHeight || 200;
  canvas.width = Math.round(W * dpr);
  canvas.height = Math.round(H * dpr);
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, W, H);
  const panel = (W - GAP) / 2;
  const boxes = [documents.drawn, documents.evolved].map(extent);
  const span = Math.max(...boxes.map((b) => b.right - b.left));
  const rise = Math.max(...boxes.map((b) => b.top - b.bottom));
  // one scale for both: sizes compare across the panels
  const scale = Math.min(panel / (span * 1.25), (H - 40) / (rise * 1.15));
  [['drawn', documents.drawn], ['evolved', documents.evolved]].forEach(([name, doc], i) => {
    const box = boxes[i];
    ctx.save();
    ctx.translate(i * (panel + GAP), 0);
    ctx.beginPath();
    ctx.rect(0, 0, panel, H);
    ctx.clip();
    const t = { ...poseOf(doc), terrain: null };
    drawFrame(ctx, { trajectory: t, frame: 0, cameraX: (box.left + box.right) / 2, scale, groundY: H - 24, width: panel, height: H }, { ...STYLE, labels: false });
    ctx.fillStyle = '#1b1b1b';
    ctx.font = `${STYLE.textSize}px ${STYLE.font}`;
    ctx.textBaseline = 'top';
    ctx.fillText(name === 'drawn' ? 'as drawn' : 'evolved', 6, 6);
    ctx.restore();
  });
}
