// Turning what was typed into values: numbers and names only. Whether a value
// is allowed is the library's to say (its errors name the flag typed, through
// flagForPath); the bounds checked here are those of flags the library has
// no setting for (a plot's size, a port).
import { InvalidArgumentError, Option } from 'commander';
import { RUN_FLAGS } from '../lib/internals.js';

/** @param {string} value */
const isInteger = (value) => /^\s*-?\d+\s*$/.test(value) && Number.isSafeInteger(Number(value));

/** An integer, any: its range is the library's to check. @param {string} value */
export const anyInteger = (value) => {
  if (!isInteger(value)) throw new InvalidArgumentError(`expected an integer, found "${value}"`);
  return Number(value);
};

/** A finite number, any: its range is the library's to check. @param {string} value */
export const anyNumber = (value) => {
  const n = Number(value);
  if (value.trim() === '' || !Number.isFinite(n)) throw new InvalidArgumentError(`expected a number, found "${value}"`);
  return n;
};

/** One number, or several separated by commas (a list): their ranges are the library's to check. @param {string} value */
export const numberOrList = (value) => (value.includes(',') ? value.split(',').map(anyNumber) : anyNumber(value));

/** An integer of at least `min`. @param {number} min */
export const integer = (min) => (/** @type {string} */ value) => {
  const n = anyInteger(value);
  if (n < min) throw new InvalidArgumentError(`expected an integer >= ${min}, found "${value}"`);
  return n;
};

/** An integer in [min, max]. @param {number} min @param {number} max */
export const integerIn = (min, max) => (/** @type {string} */ value) => {
  const n = anyInteger(value);
  if (n < min || n > max) throw new InvalidArgumentError(`expected an integer in [${min}, ${max}], found "${value}"`);
  return n;
};

// Files skelevo writes, and pictures a user might expect: a directory named
// like one is a file name given where a directory goes, and would be made a
// directory holding what the command writes.
const FILE_EXTENSIONS = ['png', 'gif', 'svg', 'jpg', 'jpeg', 'webp', 'mp4', 'json', 'jsonl'];

/** A directory a command writes into: never named as one of the files it or others write. @param {string} value */
export const directory = (value) => {
  const ext = /\.([a-z0-9]+)$/i.exec(value.replace(/[/\\]+$/, ''))?.[1]?.toLowerCase();
  if (ext && FILE_EXTENSIONS.includes(ext)) throw new InvalidArgumentError(`expected a directory to write into, found a file name, "${value}": give a directory (the files in it are named for you)`);
  return value;
};

/** A number in [min, max]. @param {number} min @param {number} max */
export const real = (min, max) => (/** @type {string} */ value) => {
  const n = anyNumber(value);
  if (n < min || n > max) throw new InvalidArgumentError(`expected a number in [${min}, ${max}], found "${value}"`);
  return n;
};

/** A number > 0. @param {string} value */
export const positive = (value) => {
  const n = anyNumber(value);
  if (n <= 0) throw new InvalidArgumentError(`expected a number > 0, found "${value}"`);
  return n;
};

/** A thread count or "auto", checked by `check` (the library's). */
export const threadsOrAuto = (check = (/** @type {number} */ n) => n) => (/** @type {string} */ value) => {
  if (value.trim() === 'auto') return 'auto';
  if (!/^\s*\d+\s*$/.test(value)) throw new InvalidArgumentError(`expected an integer >= 1 or "auto", found "${value}"`);
  return check(integer(1)(value));
};

/** The camelCase name commander keeps a flag's value under. @param {string} flag */
export const attributeOf = (flag) => flag.replace(/-([a-z])/g, (_, /** @type {string} */ c) => c.toUpperCase());

/**
 * The run flags (the library's table, lib/run/run-flags.js) as commander
 * options: a default shown in help is never applied, since only what the
 * user typed reaches the library.
 * @returns {Option[]}
 */
export function runFlagOptions() {
  return RUN_FLAGS.map((row) => {
    const option = new Option(row.value ? `--${row.flag} <${row.value}>` : `--${row.flag}`, row.help);
    // a ground's kind is the creature's, checked (and named) where the terrain is built
    if (row.type === 'choice' && row.key) option.choices(/** @type {string[]} */ ([...(row.choices ?? [])]));
    else if (row.type === 'integer') option.argParser(anyInteger);
    else if (row.type === 'number') option.argParser(anyNumber);
    else if (row.type === 'numbers') option.argParser(numberOrList);
    if (row.default !== undefined) option.default(row.default);
    return option;
  });
}

/**
 * The run flags the user typed, by flag name (RUN_FLAGS' `flag`): what
 * configFromFlags() lays over a --config file.
 * @param {import('commander').Command} cmd
 * @param {Record<string, any>} values
 */
export function givenRunFlags(cmd, values) {
  /** @type {Record<string, unknown>} */
  const given = {};
  for (const { flag } of RUN_FLAGS) {
    const key = attributeOf(flag);
    if (cmd.getOptionValueSource(key) === 'cli') given[flag] = values[key];
  }
  return given;
}
