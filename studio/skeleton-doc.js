// Editing operations on a skeleton document (the JSON the CLI reads). Pure
// functions: each returns a new document, so undo/redo is a list of them.

export const emptyDoc = (goal = 8) => ({ version: 1, name: 'my-creature', head: { radius: 0.15 }, bones: [], goal: { distance: goal } });

const round = (v) => Math.round(v * 1000) / 1000;
const pt = ([x, y]) => [round(x), round(y)];

/** The bone whose box contains the world point p, topmost (last drawn) first. */
export function boneAt(doc, p) {
  for (let i = doc.bones.length - 1; i >= 0; i--) {
    const b = doc.bones[i];
    const dx = b.to[0] - b.from[0];
    const dy = b.to[1] - b.from[1];
    const len = Math.hypot(dx, dy);
    if (len === 0) continue;
    const ux = dx / len, uy = dy / len;
    const rx = p[0] - (b.from[0] + b.to[0]) / 2, ry = p[1] - (b.from[1] + b.to[1]) / 2;
    if (Math.abs(rx * ux + ry * uy) <= len / 2 && Math.abs(-rx * uy + ry * ux) <= b.width / 2) return i;
  }
  return -1;
}

/** Adds a bone from→to: the first is the torso; a later one is a child of `parent` (an index). */
export function addBone(doc, from, to, parent, width) {
  const bones = doc.bones.map((b) => ({ ...b }));
  if (bones.length === 0) {
    bones.push({ id: 'torso', from: pt(from), to: pt(to), width });
  } else {
    let n = bones.length;
    while (bones.some((b) => b.id === `bone${n}`)) n += 1;
    bones.push({ id: `bone${n}`, parent: bones[parent].id, from: pt(from), to: pt(to), width });
  }
  return { ...doc, bones };
}

/** Removes a bone and every bone below it. */
export function deleteBone(doc, index) {
  const gone = new Set([doc.bones[index].id]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const b of doc.bones) if (b.parent && gone.has(b.parent) && !gone.has(b.id)) { gone.add(b.id); grew = true; }
  }
  return { ...doc, bones: doc.bones.filter((b) => !gone.has(b.id)) };
}

/** Moves one end ('from' or 'to') of a bone. */
export function moveEnd(doc, index, end, p) {
  const bones = doc.bones.map((b, i) => (i === index ? { ...b, [end]: pt(p) } : b));
  return { ...doc, bones };
}

export function setWidth(doc, index, width) {
  return { ...doc, bones: doc.bones.map((b, i) => (i === index ? { ...b, width } : b)) };
}

export function setGoal(doc, distance) {
  return { ...doc, goal: { distance: round(distance) } };
}

/** Every draggable end: [bone index, 'from' | 'to', point]. */
export function ends(doc) {
  return doc.bones.flatMap((b, i) => [[i, 'from', b.from], [i, 'to', b.to]]);
}

/** A one-frame trajectory of the drawn pose, for the shared drawing code. */
export function poseOf(doc) {
  const bones = doc.bones.filter((b) => Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]) > 0);
  const index = new Map(bones.map((b, i) => [b.id, i]));
  const bodies = bones.map((b) => ({ kind: 'box', id: b.id, parent: b.parent ? index.get(b.parent) ?? 0 : -1,
    halfLength: Math.hypot(b.to[0] - b.from[0], b.to[1] - b.from[1]) / 2, halfWidth: b.width / 2 }));
  const poses = bones.flatMap((b) => [(b.from[0] + b.to[0]) / 2, (b.from[1] + b.to[1]) / 2, Math.atan2(b.to[1] - b.from[1], b.to[0] - b.from[0])]);
  if (bones.length) {
    bodies.push({ kind: 'circle', id: 'head', parent: 0, radius: doc.head.radius });
    poses.push(bones[0].to[0], bones[0].to[1], 0);
  }
  const startX = bones.length ? bones[0].to[0] : 0;
  return { timeStep: 1 / 60, every: 1, frameCount: 1, steps: [0], bodies, poses, headContact: [0], startX, goalX: startX + doc.goal.distance };
}
