// The studio page: a skeleton editor, a live evolution with its fitness
// chart, and the report's "play outstanding". Frames are drawn with the
// same code as skelevo's PNG/GIF renderer (lib/render/draw.js).
import { drawFrame } from '/lib/render/draw.js';
import { DEFAULT_STYLE } from '/lib/render/style.js';
import { planFrames, createCamera } from '/lib/render/view.js';
import { emptyDoc, boneAt, addBone, deleteBone, moveEnd, setWidth, setGoal, ends, poseOf } from '/studio/skeleton-doc.js';
import { validateSkeleton, SkelevoError } from '/lib/core.js';

const $ = (id) => document.getElementById(id);
const api = async (path, body) => {
  const res = await fetch(path, body === undefined ? {} : { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });
  const data = res.headers.get('content-type')?.includes('json') ? await res.json() : await res.blob();
  if (!res.ok) throw new Error(data.error ?? res.statusText);
  return data;
};

// ---------- state shared with tests (window.studio) ----------
const studio = window.studio = { doc: emptyDoc(), valid: false, generations: [], elites: [], replay: null, framesDrawn: 0, run: null };

// ---------- editor ----------
const editor = $('editor');
const ectx = editor.getContext('2d');
const view = { scale: 100, left: -1.5 }; // px per metre; world x at the canvas's left edge
const groundY = editor.height * 0.82;
const toWorld = (e) => {
  const r = editor.getBoundingClientRect();
  const px = (e.clientX - r.left) * (editor.width / r.width);
  const py = (e.clientY - r.top) * (editor.height / r.height);
  return [view.left + px / view.scale, (groundY - py) / view.scale];
};
const toScreen = ([x, y]) => [(x - view.left) * view.scale, groundY - y * view.scale];
const history = [JSON.stringify(studio.doc)];
let future = [];
let selected = -1;
let drag = null;

function commit(doc) {
  studio.doc = doc;
  history.push(JSON.stringify(doc));
  future = [];
  refresh();
}
function snap(p) {
  if (!$('snap').checked) return p;
  // to bone ends within 8 px, else to a 5 cm grid
  for (const [, , q] of ends(studio.doc)) if (Math.hypot((q[0] - p[0]) * view.scale, (q[1] - p[1]) * view.scale) < 8) return [...q];
  return p.map((v) => Math.round(v / 0.05) * 0.05);
}

function drawEditor(preview) {
  const doc = preview ?? studio.doc;
  const t = poseOf(doc);
  const cameraX = view.left + editor.width / 2 / view.scale;
  drawFrame(ectx, { trajectory: t, frame: 0, cameraX, scale: view.scale, groundY, width: editor.width, height: editor.height }, { ...DEFAULT_STYLE, labels: true });
  if (selected >= 0 && doc.bones[selected]) {
    const b = doc.bones[selected];
    ectx.strokeStyle = '#f0b429'; ectx.lineWidth = 3;
    ectx.beginPath(); ectx.moveTo(...toScreen(b.from)); ectx.lineTo(...toScreen(b.to)); ectx.stroke();
  }
  if (mode() !== 'draw') {
    ectx.fillStyle = '#1f3556';
    for (const [, , q] of ends(doc)) { const [x, y] = toScreen(q); ectx.fillRect(x - 3, y - 3, 6, 6); }
  }
  // the goal line's label
  const gx = toScreen([t.goalX, 0])[0];
  ectx.fillStyle = DEFAULT_STYLE.goal; ectx.font = '12px sans-serif';
  ectx.fillText(gx > editor.width ? `goal ${doc.goal.distance} m →` : `goal ${doc.goal.distance} m`, Math.min(gx + 4, editor.width - 90), 14);
}

let validateTimer;
function refresh() {
  drawEditor();
  $('json').value = JSON.stringify(studio.doc, null, 2);
  $('goal').value = studio.doc.goal.distance;
  if (selected >= 0 && studio.doc.bones[selected]) $('width').value = studio.doc.bones[selected].width;
  clearTimeout(validateTimer);
  validateTimer = setTimeout(validate, 120);
}
// In the page, with the library's own code: every edit gets the CLI's exact
// message without a round trip to the server.
function validate() {
  const el = $('validation');
  if (studio.doc.bones.length === 0) { el.textContent = 'draw a torso to start'; el.className = 'validation'; studio.valid = false; return; }
  const show = (ok, text) => { studio.valid = ok; el.textContent = text; el.className = `validation ${ok ? 'ok' : 'error'}`; };
  try {
    const m = validateSkeleton(studio.doc, { file: 'skeleton' });
    show(true, `valid: ${m.bones.length} bones, ${m.joints.length} joints`);
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e; // a bug, not a bad skeleton: let it surface
    show(false, String(e));
  }
}

