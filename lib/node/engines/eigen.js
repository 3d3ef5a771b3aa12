// The symmetric eigendecomposition CMA-ES needs, from ml-matrix (JAMA's
// tred2/tql2 Householder tridiagonalisation and QL iterations, a well-kept
// implementation). It lives in lib/node/ because the browser-safe core may
// import no package: the core's CMA-ES takes it as its `eigen` option.
import { Matrix, EigenvalueDecomposition } from 'ml-matrix';

/**
 * @type {import('../../optimizers/cmaes/cmaes.js').SymmetricEigen}
 */
export function symmetricEigen(matrix) {
  const e = new EigenvalueDecomposition(new Matrix(matrix), { assumeSymmetric: true });
  return { values: e.realEigenvalues, vectors: e.eigenvectorMatrix.to2DArray() };
}
