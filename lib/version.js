import pkg from '../package.json' with { type: 'json' };

/** This package's version, recorded in every file a run writes. */
export const VERSION = pkg.version;