const mode = () => document.querySelector('input[name=mode]:checked').value;
editor.addEventListener('mousedown', (e) => {
  const p = toWorld(e);
  const goalScreenX = toScreen([poseOf(studio.doc).goalX, 0])[0];
  const [sx] = toScreen(p);
  if (studio.doc.bones.length && Math.abs(sx - goalScreenX) < 6) { drag = { kind: 'goal' }; return; }
  if (mode() === 'draw') {
    const parent = boneAt(studio.doc, p);
    if (studio.doc.bones.length && parent < 0) { $('status').textContent = 'start a new bone on an existing one (it is jointed there)'; return; }
    drag = { kind: 'bone', from: snap(p), parent };
  } else if (mode() === 'move') {
    const hit = ends(studio.doc).find(([, , q]) => Math.hypot((q[0] - p[0]) * view.scale, (q[1] - p[1]) * view.scale) < 8);
    if (hit) drag = { kind: 'end', index: hit[0], end: hit[1], start: studio.doc };
  } else {
    selected = boneAt(studio.doc, p);
    refresh();
  }
});
editor.addEventListener('mousemove', (e) => {
  if (!drag) return;
  const p = snap(toWorld(e));
  if (drag.kind === 'bone') drawEditor(addBone(studio.doc, drag.from, p, drag.parent, Number($('width').value) || 0.1));
  else if (drag.kind === 'end') { studio.doc = moveEnd(drag.start, drag.index, drag.end, p); drawEditor(); }
  else if (drag.kind === 'goal') { const start = poseOf(studio.doc).startX; studio.doc = setGoal(studio.doc, Math.max(0.1, p[0] - start)); drawEditor(); }
});
editor.addEventListener('mouseup', (e) => {
  if (!drag) return;
  const d = drag;
  drag = null;
  if (d.kind === 'bone') {
    const to = snap(toWorld(e));
    if (Math.hypot(to[0] - d.from[0], to[1] - d.from[1]) < 0.05) { drawEditor(); return; }
    commit(addBone(studio.doc, d.from, to, d.parent, Number($('width').value) || 0.1));
  } else {
    commit(studio.doc);
  }
});

function undo() { if (history.length > 1) { future.push(history.pop()); studio.doc = JSON.parse(history.at(-1)); refresh(); } }
function redo() { if (future.length) { history.push(future.pop()); studio.doc = JSON.parse(history.at(-1)); refresh(); } }
$('undo').onclick = undo;
$('redo').onclick = redo;
$('delete').onclick = () => { if (selected >= 0) { const i = selected; selected = -1; commit(deleteBone(studio.doc, i)); } };
document.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'TEXTAREA' || e.target.tagName === 'INPUT') return;
  if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); undo(); }
  if ((e.ctrlKey || e.metaKey) && e.key === 'y') { e.preventDefault(); redo(); }
  if (e.key === 'Delete' || e.key === 'Backspace') $('delete').onclick();
});
$('width').onchange = () => { const w = Number($('width').value); if (selected >= 0 && w > 0) commit(setWidth(studio.doc, selected, w)); };
$('goal').onchange = () => { const g = Number($('goal').value); if (g > 0) commit(setGoal(studio.doc, g)); };
$('clear').onclick = () => { selected = -1; commit(emptyDoc(studio.doc.goal.distance)); };
$('fit').onclick = () => fit();
for (const r of document.querySelectorAll('input[name=mode]')) r.onchange = () => drawEditor();
$('json').addEventListener('input', () => {
  try {
    const doc = JSON.parse($('json').value);
    studio.doc = doc;
    history.push(JSON.stringify(doc));
    drawEditor();
    clearTimeout(validateTimer);
    validateTimer = setTimeout(validate, 300);
  } catch (err) {
    $('validation').textContent = `not valid JSON: ${err.message}`;
    $('validation').className = 'validation error';
  }
});
function fit() {
  const xs = studio.doc.bones.flatMap((b) => [b.from[0], b.to[0]]);
  if (!xs.length) return;
  const x0 = Math.min(...xs) - 0.5;
  const x1 = Math.max(...xs) + 0.5;
  view.scale = Math.min(160, editor.width / (x1 - x0));
  view.left = x0;
  drawEditor();
}
function load(doc) { selected = -1; commit(doc); fit(); }
const presets = await api('/api/presets');
for (const p of presets) $('preset').append(new Option(p.name, p.name));
$('preset').onchange = () => { const p = presets.find((x) => x.name === $('preset').value); if (p) load(structuredClone(p.skeleton)); };
$('open-file').onchange = async (e) => {
  const f = e.target.files[0];
  if (!f) return;
  try { load(JSON.parse(await f.text())); } catch (err) { $('validation').textContent = `${f.name}: not valid JSON: ${err.message}`; $('validation').className = 'validation error'; }
};
const download = (blob, name) => { const a = document.createElement('a'); a.href = URL.createObjectURL(blob); a.download = name; a.click(); setTimeout(() => URL.revokeObjectURL(a.href), 1000); };
$('save').onclick = () => download(new Blob([`${JSON.stringify(studio.doc, null, 2)}\n`], { type: 'application/json' }), `${studio.doc.name}.json`);

