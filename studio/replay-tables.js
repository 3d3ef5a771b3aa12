// @ts-check
// The tables under the replay, one entry each: a later table (the gait
// metrics of the replayed elite, say) is one more entry in REPLAY_TABLES.
// Each gets the elite being replayed and returns its rows; every value says
// its unit, since fitness points are not metres and the "time" term is not
// seconds.
import { DEFAULT_CONFIG, TERMS, WALK_BARS, GAIT_BARS, resolveScoring, recordedConfig, SkelevoError } from '../lib/core-internals.js';
import { goalWords } from './goal-words.js';
import { mass } from './format.js';

/** A torso turned further than this from its start lies on its side or its back, whatever its head's height. */
export const TIPPED_DEGREES = 90;

// two decimals here, where one would hide small terms (the time term is 0.01 a step); with the page's separators
const pts = (/** @type {number | undefined} */ v) => (v || 0).toLocaleString('en-US', { minimumFractionDigits: 2, maximumFractionDigits: 2 });
// `|| 0`: a term of -0 points reads as 0, not "-0"
const num = (/** @type {number} */ v, d = 2) => ((Math.round(v * 10 ** d) / 10 ** d) || 0).toLocaleString('en-US');

/**
 * @typedef {object} Shown  the elite the replay shows
 * @property {{ total: number, distance: number, backtrack: number, headContact: number, time: number }} fitness  as replayed
 * @property {any} elite  its elite document
 * @property {import('../lib/gait/metrics.js').GaitMetrics | undefined} [gait]  measured on the replay
 * @property {import('../lib/gait/walk.js').WalkVerdict | null | undefined} [walk]  judged on a replay of the whole time
 * @property {EvolvedBody | null} [body]  an evolved body against the drawn one, as the replay reply gives it
 */

/**
 * @typedef {{ size: number, mass: number, bones: Record<string, { length: number, width: number, mass: number }> }} BodyMeasures
 * @typedef {object} EvolvedBody
 * @property {string} mode  how the run evolved the body (docs/morphology.md)
 * @property {number} range  how far a bone may change, a fraction
 * @property {BodyMeasures} drawn
 * @property {BodyMeasures} evolved
 * @property {{ drawn: unknown, evolved: unknown }} [documents]  the two skeleton documents, for the body view
 */

/**
 * @typedef {object} ReplayTable
 * @property {string} id
 * @property {string} caption
 * @property {string[]} columns
 * @property {(shown: Shown) => (string | string[])[][]} rows  a cell that is a list of items wraps between them
 */

/**
 * The step the elite's physics ran at: its own config's, or the default's for
 * one that recorded none; its step counts are seconds only through it.
 * @param {any} elite
 * @returns {number}
 */
const timeStepOf = (elite) => elite?.config?.timeStep ?? DEFAULT_CONFIG.timeStep;

/**
 * The fitness terms of the replayed elite, each with what it measured in its own unit.
 * @param {Shown} shown
 */
function termRows({ fitness: f, elite }) {
  let profile;
  try {
    // the profile the file recorded, by its version's names (an older elite's "locomotion" is locomotion-v1)
    profile = resolveScoring(recordedConfig(elite?.config, 'elite', elite?.version)?.fitness, elite?.config?.task);
  } catch (e) {
    if (!(e instanceof SkelevoError)) throw e;
    return Object.entries(f).map(([t, v]) => [t, pts(v), '']);
  }
  const w = { ...profile.weights, ...elite?.config?.fitnessWeights };
  if (profile.name !== DEFAULT_CONFIG.fitness) return [...profileRows(profile, f, w), ['total', pts(f.total), 'the sum, which the run ranks by']];
  const dt = timeStepOf(elite);
  const goal = elite?.skeleton?.goal?.distance;
  const perMetre = goal > 0 ? w.goal / goal : NaN;
  const steps = w.time > 0 ? Math.round(-f.time / w.time) : null;
  return [
    ['distance', pts(f.distance), Number.isFinite(perMetre)
      ? `furthest head progress ${num(f.distance / perMetre)} m of ${num(goal)} m (${num(perMetre, 1)} a metre)` : ''],
    ['backtrack', pts(f.backtrack), Number.isFinite(perMetre) && w.backtrack > 0
      ? `ended ${num(-f.backtrack / w.backtrack / perMetre)} m behind its furthest (× ${w.backtrack})` : ''],
    ['head contact', pts(f.headContact), f.headContact ? `head touched the ground (−${num(w.headContact)} once)` : 'head never touched the ground'],
    ['time', pts(f.time), steps === null ? '' : `${steps.toLocaleString('en-US')} steps = ${num(steps * dt)} s (−${w.time} a step)`],
    // the task's terms (docs/tasks.md), after the report's own
    ...profileRows({ terms: profile.terms.slice(5) }, f, w),
    ['total', pts(f.total), 'the sum, which the run ranks by'],
  ];
}

