// What piscina loads on each worker thread: a CommonJS door to
// evaluation-worker.js. piscina require()s its worker file first and imports
// it only if that fails; on Node 20.19+ require() of an ES module is tried
// synchronously, and a thread ended while that require() instantiates the
// module graph aborts the whole process ("FATAL ERROR: v8::Module::IsGraphAsync
// must be used on an instantiated module", seen once in a test run whose
// evaluation time limit replaced workers as they started). Through this file
// the module is only ever import()ed, which a thread's end just abandons.
// piscina awaits the handler it finds here, so a task still comes only once
// the worker's engine is loaded.
'use strict';
module.exports = import('./evaluation-worker.js').then((m) => m.default);