// ---------- evolve ----------
const chart = new window.Chart($('chart').getContext('2d'), {
  type: 'line',
  data: { labels: [], datasets: [
    { label: 'elite', data: [], borderColor: '#1f3556', pointRadius: 0, borderWidth: 3 },
    { label: 'best', data: [], borderColor: '#4a90d9', pointRadius: 0, borderWidth: 2 },
    { label: 'mean', data: [], borderColor: '#f0b429', pointRadius: 0, borderWidth: 2 },
    { label: 'worst', data: [], borderColor: '#c9c9c9', pointRadius: 0, borderWidth: 2 },
    { label: 'goal', data: [], borderColor: '#2e9e44', borderDash: [6, 4], pointRadius: 0, borderWidth: 2 },
  ] },
  options: { animation: false, responsive: false, plugins: { legend: { position: 'bottom' } }, scales: { x: { title: { display: true, text: 'generation' } } } },
});
let source = null;
$('start').onclick = async () => {
  const num = (id) => Number($(id).value);
  try {
    const r = await api('/api/runs', { skeleton: studio.doc, options: {
      populationSize: num('population'), mutationRate: num('mutation'), elites: num('elites'), seed: num('seed'), generations: num('generations'), workers: num('workers'),
    } });
    studio.run = r;
    studio.generations = [];
    studio.elites = [];
    for (const d of chart.data.datasets) d.data = [];
    // the goal level is the run's fitnessWeights.goal, as the server reports it
    chart.data.datasets[4].label = `goal (${r.goal.toLocaleString('en-US')})`;
    chart.data.labels = [];
    chart.update();
    $('elites-list').innerHTML = '';
    $('run-status').textContent = `running in ${r.dir}`;
    $('pause').disabled = $('stop').disabled = false;
    $('pause').textContent = 'pause';
    source?.close();
    source = new EventSource(`/api/runs/${r.id}/events`);
    source.addEventListener('generation', (e) => onGeneration(JSON.parse(e.data)));
    source.addEventListener('elite', (e) => onElite(JSON.parse(e.data)));
    source.addEventListener('state', (e) => { $('pause').textContent = JSON.parse(e.data).state === 'paused' ? 'resume' : 'pause'; });
    source.addEventListener('done', (e) => { const d = JSON.parse(e.data); $('run-status').textContent = `${d.state} after ${d.generations} generations${goalNote()}: files in ${d.dir}`; $('pause').disabled = $('stop').disabled = true; source.close(); });
    source.addEventListener('failed', (e) => { $('run-status').textContent = JSON.parse(e.data).error; source.close(); });
  } catch (err) {
    $('run-status').textContent = err.message;
  }
};
$('pause').onclick = () => api(`/api/runs/${studio.run.id}/${$('pause').textContent === 'pause' ? 'pause' : 'resume'}`, {});
$('stop').onclick = () => api(`/api/runs/${studio.run.id}/stop`, {});
const goalNote = () => { const g = studio.generations.find((x) => x.goalReached); return g ? `, goal first reached in generation ${g.generation}` : ''; };
function onGeneration(g) {
  studio.generations.push(g);
  chart.data.labels.push(g.generation);
  const [elite, best, mean, worst, goal] = chart.data.datasets;
  elite.data.push(g.elite); best.data.push(g.best); mean.data.push(g.mean); worst.data.push(g.worst); goal.data.push(studio.run.goal);
  chart.update();
  $('run-status').textContent = `generation ${g.generation + 1}: elite ${g.elite.toFixed(1)}${goalNote()}`;
}
async function onElite(e) {
  studio.elites.push(e);
  $('elites-list').append(new Option(`generation ${e.generation}: ${e.fitness.total.toFixed(1)}${e.goalReached ? ' (goal)' : ''}`, e.generation));
  if ($('follow').checked) { $('elites-list').value = e.generation; await showRunElite(e.generation); }
}
async function showRunElite(generation) {
  try {
    const r = await api(`/api/runs/${studio.run.id}/elites/${generation}`);
    setReplay({ trajectory: r.trajectory, fitness: r.fitness, elite: r.elite, name: r.elite.skeleton.name, generation });
  } catch (err) {
    $('run-status').textContent = `replay of generation ${generation} failed: ${err.message}`; // e.g. the studio is busy
  }
}
$('elites-list').onchange = () => { $('follow').checked = false; showRunElite(Number($('elites-list').value)); };

