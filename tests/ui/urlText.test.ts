/** urlText: the URL's numbers read back as the state's, without float noise spelled out. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readUrlNumber, urlText } from '../../src/ui/kit/urlState';

describe('urlText', () => {
  it('writes short numbers short and drops float noise', () => {
    expect(urlText(6.499999999999999)).toBe('6.5');
    expect(urlText(3.9999999999999996)).toBe('4');
    expect(urlText(0.1 + 0.2)).toBe('0.3');
    expect(urlText(-0)).toBe('0');
    expect(urlText(1000005.000000005)).toBe('1000005.000000005');
    expect(urlText(5.000000005)).toBe('5.000000005');
  });

  it('reads back within 4 units in the last place of every number', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        const back = readUrlNumber(urlText(x));
        expect(Math.abs(back - x)).toBeLessThanOrEqual(4 * Math.abs(x) * Number.EPSILON);
      }),
      { numRuns: 5000 },
    );
  });
});
