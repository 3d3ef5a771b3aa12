// Bone keyframes from a recorded motion, for game engines and animation
// tools: skelevo's own documented JSON (docs/animation.md) and Spine's JSON.
// Pure functions of a trajectory recorded every step; no engine, no files.
//
// Every bone's key is the pose of its origin: the joint at its `from` end,
// where it turns about its parent (the head's origin is its centre), and
// the world angle of its axis from `from` to `to`. Keyframes within a
// tolerance keep a frame only where linear interpolation between the keys
// kept either side of it would miss some frame by more than the tolerance,
// so interpolating the keys re-creates every recorded frame within it.
import { ConfigError } from '../support/errors.js';
import { refuseUnknown } from '../support/options.js';
import { VERSION } from '../support/version.js';
import { loopCentiseconds } from '../gait/loop.js';
import { cos, sin } from '../math/index.js';

export const ANIMATION_FORMAT_VERSION = 1;

/** The tint of a far limb's slot (RRGGBBAA): about the shade the renderer draws far limbs in, over its bones' colour. */
const FAR_TINT = 'a0a0b4ff';

/** The Spine JSON version written: read by Spine 4.2 and later (tested with spine-core 4.3's SkeletonJson). */
export const SPINE_VERSION = '4.2.00';

/**
 * @typedef {object} KeyframeOptions
 * @property {import('../gait/loop.js').GaitLoop | null} loop  export one pass of this loop, in place (the torso's mean progress taken out)
 * @property {number} position  m: largest position error of any frame re-created from the keys (0: every frame a key)
 * @property {number} rotation  rad: the same for rotations
 */

/** @type {Readonly<KeyframeOptions>} */
export const KEYFRAME_DEFAULTS = Object.freeze({ loop: null, position: 0, rotation: 0 });

/**
 * @typedef {object} BoneTrack
 * @property {string} id
 * @property {string | null} parent  the id of the bone it is jointed to
 * @property {'box' | 'circle'} kind
 * @property {number} [length]  m, a box's from-to length
 * @property {number} [width]   m, a box's width
 * @property {number} [radius]  m, the head's
 * @property {'near' | 'far'} [side]  of a pair of mirrored limbs, the near or the far one
 * @property {{ time: number[], x: number[], y: number[], rotation: number[] }} keys  s, m, m, rad (unwrapped)
 */

/**
 * @typedef {object} AnimationDocument  skelevo's keyframe JSON (docs/animation.md)
 * @property {'skelevo-animation'} format
 * @property {number} version
 * @property {string} creature
 * @property {number | null} generation
 * @property {{ position: 'm', rotation: 'rad', time: 's' }} units
 * @property {number} timeStep   s between recorded frames
 * @property {number} frames     recorded frames covered (keys are a subset of them)
 * @property {number} duration   s from the first frame to the last
 * @property {{ position: number, rotation: number }} tolerance
 * @property {{ cycles: number, period: number, seamError: number, start: number, progress: number } | null} loop
 * @property {BoneTrack[]} bones  parents before children
 * @property {string} skelevo
 */

/**
 * The frames an export covers, and each body's origin pose at each of them.
 * @param {import('../simulation/trajectory.js').Trajectory} t
 * @param {import('../gait/loop.js').GaitLoop | null} loop
 */
