/**
 * The math core's verdict on every joint of a chain, worked out once per chain: the badges, the
 * table, the notes and the plots' "continuous" / "jumps" labels all read these, so they agree.
 */
import type { JointReport } from '../../../math';
import { continuityAt } from '../../../math';
import type { ChainBasis } from './chainState';
import { segmentOf } from './chainState';
import type { GeometryVector } from '../../../math';

const memo = new WeakMap<
  readonly GeometryVector[],
  { basis: ChainBasis; reports: JointReport[] }
>();

/** reports[j]: where segment j + 1 meets segment j + 2 (0-based j). */
export function jointReports(
  basis: ChainBasis,
  segments: readonly GeometryVector[],
): readonly JointReport[] {
  const known = memo.get(segments);
  if (known && known.basis === basis) return known.reports;
  const reports: JointReport[] = [];
  for (let j = 0; j + 1 < segments.length; j++) {
    reports.push(continuityAt(segmentOf(basis, segments[j]!), segmentOf(basis, segments[j + 1]!)));
  }
  memo.set(segments, { basis, reports });
  return reports;
}