/**
 * The gait metrics of the replayed elite, each with its unit (lib/gait/metrics.js; the README defines them).
 * @param {Shown} shown
 */
function gaitRows({ gait: g, elite }) {
  if (!g) return [['—', '—', 'not measured for this elite']];
  const dt = timeStepOf(elite);
  const duty = Object.entries(g.dutyFactors).map(([b, d]) => `${b} ${num(d * 100, 0)}%`);
  const head = `${num(g.upright * 100, 0)}%`;
  // the library's upright counts the head's height only: a creature on its side with its head up is not upright
  const tipped = g.maxTilt > TIPPED_DEGREES;
  const task = elite?.config?.task;
  const words = goalWords(task, elite?.config?.fitness);
  return [
    ['upright', tipped ? 'tipped over' : head, tipped
      ? `its torso turned past ${TIPPED_DEGREES}° (its head was at 60% of its starting height or more on ${head} of steps)`
      : 'steps with the head at 60% of its starting height or more'],
    ['max tilt', `${num(g.maxTilt, 0)}°`, 'the largest turn of the torso from its start (a cartwheel is 360°)'],
    ['speed', `${num(g.speed)} m/s`, 'head progress per simulated second'],
    words.line
      ? ['steps to goal', g.stepsToGoal === null ? 'not reached' : `${g.stepsToGoal} = ${num(g.stepsToGoal * dt)} s`, 'when the head crossed the goal line']
      : words.lineName === 'marker'
        ? ['steps to the marker', g.stepsToGoal === null ? 'not passed' : `${g.stepsToGoal} = ${num(g.stepsToGoal * dt)} s`,
          'when the head passed the distance marker: no goal of the locomotion profile, whose walk goes on for its seconds']
        : ['steps to the goal line', g.stepsToGoal === null ? 'not crossed' : `${g.stepsToGoal} = ${num(g.stepsToGoal * dt)} s`,
          `when the head crossed the goal line, which is not the ${task} task's goal (${words.goal})`],
    ['cost of transport', g.costOfTransport === null ? '—' : num(g.costOfTransport), "the motors' work over weight × distance"],
    ['period', g.period === null ? 'not periodic' : `${num(g.period, 3)} s`, 'how often the joints repeat their motion'],
    ['duty factors', duty.length ? duty : 'no bone touched the ground', 'share of steps each bone touches the ground'],
  ];
}

/**
 * An evolved body against the body as drawn, bone by bone (lib/creature/body.js;
 * docs/morphology.md): each bone's length and width, drawn → evolved, and the change.
 * @param {Shown} shown
 */
function bodyRows({ body }) {
  if (!body) return [['—', 'as drawn', 'as drawn', 'the run evolved the controller only (body: fixed)']];
  const change = (/** @type {number} */ a, /** @type {number} */ b) => `${b >= a ? '+' : '−'}${num(Math.abs(b / a - 1) * 100, 0)}%`;
  const cm = (/** @type {number} */ x) => `${num(x * 100, 0)} cm`;
  /** @type {(a: number, b: number, unit: (x: number) => string) => string} */
  const side = (a, b, unit) => `${unit(a)} → ${unit(b)} (${change(a, b)})`;
  const { drawn, evolved } = body;
  return [
    ...Object.keys(drawn.bones).map((id) => {
      const d = drawn.bones[id], e = evolved.bones[id];
      return [id, side(d.length, e.length, cm), side(d.width, e.width, cm), side(d.mass, e.mass, mass)];
    }),
    ['whole body', side(drawn.size, evolved.size, cm), `${body.mode}, ±${num(body.range * 100, 0)}%`, side(drawn.mass, evolved.mass, mass)],
  ];
}

/**
 * The walk verdict of the replayed elite (lib/gait/walk.js; docs/fitness.md defines it), each value against its bar.
 * @param {Shown} shown
 */
