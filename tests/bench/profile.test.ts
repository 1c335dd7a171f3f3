/**
 * The drag profile's attribution (bench/profile.mjs): a source map names a frame's source file, and the samples under the store's flush go to the part it called.
 */
import { describe, expect, it } from 'vitest';
import { flushProfile, sourceLookup, type CallFrame } from '../../bench/profile.mjs';

describe('sourceLookup', () => {
  it('names the source file of a generated line and column', () => {
    // Line 0: column 0 from a.ts, column 10 from b.ts; line 1: column 4 from a.ts again.
    // Segments are VLQ deltas: [0,0,0,0] = "AAAA", [10,1,0,0] = "UCAA", [4,-1,0,0] = "IDAA".
    const at = sourceLookup({
      mappings: 'AAAA,UCAA;IDAA',
      sources: ['../src/a.ts', '../src/b.ts'],
    });
    expect(at(0, 3)).toEqual({ source: '../src/a.ts', line: 1 });
    expect(at(0, 12)).toEqual({ source: '../src/b.ts', line: 1 });
    expect(at(1, 2)).toBeUndefined();
    expect(at(1, 9)).toEqual({ source: '../src/a.ts', line: 1 });
  });
});

describe('flushProfile', () => {
  const frame = (functionName: string, url: string): CallFrame => ({
    functionName,
    url,
    lineNumber: 0,
    columnNumber: 0,
  });
  // root → flush → matrix listener → writeCell; flush → plane listener; root → idle.
  const profile = {
    nodes: [
      { id: 1, callFrame: frame('(root)', ''), children: [2, 6] },
      { id: 2, callFrame: frame('flush', 'store'), children: [3, 5] },
      { id: 3, callFrame: frame('render', 'matrixPanel'), children: [4] },
      { id: 4, callFrame: frame('writeCell', 'katexView') },
      { id: 5, callFrame: frame('draw', 'plane') },
      { id: 6, callFrame: frame('(idle)', '') },
    ],
    // Each sample lasts until the next: 1, 2, 3, 4 ms (µs in the profile).
    samples: [4, 4, 5, 6, 3],
    timeDeltas: [0, 1000, 2000, 3000, 4000],
  };

  it('gives each sample under the flush to the listener the flush called', () => {
    const p = flushProfile(
      profile,
      (f) => f.url || f.functionName,
      (f) => f.functionName === 'flush',
    );
    expect(p.totalMs).toBe(10);
    expect(p.flushMs).toBe(6);
    expect(p.parts).toEqual([
      ['matrixPanel', 3],
      ['plane', 3],
    ]);
    expect(p.self).toEqual([
      ['katexView writeCell', 3],
      ['plane draw', 3],
    ]);
  });

  it('counts each source file a sample passed through once, with all it called', () => {
    const p = flushProfile(
      profile,
      (f) => f.url || f.functionName,
      (f) => f.functionName === 'flush',
    );
    expect(p.files).toEqual([
      ['store', 6],
      ['katexView', 3],
      ['matrixPanel', 3],
      ['plane', 3],
    ]);
  });
});
