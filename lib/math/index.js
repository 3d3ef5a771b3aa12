// The transcendental functions the core computes with, the same to the bit on
// every JavaScript engine: a port of fdlibm as Node 20's V8 compiles it.
// Engines round Math.sin, Math.log, Math.pow and the rest as their own libm
// does (newer V8 uses LLVM-libc, correctly rounded; Node 20 uses fdlibm), so
// a run that called Math's would evolve differently in a browser, or on
// another Node, than here. Math.sqrt, Math.abs, Math.floor, Math.hypot and
// the arithmetic operators are exact or correctly rounded by the standard,
// so they need no replacement.
export { sin, cos, tan } from './trig.js';
export { atan, atan2 } from './atan.js';
export { exp, expm1, log, tanh } from './exp-log.js';
export { pow } from './pow.js';
