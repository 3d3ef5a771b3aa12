// Every error the library throws on purpose. The CLI turns these into one
// line and an exit code; anything else is a bug and keeps its stack.

/** Base class: a user's input or request was wrong (exit code 2 in the CLI). */
export class SkelevoError extends Error {
  /**
   * @param {string} message
   * @param {{ file?: string, path?: string, cause?: unknown }} [details]
   */
  constructor(message, { file, path, cause } = {}) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = new.target.name;
    /** the file the bad input came from, if any */
    this.file = file;
    /** JSON-pointer-like path of the bad field, e.g. `bones[3].parent` */
    this.path = path;
  }

  /** `file: path: message`, the one line a user sees. */
  toString() {
    return [this.file, this.path, this.message].filter(Boolean).join(': ');
  }
}

/** A skeleton document is malformed or physically impossible. */
export class SkeletonError extends SkelevoError {}

/** A chromosome has the wrong length or a gene out of range. */
export class ChromosomeError extends SkelevoError {}

/** An option or config value is invalid. */
export class ConfigError extends SkelevoError {}

/** A file could not be read or parsed, or is not the kind expected. */
export class FileFormatError extends SkelevoError {}

/** A replay did not reproduce the recorded fitness. */
export class ReplayMismatchError extends SkelevoError {}

/** The physics engine could not be loaded. */
export class EngineError extends SkelevoError {}
