// @ts-check
// CMA-ES's eigensolver in the page: ml-matrix's, as in Node
// (lib/node/engines/eigen.js), from its self-contained UMD build, which the
// site ships beside the page (the core imports no package, so it takes the
// solver in as its `eigen` option). Loaded only by a CMA-ES run.

/** @type {Promise<any> | null} */
let loading = null;
/** the UMD build's global, once its script has run */
const loaded = () => /** @type {{ mlMatrix?: any }} */ (globalThis).mlMatrix;

function load() {
  if (loaded()) return Promise.resolve(loaded());
  loading ??= new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = new URL('../../vendor/ml-matrix.umd.js', import.meta.url).href;
    s.onload = () => resolve(loaded());
    s.onerror = () => { loading = null; reject(new Error('could not load ml-matrix, the eigensolver CMA-ES needs')); };
    document.head.append(s);
  });
  return loading;
}

/** @returns {Promise<import('../../lib/optimizers/cmaes/cmaes.js').SymmetricEigen>} */
export async function loadEigen() {
  const { Matrix, EigenvalueDecomposition } = await load();
  return (matrix) => {
    const e = new EigenvalueDecomposition(new Matrix(matrix), { assumeSymmetric: true });
    return { values: e.realEigenvalues, vectors: e.eigenvectorMatrix.to2DArray() };
  };
}
