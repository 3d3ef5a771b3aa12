// Every error the library throws on purpose. The CLI turns these into one
// line and the class's exit code; anything else is a bug and keeps its stack.

/** Base class: a user's input or request was wrong. */
export class SkelevoError extends Error {
  /** The CLI's exit status for this kind of error: 2, bad usage or input. */
  static exitCode = 2;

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

  /** The exit status a command line should end with (the class's). */
  get exitCode() {
    return /** @type {typeof SkelevoError} */ (this.constructor).exitCode;
  }

  /**
   * `file: path: message`, the one line a user sees. A path is a document's
   * field names, which may be of any length: the line shows its first 120
   * characters, and of a file name its first and last 100.
   */
  toString() {
    const path = this.path && this.path.length > 120 ? `${this.path.slice(0, 119)}…` : this.path;
    // a file's name is the user's, and may be as long as the system allows (4,096 bytes)
    const file = this.file && this.file.length > 200 ? `${this.file.slice(0, 99)}…${this.file.slice(-100)}` : this.file;
    return [file, path, this.message].filter(Boolean).join(': ');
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

/**
 * A file could not be written, or a directory made: a full disk, a read-only
 * one, a permission, a link in the way. The machine's problem (exit 1).
 */
export class FileSystemError extends SkelevoError {
  static exitCode = 1;
}

/** A replay did not reproduce the recorded fitness: a runtime failure (exit 1), not bad input. */
export class ReplayMismatchError extends SkelevoError {
  static exitCode = 1;
}

/** The physics engine could not be loaded, or failed: this machine's problem (exit 1). */
export class EngineError extends SkelevoError {
  static exitCode = 1;
}

/** An animation was asked of a motion that cannot give it: a gait loop of a motion with no steady cycle. */
export class NoGaitCycleError extends SkelevoError {}
