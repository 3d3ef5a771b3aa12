// @ts-check
// Canvases drawn at the size they are shown. A canvas whose backing store is
// scaled by CSS scales its text too (a 12 px label shown at half size is
// 6 px), so each canvas here gets a backing store of its CSS size times the
// device pixel ratio, and is drawn in CSS pixels.

/**
 * Keeps `canvas` sized to its box and calls `draw(width, height)` (CSS px)
 * whenever the box changes (not for the first size, which is there on return).
 * @param {HTMLCanvasElement} canvas
 * @param {(width: number, height: number) => void} onResize
 * @returns {{ width: number, height: number, ctx: CanvasRenderingContext2D }}
 */
export function autoSize(canvas, onResize) {
  const ctx = canvas.getContext('2d');
  // a canvas already given another context (webgl) is the page's own bug
  if (!ctx) throw new Error(`studio: canvas #${canvas.id} has no 2D context`);
  const size = { width: 0, height: 0, ctx };
  const apply = (notify = true) => {
    // the content box: a border around the canvas is not drawn on
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, canvas.clientWidth);
    const h = Math.max(1, canvas.clientHeight);
    if (w === size.width && h === size.height && canvas.width === Math.round(w * dpr)) return;
    size.width = w;
    size.height = h;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (notify) onResize(w, h);
  };
  new ResizeObserver(() => apply()).observe(canvas);
  // sized at once, drawn by its owner once it is ready
  apply(false);
  return size;
}

/**
 * Fills a canvas with the replay's sky and says `text` in its middle: what a
 * canvas shows while it has nothing to draw.
 * @param {{ ctx: CanvasRenderingContext2D, width: number, height: number }} size
 * @param {string} text
 * @param {{ background: string, font: string }} style
 */
export function drawPlaceholder({ ctx, width: W, height: H }, text, style) {
  ctx.fillStyle = style.background;
  ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = '#44505e';
  ctx.font = `14px ${style.font}`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text.length > 90 ? `${text.slice(0, 87)}…` : text, W / 2, H / 2, W - 20);
}
