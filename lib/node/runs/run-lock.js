// One writer per run directory. Every writer of a run (a new run, a resume,
// the studio's runs, resumes and deletes) holds the directory's lock file
// while it writes: two resumes of one run at once interleaved their
// generations.jsonl lines, and the studio deleted a run the command line was
// still writing. The lock names its holder (pid, the process's start time
// where the system tells it, the boot, the host), appears whole or not at all
// (written beside it, then hard-linked into place, which fails if a lock is
// there), and is broken only when its holder is provably gone: on this host
// and boot, a pid that is not running, or one running with another start time
// (a pid reused). A lock from another host, or whose holder cannot be told,
// is never broken: the user is told who holds it.
import { readFileSync, linkSync, unlinkSync, openSync, writeSync, fsyncSync, closeSync, lstatSync, constants } from 'node:fs';
import { randomBytes } from 'node:crypto';
import { hostname } from 'node:os';
import { join } from 'node:path';
import { SkelevoError, FileSystemError } from '../../support/errors.js';
import { fsReason } from '../io/files.js';

/** The lock file, beside a run's marker. */
export const LOCK_FILE = '.skelevo-lock';
/** Held while a stale lock is broken, so that two breakers never break a lock taken meanwhile. */
const BREAKING = '.skelevo-lock-breaking';

/**
 * Whether a name in a run directory is the lock's: the lock, its breaker,
 * or either being written (`NAME.RANDOM.tmp`).
 * @param {string} name
 */
export const isLockFile = (name) => /^\.skelevo-lock(-breaking)?(\.[0-9a-f]{16}\.tmp)?$/.test(name);

/**
 * A process's start time, in clock ticks since boot (Linux: field 22 of /proc/PID/stat), or null where it cannot be told.
 * @param {number} pid
 */
function startTime(pid) {
  try {
    const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
    // the command's name, in parentheses, may hold spaces: the fields after it
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    return fields[19] ?? null;
  } catch {
    return null;
  }
}

function bootId() {
  try {
    return readFileSync('/proc/sys/kernel/random/boot_id', 'utf8').trim();
  } catch {
    return null;
  }
}

/** Whether a process of this pid is running here (EPERM: it is, another user's). @param {number} pid */
function running(pid) {
  try {
    process.kill(pid, 0);
    return true;
  } catch (e) {
    return /** @type {NodeJS.ErrnoException} */ (e).code === 'EPERM';
  }
}

/** This process, as a lock names it. */
const SELF = Object.freeze({ pid: process.pid, started: startTime(process.pid), boot: bootId(), host: hostname() });

/**
 * @typedef {object} LockHolder
 * @property {number} pid
 * @property {string | null} started
 * @property {string | null} boot
 * @property {string} host
 * @property {number} since  ms since the epoch
 * @property {string} purpose  what it holds the run for: evolve, resume, delete
 */

/**
 * What a lock file says, or null if it cannot be read as a lock.
 * @param {string} file
 * @returns {LockHolder | null}
 */
function readHolder(file) {
  try {
    const h = JSON.parse(readFileSync(file, 'utf8'));
    return Number.isInteger(h?.pid) && typeof h.host === 'string' ? h : null;
  } catch {
    return null;
  }
}

/**
 * Whether the holder is provably gone: only a holder of this host and boot
 * can be looked at.
 * @param {LockHolder} h
 */
function gone(h) {
  if (h.host !== SELF.host) return false;
  if (h.boot && SELF.boot && h.boot !== SELF.boot) return true; // the machine has restarted since
  if (!running(h.pid)) return true;
  const now = startTime(h.pid);
  return Boolean(h.started && now && now !== h.started);
}

/**
 * Who holds the lock of run directory `dir`, if anyone (a holder provably
 * gone holds nothing).
 * @param {string} dir
 * @returns {(LockHolder & { self: boolean }) | null}
 */
export function runLockHolder(dir) {
  const file = join(dir, LOCK_FILE);
  if (!lstatSync(file, { throwIfNoEntry: false })) return null;
  const h = readHolder(file);
  if (!h) return { pid: 0, started: null, boot: null, host: 'unknown', since: 0, purpose: 'unknown', self: false };
  if (gone(h)) return null;
  return { ...h, self: h.pid === SELF.pid && h.host === SELF.host && h.started === SELF.started };
}

/**
 * The holder in words, for a refusal.
 * @param {LockHolder & { self?: boolean }} h  host 'unknown': a lock file that cannot be read (nothing else of it is read)
 */
export function describeHolder(h) {
  if (h.host === 'unknown') return `its lock file ${LOCK_FILE} cannot be read as one skelevo writes (if no run is going there, delete that file)`;
  const where = h.host === SELF.host ? '' : ` on host ${h.host}`;
  const who = h.self ? 'this process' : `process ${h.pid}${where}`;
  return `${who} has held it since ${new Date(h.since).toISOString()} (${h.purpose})`;
}

