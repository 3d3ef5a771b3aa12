// Generated from package.json (scripts/build-validators.js): a JSON import
// would keep the core out of browsers and need Node >= 20.10.
/** This package's version, recorded in every file a run writes. */
export { VERSION } from '../generated/version.js';
