// fdlibm's minimax polynomial for e^r on |r| ≤ 0.5 ln 2 (its P1 … P5):
// exp (exp-log.js) and pow (pow.js) evaluate the same one, so one table.
export const P = new Float64Array([
  1.66666666666666019037e-01, -2.77777777770155933842e-03, 6.61375632143793436117e-05,
  -1.65339022054652515390e-06, 4.13813679705723846039e-08,
]);