/**
 * Takes the lock of run directory `dir` (which exists) for this process.
 * @param {string} dir
 * @param {string} purpose  evolve, resume, delete
 * @returns {{ release: () => void }}  release: idempotent
 * @throws {SkelevoError} when another writer holds it, naming that writer
 */
export function lockRun(dir, purpose) {
  const file = join(dir, LOCK_FILE);
  const holder = { ...SELF, since: Date.now(), purpose };
  for (let attempt = 0; ; attempt++) {
    try {
      placeAt(dir, LOCK_FILE, holder);
      break;
    } catch (e) {
      if (/** @type {NodeJS.ErrnoException} */ (e).code !== 'EEXIST') throw new FileSystemError(`cannot be locked for writing (${fsReason(e)})`, { file: dir, cause: e });
    }
    const h = runLockHolder(dir);
    if (h || attempt > 0 || !breakStale(dir)) {
      throw new SkelevoError(`is being written by another run: ${describeHolder(h ?? readHolder(file) ?? /** @type {LockHolder} */ ({ host: 'unknown' }))}; one run directory has one writer at a time`, { file: dir });
    }
  }
  held.set(file, holder.since);
  listenForExit();
  return {
    release() {
      if (!held.has(file)) return;
      held.delete(file);
      removeOwn(file, holder.since);
    },
  };
}

/**
 * Removes a lock whose holder is gone, under the breaking lock (a holder of
 * its own, broken the same way if its holder died): between reading who
 * holds the lock and removing it, no other breaker acts, and a lock taken
 * meanwhile by a live writer is read, and kept.
 * @param {string} dir
 * @returns {boolean} whether a stale lock was removed
 */
function breakStale(dir) {
  const breaking = join(dir, BREAKING);
  const mine = { ...SELF, since: Date.now(), purpose: 'breaking a stale lock' };
  try {
    placeAt(dir, BREAKING, mine);
  } catch (e) {
    if (/** @type {NodeJS.ErrnoException} */ (e).code !== 'EEXIST') return false;
    const b = readHolder(breaking);
    if (!b || !gone(b)) return false; // another breaker is at work
    try { unlinkSync(breaking); } catch { return false; }
    try { placeAt(dir, BREAKING, mine); } catch { return false; }
  }
  try {
    const file = join(dir, LOCK_FILE);
    const h = readHolder(file);
    if (!h || !gone(h)) return false;
    unlinkSync(file);
    return true;
  } finally {
    if (readHolder(breaking)?.since === mine.since) unlinkSync(breaking);
  }
}

/**
 * Writes a holder beside `name`, then hard-links it into place: the file
 * appears whole or not at all, and the link fails (EEXIST) if one is there.
 * @param {string} dir
 * @param {string} name
 * @param {LockHolder} holder
 */
function placeAt(dir, name, holder) {
  const tmp = join(dir, `${name}.${randomBytes(8).toString('hex')}.tmp`);
  const fd = openSync(tmp, constants.O_WRONLY | constants.O_CREAT | constants.O_EXCL | (constants.O_NOFOLLOW ?? 0), 0o644);
  try {
    writeSync(fd, `${JSON.stringify(holder)}\n`);
    fsyncSync(fd);
  } finally {
    closeSync(fd);
  }
  try {
    linkSync(tmp, join(dir, name));
  } catch (e) {
    if (!['EPERM', 'ENOTSUP', 'EOPNOTSUPP', 'ENOSYS'].includes(/** @type {{ code: string }} */ (e).code)) throw e;
    // a file system without hard links: created exclusively instead (its holder written just after)
    const lock = openSync(join(dir, name), constants.O_WRONLY | constants.O_CREAT | constants.O_EXCL | (constants.O_NOFOLLOW ?? 0), 0o644);
    try { writeSync(lock, `${JSON.stringify(holder)}\n`); } finally { closeSync(lock); }
  } finally {
    unlinkSync(tmp);
  }
}

/**
 * Removes a lock file if it is still this holder's (a lock broken as stale and taken since is another's).
 * @param {string} file
 * @param {number} since
 */
function removeOwn(file, since) {
  const h = readHolder(file);
  if (h?.pid !== SELF.pid || h.since !== since) return;
  try { unlinkSync(file); } catch { /* gone already */ }
}

/** Locks this process holds, by file: released on the way out, however the process ends short of a kill. */
const held = new Map();
let listening = false;
function listenForExit() {
  if (listening) return;
  listening = true;
  process.on('exit', () => {
    for (const [file, since] of held) removeOwn(file, since);
  });
}