// ---------- play outstanding ----------
const rc = $('replay');
const rctx = rc.getContext('2d');
const FPS = 30;
const style = { ...DEFAULT_STYLE };
let playing = true;
let clock = 0;
let last = performance.now();
function setReplay(r) {
  const plan = planFrames(r.trajectory, { width: rc.width, height: rc.height, fps: FPS, holdEnd: 0.5, style });
  studio.replay = { ...r, plan };
  clock = 0;
  $('scrub').max = plan.frameCount - 1;
  $('terms').innerHTML = ['distance', 'backtrack', 'headContact', 'time', 'total']
    .map((k) => `<tr><td>${k}</td><td>${r.fitness[k].toFixed(2)}</td></tr>`).join('');
}
function frameAt(i) {
  const { trajectory: t, plan } = studio.replay;
  // a fresh camera run up to frame i: scrubbing shows what playing would
  const cam = createCamera(t.bodies.length, FPS, style.cameraLag);
  let x = 0;
  for (let k = Math.max(0, i - 4 * FPS); k <= i; k++) x = cam.next(t.poses, plan.recordedFrame(k) * t.bodies.length * 3);
  return x;
}
function drawReplay(i) {
  const r = studio.replay;
  const t = r.trajectory;
  const frame = r.plan.recordedFrame(i);
  const head = t.bodies.length - 1;
  const headX = t.poses[(frame * t.bodies.length + head) * 3];
  drawFrame(rctx, { trajectory: t, frame, cameraX: frameAt(i), scale: r.plan.scale, groundY: r.plan.groundY, width: rc.width, height: rc.height,
    overlay: [`${r.name}, generation ${r.generation}`, `fitness ${r.fitness.total.toFixed(1)}`, `t = ${(t.steps[frame] * t.timeStep).toFixed(2)} s`, `to goal ${Math.max(0, t.goalX - headX).toFixed(2)} m`] }, style);
  studio.framesDrawn += 1;
  $('scrub').value = i;
}
function tick(now) {
  const dt = (now - last) / 1000;
  last = now;
  if (studio.replay) {
    if (playing) clock = (clock + dt * Number($('speed').value)) % (studio.replay.plan.frameCount / FPS);
    drawReplay(Math.min(studio.replay.plan.frameCount - 1, Math.floor(clock * FPS)));
  }
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);
$('play').onclick = () => { playing = !playing; $('play').textContent = playing ? 'pause' : 'play'; };
$('scrub').oninput = () => { playing = false; $('play').textContent = 'play'; clock = Number($('scrub').value) / FPS; };
$('export').onclick = () => { if (studio.replay?.elite) $('elite-json').value = JSON.stringify(studio.replay.elite, null, 2); };
$('import').onclick = async () => {
  try {
    const elite = JSON.parse($('elite-json').value);
    const r = await api('/api/replay', { elite });
    setReplay({ trajectory: r.trajectory, fitness: r.fitness, elite, name: r.name, generation: r.generation });
    $('run-status').textContent = r.matches ? 'imported: replays to its recorded fitness exactly' : `imported, but it replays differently: ${r.differences.map((d) => d.term).join(', ')}`;
  } catch (err) {
    $('run-status').textContent = `import failed: ${err.message}`;
  }
};
$('download-elite').onclick = () => { if (studio.replay?.elite) download(new Blob([`${JSON.stringify(studio.replay.elite, null, 2)}\n`], { type: 'application/json' }), 'elite.json'); };
$('download-gif').onclick = async () => {
  if (!studio.replay?.elite) return;
  try { download(await api('/api/gif', { elite: studio.replay.elite }), 'replay.gif'); } catch (err) { $('run-status').textContent = `GIF failed: ${err.message}`; }
};

refresh();
studio.ready = true;