function sampledPoses(t, loop) {
  const first = loop ? loop.startFrame : 0;
  const count = loop ? loop.length + 1 : t.frameCount;
  const n = t.bodies.length;
  const out = t.bodies.map(() => ({ x: new Float64Array(count), y: new Float64Array(count), rotation: new Float64Array(count) }));
  for (let i = 0; i < count; i++) {
    const base = (first + i) * n * 3;
    const shift = loop ? loop.cameraStart + (loop.progress * i) / loop.length : 0;
    for (let b = 0; b < n; b++) {
      const body = t.bodies[b];
      const a = t.poses[base + b * 3 + 2];
      const h = body.kind === 'box' ? body.halfLength : 0;
      const o = out[b];
      o.x[i] = t.poses[base + b * 3] - cos(a) * h - shift;
      o.y[i] = t.poses[base + b * 3 + 1] - sin(a) * h;
      // unwrapped, so that interpolating two keys never turns the long way round
      o.rotation[i] = i === 0 ? a : o.rotation[i - 1] + wrap(a - o.rotation[i - 1]);
    }
  }
  // A loop's keys are timed over its played length (whole centiseconds, as
  // its GIF and sprite atlas play it): the recorded steps spaced evenly over
  // it, so that the animation lasts what every other output says.
  if (loop) return { first, count, poses: out, time: (/** @type {number} */ i) => (i * loopCentiseconds(loop)) / (100 * loop.length) };
  return { first, count, poses: out, time: (/** @type {number} */ i) => (t.steps[first + i] - t.steps[first]) * t.timeStep };
}

/** An angle difference in (−π, π]. @param {number} d */
function wrap(d) {
  const r = d - 2 * Math.PI * Math.round(d / (2 * Math.PI));
  return r <= -Math.PI ? r + 2 * Math.PI : r;
}

/**
 * The frames to keep as keys so that linear interpolation between them
 * re-creates every frame of every channel within its tolerance: greedy, each
 * key as far after the last as the tolerance allows. First and last always.
 * @param {{ values: ArrayLike<number>, tolerance: number }[]} channels
 * @param {number} count
 * @returns {number[]}
 */
export function reduceKeys(channels, count) {
  if (channels.every((c) => c.tolerance === 0)) return Array.from({ length: count }, (_, i) => i);
  const keys = [0];
  let a = 0;
  /** @param {number} a @param {number} b */
  const fits = (a, b) => {
    for (const { values, tolerance } of channels) {
      for (let i = a + 1; i < b; i++) {
        const u = (i - a) / (b - a);
        if (Math.abs(values[a] + (values[b] - values[a]) * u - values[i]) > tolerance) return false;
      }
    }
    return true;
  };
  while (a < count - 1) {
    let b = a + 1;
    while (b + 1 < count && fits(a, b + 1)) b += 1;
    keys.push(b);
    a = b;
  }
  return keys;
}

/** @param {KeyframeOptions} o */
function checkOptions(o) {
  refuseUnknown(o, Object.keys(KEYFRAME_DEFAULTS));
  for (const k of /** @type {const} */ (['position', 'rotation'])) {
    if (!(o[k] >= 0 && o[k] <= 10)) throw new ConfigError(`expected a tolerance in [0, 10], found ${o[k]}`, { path: k });
  }
}

/**
 * Bone keyframes of a replay in skelevo's animation JSON.
 * @param {{ trajectory: import('../simulation/trajectory.js').Trajectory, name: string, generation?: number }} replay
 * @param {Partial<KeyframeOptions>} [options]
 * @returns {AnimationDocument}
 */
export function keyframeAnimation(replay, options = {}) {
  const o = { ...KEYFRAME_DEFAULTS, ...options };
  checkOptions(o);
  const t = replay.trajectory;
  if (t.every !== 1) throw new ConfigError(`expected a trajectory recorded every step, found every ${t.every}`, { path: 'trajectory.every' });
  const { count, poses, time } = sampledPoses(t, o.loop);
  const bones = t.bodies.map((body, b) => {
    const p = poses[b];
    const keep = reduceKeys([{ values: p.x, tolerance: o.position }, { values: p.y, tolerance: o.position }, { values: p.rotation, tolerance: o.rotation }], count);
    const shape = body.kind === 'box' ? { length: 2 * body.halfLength, width: 2 * body.halfWidth } : { radius: body.radius };
    return {
      id: body.id, parent: body.parent >= 0 ? t.bodies[body.parent].id : null, kind: body.kind, ...shape,
      // of a pair of mirrored limbs, the near or the far one: a renderer draws the far one behind, darker
      ...(body.side ? { side: body.side } : {}),
      keys: { time: keep.map(time), x: keep.map((i) => p.x[i]), y: keep.map((i) => p.y[i]), rotation: keep.map((i) => p.rotation[i]) },
    };
  });
  const loop = o.loop;
  return {
    format: 'skelevo-animation', version: ANIMATION_FORMAT_VERSION, creature: replay.name, generation: replay.generation ?? null,
    units: { position: 'm', rotation: 'rad', time: 's' }, timeStep: t.timeStep, frames: count, duration: time(count - 1),
    tolerance: { position: o.position, rotation: o.rotation },
    loop: loop ? { cycles: loop.cycles, period: loop.period, seamError: loop.seamError, start: loop.startFrame * t.timeStep, progress: loop.progress } : null,
    bones: parentsFirst(bones),
    skelevo: VERSION,
  };
}

