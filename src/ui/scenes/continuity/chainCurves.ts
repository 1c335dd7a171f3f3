/**
 * The numbers every view of the chain draws from, kept in flat reused buffers: each segment's
 * power-basis coefficients C = M · G and its curve samples. A drag recomputes only the
 * segments whose G changed (G is immutable, so identity tells), and evaluating Q, Q', Q''
 * anywhere allocates nothing: the hot path stays linear in the segments and free of garbage.
 */
import type { GeometryVector } from '../../../math';
import { basis as basisOf } from '../../../math';
import type { ChainBasis } from './chainState';

/** Curve samples per segment: smooth for a few segments, light for a thousand. */
export function samplesPerSegment(n: number): number {
  return n <= 8 ? 64 : n <= 64 ? 24 : 8;
}

export class ChainCurves {
  /** Segment k's C = M·G at 8k: ax, ay, bx, by, cx, cy, dx, dy (rows a, b, c, d; x, y). */
  coef = new Float64Array(0);
  /** Segment k's samples Q(i / (s − 1)), i < s, at 2·s·k as x, y pairs (s = perSegment). */
  samples = new Float64Array(0);
  perSegment = 0;
  count = 0;
  private shown: (GeometryVector | undefined)[] = [];
  private shownBasis: ChainBasis | undefined;

  /** Brings the buffers up to the given chain; true when anything changed. */
  update(basis: ChainBasis, segments: readonly GeometryVector[]): boolean {
    const n = segments.length;
    let changed = false;
    if (n !== this.count || basis !== this.shownBasis) {
      this.count = n;
      this.shownBasis = basis;
      this.perSegment = samplesPerSegment(n);
      if (this.coef.length !== 8 * n) this.coef = new Float64Array(8 * n);
      const size = 2 * this.perSegment * n;
      if (this.samples.length !== size) this.samples = new Float64Array(size);
      this.shown = new Array<GeometryVector | undefined>(n);
      changed = true;
    }
    const m = basisOf(basis).matrix;
    for (let k = 0; k < n; k++) {
      const g = segments[k]!;
      if (this.shown[k] === g) continue;
      this.shown[k] = g;
      changed = true;
      const o = 8 * k;
      for (let i = 0; i < 4; i++) {
        const row = m[i]!;
        let x = 0;
        let y = 0;
        for (let r = 0; r < 4; r++) {
          const w = row[r]!;
          x += w * g[r as 0][0];
          y += w * g[r as 0][1];
        }
        this.coef[o + 2 * i] = x;
        this.coef[o + 2 * i + 1] = y;
      }
      this.sampleSegment(k);
    }
    return changed;
  }

  private sampleSegment(k: number): void {
    const c = this.coef;
    const o = 8 * k;
    const s = this.perSegment;
    const base = 2 * s * k;
    for (let i = 0; i < s; i++) {
      const u = i / (s - 1);
      this.samples[base + 2 * i] = ((c[o]! * u + c[o + 2]!) * u + c[o + 4]!) * u + c[o + 6]!;
      this.samples[base + 2 * i + 1] =
        ((c[o + 1]! * u + c[o + 3]!) * u + c[o + 5]!) * u + c[o + 7]!;
    }
  }

  /**
   * Q(u), Q'(u) or Q''(u) (order 0, 1, 2) of segment k, written into out[0], out[1]:
   * T(u)·C, T'(u)·C = [3u² 2u 1 0]·C, T''(u)·C = [6u 2 0 0]·C by Horner's rule.
   */
  at(k: number, u: number, order: 0 | 1 | 2, out: Float64Array | number[]): void {
    const c = this.coef;
    const o = 8 * k;
    for (let j = 0; j < 2; j++) {
      const a = c[o + j]!;
      const b = c[o + 2 + j]!;
      const cc = c[o + 4 + j]!;
      out[j] =
        order === 0
          ? ((a * u + b) * u + cc) * u + c[o + 6 + j]!
          : order === 1
            ? (3 * a * u + 2 * b) * u + cc
            : 6 * a * u + 2 * b;
    }
  }
}
