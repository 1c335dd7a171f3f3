/**
 * The chain's draggable handles, kept for the plane. Handles are rebuilt only for segments
 * whose G changed, and offered only for the segments in view — at most MAX_EDITABLE_SEGMENTS
 * of them: each handle costs a label on every frame, and a thousand overlapping handles cannot
 * be told apart anyway (zoom in to edit them).
 */
import type { GeometryVector } from '../../../math';
import { formatPoint } from '../../../math';
import type { Camera } from '../../../render/camera';
import { screenToWorld } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { JOINT_COLOR, segmentColor } from '../../../render/pictures/chain';
import type { PlaneHandle } from '../../parts/plane';
import type { ChainState, HandleRef } from './chainState';
import { firstHandleOf, handleLabel, handlePosition, handleRefs } from './chainState';

/** Handles are offered for at most this many segments in view at once. */
export const MAX_EDITABLE_SEGMENTS = 24;

export class ChainHandles {
  /** What each handle moves, and the handles the plane shows, index for index. */
  readonly refs: HandleRef[] = [];
  readonly handles: PlaneHandle[] = [];
  /** More segments in view than handles are offered for: none are. */
  dense = false;

  private allRefs: HandleRef[] = [];
  private blocks: (PlaneHandle[] | undefined)[] = [];
  private shown: (GeometryVector | undefined)[] = [];
  private visible: number[] = [];
  private seenCamera: Camera | undefined;
  private layoutKey = '';

  /** Brings the handles up to the state, the plane's camera and the theme. */
  sync(s: ChainState, cam: Camera | undefined, th: Theme): void {
    const n = s.segments.length;
    const joined = s.level !== 'none';
    const key = `${s.basis}/${n}/${joined}/${th.background}`;
    let rebuild = false;
    if (key !== this.layoutKey) {
      this.layoutKey = key;
      this.allRefs = handleRefs(n, s.basis, joined);
      this.blocks = new Array<PlaneHandle[] | undefined>(n);
      this.shown = new Array<GeometryVector | undefined>(n);
      this.seenCamera = undefined;
      rebuild = true;
    }
    if (rebuild || cam !== this.seenCamera) {
      this.seenCamera = cam;
      this.visible = this.segmentsInView(s, cam);
      rebuild = true;
    }
    for (const k of this.visible) {
      const g = s.segments[k]!;
      if (this.shown[k] === g) continue;
      this.shown[k] = g;
      this.blocks[k] = this.block(s, k, joined, th);
      rebuild = true;
    }
    if (rebuild) this.gather(joined);
  }

  /** The handles of the segments in view, in order, with what each moves. */
  private gather(joined: boolean): void {
    this.refs.length = 0;
    this.handles.length = 0;
    for (const k of this.visible) {
      const start = firstHandleOf(k, joined);
      this.blocks[k]!.forEach((hd, i) => {
        this.refs.push(this.allRefs[start + i]!);
        this.handles.push(hd);
      });
    }
  }

  /** Segment k's handles: its points, Hermite tangent tips, and the joint it ends in. */
  private block(s: ChainState, k: number, joined: boolean, th: Theme): PlaneHandle[] {
    const g = s.segments[k]!;
    const n = s.segments.length;
    const end = k === n - 1 ? this.allRefs.length : firstHandleOf(k + 1, joined);
    const out: PlaneHandle[] = [];
    for (let i = firstHandleOf(k, joined); i < end; i++) {
      const ref = this.allRefs[i]!;
      const label = handleLabel(s.basis, ref);
      const position = handlePosition(s.basis, g, ref.row);
      const tangent = s.basis === 'hermite' && ref.row >= 2;
      out.push({
        label,
        position,
        color: ref.joint >= 0 ? JOINT_COLOR : segmentColor(k, th),
        shape: tangent ? 'tangent' : 'point',
        description: tangent
          ? `Tangent ${label} = ${formatPoint(g[ref.row as 0])}, handle`
          : ref.joint >= 0
            ? `Joint ${label} at ${formatPoint(position)}`
            : `${label} at ${formatPoint(position)}`,
      });
    }
    return out;
  }

  /** The segments whose control points reach into the view; dense when there are too many. */
  private segmentsInView(s: ChainState, cam: Camera | undefined): number[] {
    const n = s.segments.length;
    const inView: number[] = [];
    this.dense = false;
    if (!cam) {
      if (n <= MAX_EDITABLE_SEGMENTS) for (let k = 0; k < n; k++) inView.push(k);
      else this.dense = true;
      return inView;
    }
    const [left, top] = screenToWorld(cam, 0, 0);
    const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
    for (let k = 0; k < n; k++) {
      let minX = Infinity;
      let minY = Infinity;
      let maxX = -Infinity;
      let maxY = -Infinity;
      for (let r = 0; r < 4; r++) {
        const p = handlePosition(s.basis, s.segments[k]!, r);
        minX = Math.min(minX, p[0]);
        maxX = Math.max(maxX, p[0]);
        minY = Math.min(minY, p[1]);
        maxY = Math.max(maxY, p[1]);
      }
      if (maxX >= left && minX <= right && maxY >= bottom && minY <= top) inView.push(k);
      if (inView.length > MAX_EDITABLE_SEGMENTS) {
        this.dense = true;
        return [];
      }
    }
    return inView;
  }
}
