// @ts-check
// Runs kept in this browser: IndexedDB, so that they survive a reload and a
// closed tab. One record per run (its creature, settings, state), one per
// line its run folder would hold (generations.jsonl's and elites.jsonl's,
// elite.json being the last elite line), and the optimizer's state after
// the last generation, to resume from. A generation is written in one
// transaction, so the store never holds a generation without its elite or
// a checkpoint ahead of its lines.

/** A run's record: keyed by its id, the rest is the run's own (local-runs.js writes it). @typedef {{ id: string, [field: string]: unknown }} RunRecord */

const DB = 'skelevo-studio';
const VERSION = 1;

/** @param {IDBRequest | IDBTransaction} r */
const done = (r) => new Promise((resolve, reject) => {
  if ('oncomplete' in r) {
    r.oncomplete = () => resolve(undefined);
    r.onerror = () => reject(r.error);
    r.onabort = () => reject(r.error ?? new Error('IndexedDB transaction aborted'));
  } else {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error);
  }
});

/**
 * @param {string} [name]  the database (tests give one of their own)
 */
export async function openRunStore(name = DB) {
  const req = indexedDB.open(name, VERSION);
  req.onupgradeneeded = () => {
    const db = req.result;
    db.createObjectStore('runs', { keyPath: 'id' });
    db.createObjectStore('lines', { keyPath: ['id', 'kind', 'n'] });
    db.createObjectStore('checkpoints', { keyPath: 'id' });
  };
  /** @type {IDBDatabase} */
  const db = await done(req);
  const tx = (/** @type {string[]} */ stores, /** @type {IDBTransactionMode} */ mode = 'readonly') => db.transaction(stores, mode);
  const range = (/** @type {string} */ id, /** @type {string} */ kind) => IDBKeyRange.bound([id, kind, -Infinity], [id, kind, Infinity]);
  return {
    /** @param {RunRecord} run */
    async putRun(run) {
      const t = tx(['runs'], 'readwrite');
      t.objectStore('runs').put(run);
      await done(t);
    },
    /** @type {(id: string) => Promise<any>} */
    getRun: (id) => done(tx(['runs']).objectStore('runs').get(id)),
    /** @returns {Promise<any[]>} */
    listRuns: () => done(tx(['runs']).objectStore('runs').getAll()),
    /**
     * A generation's lines and the run's new record and checkpoint, all or none.
     * @param {RunRecord} run  the run's record after this generation
     * @param {{ report: { generation: number }, elite: object | null, champions?: object | null, checkpoint: { generation: number, state: unknown } }} g
     */
    async addGeneration(run, { report, elite, champions, checkpoint }) {
      const t = tx(['runs', 'lines', 'checkpoints'], 'readwrite');
      const n = report.generation;
      t.objectStore('lines').put({ id: run.id, kind: 'generation', n, data: report });
      if (elite) t.objectStore('lines').put({ id: run.id, kind: 'elite', n, data: elite });
      if (champions) t.objectStore('lines').put({ id: run.id, kind: 'champions', n, data: champions });
      t.objectStore('checkpoints').put({ id: run.id, ...checkpoint });
      t.objectStore('runs').put(run);
      await done(t);
    },
    /**
     * Lines of one kind, in generation order, at most `limit` of them (a store written by hand may hold any number).
     * @type {(id: string, kind: string, limit?: number) => Promise<{ n: number, data: any }[]>}
     */
    lines: (id, kind, limit) => done(tx(['lines']).objectStore('lines').getAll(range(id, kind), limit)),
    /** @type {(id: string, kind: string, n: number) => Promise<any>} */
    line: (id, kind, n) => done(tx(['lines']).objectStore('lines').get([id, kind, n])),
    /** @type {(id: string) => Promise<any>} */
    checkpoint: (id) => done(tx(['checkpoints']).objectStore('checkpoints').get(id)),
    /** @param {string} id */
    async deleteRun(id) {
      const t = tx(['runs', 'lines', 'checkpoints'], 'readwrite');
      t.objectStore('runs').delete(id);
      for (const kind of ['generation', 'elite', 'champions']) t.objectStore('lines').delete(range(id, kind));
      t.objectStore('checkpoints').delete(id);
      await done(t);
    },
    close: () => db.close(),
  };
}