/**
 * The bones reordered so that each comes after its parent (Spine requires it).
 * @template {{ id: string, parent: string | null }} B
 * @param {B[]} bones
 * @returns {B[]}
 */
function parentsFirst(bones) {
  /** @type {B[]} */
  const out = [];
  /** @type {Set<string>} */
  const placed = new Set();
  while (out.length < bones.length) {
    const before = out.length;
    for (const b of bones) if (!placed.has(b.id) && (b.parent === null || placed.has(b.parent))) { out.push(b); placed.add(b.id); }
    if (out.length === before) throw new ConfigError('the bones\' parents form a cycle', { path: 'bones' });
  }
  return out;
}

/**
 * A bone's pose at time `s`, interpolated linearly between its keys (what a
 * game engine does with them): x, y, rotation.
 * @param {BoneTrack} bone
 * @param {number} s
 */
export function poseAt(bone, s) {
  const { time, x, y, rotation } = bone.keys;
  let k = 0;
  while (k + 1 < time.length && time[k + 1] < s) k += 1;
  if (k + 1 >= time.length || s <= time[k]) return { x: x[k], y: y[k], rotation: rotation[k] };
  const u = (s - time[k]) / (time[k + 1] - time[k]);
  return { x: x[k] + (x[k + 1] - x[k]) * u, y: y[k] + (y[k + 1] - y[k]) * u, rotation: rotation[k] + (rotation[k + 1] - rotation[k]) * u };
}

/**
 * @typedef {object} SpineOptions
 * @property {number} scale  Spine units (pixels) per metre (100)
 * @property {string} animation  the animation's name (default: the creature's)
 * @property {{ position: number, rotation: number }} [tolerance]  for the local keys: px and degrees (default: every frame)
 */

/**
 * Spine JSON of the same motion: one Spine bone per skelevo bone (and the
 * head), under a root at the world origin, each with its from-to length and
 * its shape as a bounding box; the setup pose is the first frame; one
 * animation with a rotate and a translate timeline per bone, relative to the
 * setup pose, as Spine's format has them. Spine's y axis points up, as ours.
 * @param {AnimationDocument} doc  keyframeAnimation() of every frame (tolerance 0)
 * @param {Partial<SpineOptions>} [options]
 */
