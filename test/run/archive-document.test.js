// archive.json as checkArchiveShape reads it back: its descriptor resolved,
// so what draws the archive has every dimension's range even when the file
// leaves them to the measures.
import { describe, it, expect } from 'vitest';
import { checkArchiveShape, ARCHIVE_FORMAT_VERSION } from '../../lib/run/archive-document.js';
import { MEASURES } from '../../lib/run/descriptors.js';

const archive = (descriptor, cells = []) => ({
  version: ARCHIVE_FORMAT_VERSION, kind: 'skelevo-archive', descriptor,
  generation: 0, evaluations: 0, coverage: 0, qdScore: 0, qdScoreOffset: 0, cells,
});

describe('checkArchiveShape', () => {
  it("gives the descriptor with the measures' own ranges where the file leaves them out, and the file's where it has them", () => {
    const doc = checkArchiveShape(archive({ names: ['upright', 'tilt'], bins: [2, 3] }), 'archive.json');
    expect(doc.descriptor).toEqual({ names: ['upright', 'tilt'], ranges: [MEASURES.upright.range, MEASURES.tilt.range], bins: [2, 3] });
    const own = { names: ['tilt'], ranges: [[0.25, 0.5]], bins: [4] };
    expect(checkArchiveShape(archive(own)).descriptor).toEqual(own);
  });

  it('keeps the cells as the file has them', () => {
    const cells = [{ index: 1, bin: [1], descriptor: [0.3], elite: { fitness: { total: 2 }, goalReached: false, chromosome: [1] } }];
    expect(checkArchiveShape(archive({ names: ['tilt'], bins: [2] }, cells)).cells).toEqual(cells);
  });

  it('refuses a descriptor MAP-Elites would not accept, naming the file and field', () => {
    expect(() => checkArchiveShape(archive({ names: ['nope'], bins: [2] }), 'run/archive.json'))
      .toThrow(expect.objectContaining({ name: 'FileFormatError', file: 'run/archive.json', path: 'descriptor.names[0]' }));
  });
});