function walkRows({ walk: w }) {
  if (!w) return [['—', '—', 'not judged (terrain is laid out only to the goal line)']];
  const b = WALK_BARS;
  const g = GAIT_BARS;
  /** @type {<T>(x: T | null | undefined, f: (x: T) => string) => string} */
  const or = (x, f) => (x === null || x === undefined ? '—' : f(x));
  const head = w.headRidesLow ? 'not judged: its head rides on the ground' : null;
  const legs = Array.isArray(w.feet) ? w.feet : [];
  const legged = legs.length > 0;
  const pc = (/** @type {number} */ x) => `${num(x * 100, 0)}%`;
  const feet = legged ? [
    ['gait', w.gait ?? '—', `a walk (below ${b.runFroude} Froude; a walk or a run from it), from the feet below`],
    ['feet down', legs.map((f) => `${f.id} ${pc(f.duty)}`), `each foot at least ${pc(g.walkDuty)} of the time`],
    ['airborne', or(w.flight, pc), `at most ${pc(g.walkFlight)}: no foot on the ground`],
    ['footfalls', w.phase && w.phase.length > 1 ? w.phase.slice(1).map((p) => (p === null ? '—' : num(p, 2))) : '—', 'evenly spaced: the second of two feet half a stride after the first'],
    ...(w.passes === null || w.passes === undefined ? [] : [['feet passing', `${num(w.passes, 1)} a stride`, 'twice a stride: each foot leads in turn']]),
    ['stride', or(w.strideLength, (x) => `${num(x, 2)} leg lengths`), `Alexander's 2.3 Fr^0.3: ${or(w.strideLengthExpected, (x) => num(x, 2))}`],
    ['other contact', or(w.otherContact, pc), `at most ${pc(g.walkOther)}: nothing but feet on the ground`],
  ] : [];
  return [
    ['verdict', w.natural ? 'natural' : 'not natural', `watched for ${num(w.seconds, 1)} s with the goal out of reach`],
    ['survived', `${num(w.survived, 1)} s`, `the whole ${num(w.seconds, 1)} s without a fall`],
    ['Froude number', or(w.froude, (x) => num(x, 3)), legged ? `at least ${b.froudeMin}: v²/(g h) of the torso's mean speed, h the leg length`
      : `${b.froudeMin} to ${b.froudeMax}: v²/(g h) of the torso's mean speed`],
    ...feet,
    ['torso tilt', or(w.tiltRms, (x) => `${num(x, 1)}° RMS`), `at most ${b.tiltRms}°`],
    ['head bob', or(w.headBob, (x) => `${num(x * 100, 0)}%`), head ?? `at most ${num(b.headBob * 100, 0)}% of its height`],
    ['head low point', or(w.headLow, (x) => `${num(x * 100, 0)}%`), head ?? `at least ${num(b.headLow * 100, 0)}% of its height`],
    ['gait loop seam', or(w.loopSeam, (x) => `${num(x * 100, 1)}%`), `at most ${num(b.loopSeam * 100, 0)}% of its size`],
  ];
}

/** @type {ReplayTable[]} */
export const REPLAY_TABLES = [
  { id: 'terms', caption: 'fitness terms', columns: ['term', 'points', 'what it measured'], rows: termRows },
  { id: 'gait', caption: 'gait', columns: ['metric', 'value', 'what it measures'], rows: gaitRows },
  { id: 'body', caption: 'body', columns: ['bone', 'length', 'width', 'mass'], rows: bodyRows },
  { id: 'walk', caption: 'walk', columns: ['measure', 'value', 'a natural walk'], rows: walkRows },
];

/**
 * The terms of a profile made of library terms: each is its weight times a
 * dimensionless value, which the description says how to read.
 */
/**
 * @param {{ terms: readonly string[], descriptions?: Readonly<Record<string, string>> }} profile
 * @param {Record<string, number>} f  the fitness terms, as replayed
 * @param {Record<string, number>} w  the profile's weights
 */
function profileRows(profile, f, w) {
  return profile.terms.filter((t) => t !== 'total').map((t) => [t, pts(f[t] ?? 0),
    `${w[t] ? num((f[t] ?? 0) / w[t], 3) : '–'} × ${num(w[t] ?? 0)}: ${profile.descriptions?.[t] ?? (Object.hasOwn(TERMS, t) ? TERMS[/** @type {keyof typeof TERMS} */ (t)].description : undefined) ?? ''}`]);
}

/**
 * Renders every table that has rows for `shown`; none while nothing is
 * shown (a table of headers alone says nothing). A caption names its table
 * only: the replay's caption above names the elite, once.
 * @param {HTMLElement} container
 * @param {Shown | null} shown
 */
export function renderReplayTables(container, shown) {
  if (!shown) { container.replaceChildren(); return; }
  container.replaceChildren(...REPLAY_TABLES.map((t) => ({ t, rows: t.rows(shown) })).filter(({ rows }) => rows.length).map(({ t, rows }) => {
    const table = document.createElement('table');
    table.id = t.id;
    table.dataset.testid = t.id;
    const cap = table.createCaption();
    cap.textContent = `${t.caption} of the elite shown`;
    const head = table.createTHead().insertRow();
    for (const c of t.columns) { const th = document.createElement('th'); th.scope = 'col'; th.textContent = c; head.append(th); }
    const body = table.createTBody();
    for (const cells of rows) {
      const tr = body.insertRow();
      cells.forEach((c, i) => {
        const cell = document.createElement(i === 0 ? 'th' : 'td');
        if (i === 0) /** @type {HTMLTableCellElement} */ (cell).scope = 'row';
        if (Array.isArray(c)) {
          // a list: its items are kept whole and the cell wraps between them
          cell.className = 'list';
          c.forEach((item, k) => { if (k) cell.append(', '); const span = document.createElement('span'); span.textContent = item; cell.append(span); });
        } else cell.textContent = c;
        tr.append(cell);
      });
    }
    return table;
  }));
}