export function spineAnimation(doc, options = {}) {
  refuseUnknown(options, ['scale', 'animation', 'tolerance']);
  const { scale = 100, animation = doc.creature, tolerance = { position: 0, rotation: 0 } } = options;
  if (!(scale > 0 && scale <= 1e6)) throw new ConfigError(`expected Spine units per metre in (0, 1e6], found ${scale}`, { path: 'scale' });
  if (doc.tolerance.position !== 0 || doc.tolerance.rotation !== 0) {
    throw new ConfigError('expected every frame (tolerance 0): Spine\'s keys are reduced in each bone\'s own frame, from all of them', { path: 'tolerance' });
  }
  const byId = new Map(doc.bones.map((b) => [b.id, b]));
  /** @type {Map<string, string>} */
  const names = new Map();
  const used = new Set(['root']);
  for (const b of doc.bones) {
    let name = b.id;
    for (let k = 2; used.has(name); k++) name = `${b.id}-${k}`;
    used.add(name);
    names.set(b.id, name);
  }
  const deg = 180 / Math.PI;
  const frames = doc.bones[0].keys.time.length;
  // Each bone's pose in its parent's frame, at every frame: Spine's local transform.
  const local = doc.bones.map((b) => {
    const p = b.parent === null ? null : byId.get(b.parent);
    const x = new Float64Array(frames);
    const y = new Float64Array(frames);
    const r = new Float64Array(frames);
    for (let i = 0; i < frames; i++) {
      const bx = b.keys.x[i], by = b.keys.y[i], br = b.keys.rotation[i];
      if (!p) { x[i] = bx * scale; y[i] = by * scale; r[i] = br * deg; continue; }
      const pr = p.keys.rotation[i];
      const dx = bx - p.keys.x[i], dy = by - p.keys.y[i];
      x[i] = (cos(pr) * dx + sin(pr) * dy) * scale;
      y[i] = (-sin(pr) * dx + cos(pr) * dy) * scale;
      r[i] = (br - pr) * deg;
    }
    return { x, y, r };
  });
  /** @param {number} v */
  const round = (v) => Math.round(v * 1e4) / 1e4;
  const bones = [{ name: 'root' }, ...doc.bones.map((b, k) => ({
    name: names.get(b.id), parent: b.parent === null ? 'root' : names.get(b.parent),
    ...(b.kind === 'box' ? { length: round(/** @type {number} */ (b.length) * scale) } : {}),
    x: round(local[k].x[0]), y: round(local[k].y[0]), rotation: round(local[k].r[0]),
  }))];
  // Slots are Spine's draw order: the far limbs of mirrored pairs first (behind the body), tinted darker
  // (FAR_TINT), so that attachments a user adds show which limb leads, as skelevo's own frames do.
  const slots = [...doc.bones.filter((b) => b.side === 'far'), ...doc.bones.filter((b) => b.side !== 'far')]
    .map((b) => ({ name: names.get(b.id), bone: names.get(b.id), attachment: names.get(b.id), ...(b.side === 'far' ? { color: FAR_TINT } : {}) }));
  /** @type {Record<string, object>} */
  const attachments = {};
  for (const b of doc.bones) {
    let vertices;
    // a box's track has its length and width, the head's its radius; every bone was named above
    const name = /** @type {string} */ (names.get(b.id));
    if (b.kind === 'box') {
      const l = /** @type {number} */ (b.length) * scale, w = (/** @type {number} */ (b.width) * scale) / 2;
      vertices = [0, -w, l, -w, l, w, 0, w];
    } else {
      vertices = [];
      const radius = /** @type {number} */ (b.radius);
      for (let k = 0; k < 12; k++) vertices.push(cos((k * Math.PI) / 6) * radius * scale, sin((k * Math.PI) / 6) * radius * scale);
    }
    attachments[name] = { [name]: { type: 'boundingbox', vertexCount: vertices.length / 2, vertices: vertices.map(round) } };
  }
  /** @type {Record<string, { rotate: { time: number, value: number }[], translate: { time: number, x: number, y: number }[] }>} */
  const timelines = {};
  doc.bones.forEach((b, k) => {
    const L = local[k];
    const rotateKeys = reduceKeys([{ values: L.r, tolerance: tolerance.rotation }], frames);
    const translateKeys = reduceKeys([{ values: L.x, tolerance: tolerance.position }, { values: L.y, tolerance: tolerance.position }], frames);
    const time = (/** @type {number} */ i) => round(b.keys.time[i]);
    timelines[/** @type {string} */ (names.get(b.id))] = {
      rotate: rotateKeys.map((i) => ({ time: time(i), value: round(L.r[i] - L.r[0]) })),
      translate: translateKeys.map((i) => ({ time: time(i), x: round(L.x[i] - L.x[0]), y: round(L.y[i] - L.y[0]) })),
    };
  });
  return {
    skeleton: { hash: '', spine: SPINE_VERSION, x: 0, y: 0, width: 0, height: 0, fps: Math.round(1 / doc.timeStep), images: '', audio: '' },
    bones, slots, skins: [{ name: 'default', attachments }],
    animations: { [animation]: { bones: timelines } },
  };
}
