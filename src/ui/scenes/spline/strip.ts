/**
 * Drawing the loftsman's bench: the spline as a bent strip of wood (shadow, body, a lit
 * edge and grain), the lead ducks holding it, and on request the curvature comb.
 * Samples live in buffers that grow but are never reallocated per frame, so a drag
 * with 1000 ducks costs one pass over the pieces and no garbage.
 */
import type { Matrix, Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import { worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';

/** Wood and lead, in light and dark schemes alike: the strip is a physical thing. */
const WOOD = {
  shadow: 'rgba(45, 28, 10, 0.22)',
  body: '#a8713a',
  edge: '#6d431c',
  light: '#e2b477',
  grain: '#7c4f24',
};
const LEAD = { body: '#4b525c', light: '#8d96a2', dark: '#2c3138' };
export const COMB_COLOR = '#009E73';

/** Comb hair length in px for a curvature of 1/px: a bend of radius 100 px gets a 30 px hair. */
const COMB_GAIN = 3000;
const COMB_MAX = 130;

export interface StripPainter {
  draw(
    pen: Pen,
    cam: Camera,
    th: Theme,
    pieces: readonly Matrix[],
    ducks: readonly Vec2[],
    comb: boolean,
  ): void;
}

export function createStripPainter(): StripPainter {
  // Per sample: screen x, y, unit screen normal nx, ny (the world left normal), curvature in 1/px.
  let xs = new Float64Array(0);
  let ys = new Float64Array(0);
  let nxs = new Float64Array(0);
  let nys = new Float64Array(0);
  let ks = new Float64Array(0);
  /** Index of the first sample of each piece (and the total at the end). */
  let starts = new Int32Array(0);

  function ensure(n: number): void {
    if (xs.length >= n) return;
    const size = Math.max(n, xs.length * 2);
    xs = new Float64Array(size);
    ys = new Float64Array(size);
    nxs = new Float64Array(size);
    nys = new Float64Array(size);
    ks = new Float64Array(size);
  }

  /**
   * Fills the buffers from the pieces' coefficients (rows a, b, c, d; Horner). Each piece gets
   * samples by its length on screen — its Bezier control polygon, which is never shorter than
   * the piece — so 1000 tiny pieces cost about as much as ten long ones.
   */
  function sample(cam: Camera, pieces: readonly Matrix[]): number {
    const { scale } = cam;
    if (starts.length < pieces.length + 1) starts = new Int32Array(2 * pieces.length + 2);
    let total = 0;
    pieces.forEach((c, p) => {
      const [a, b, cc] = c as readonly [readonly number[], readonly number[], readonly number[]];
      // Control points B0 = d, B1 = d + c/3, B2 = Q(1) - Q'(1)/3, B3 = Q(1), as offsets from d.
      const b1x = (cc[0] ?? 0) / 3;
      const b1y = (cc[1] ?? 0) / 3;
      const b3x = (a[0] ?? 0) + (b[0] ?? 0) + (cc[0] ?? 0);
      const b3y = (a[1] ?? 0) + (b[1] ?? 0) + (cc[1] ?? 0);
      const b2x = b3x - (3 * (a[0] ?? 0) + 2 * (b[0] ?? 0) + (cc[0] ?? 0)) / 3;
      const b2y = b3y - (3 * (a[1] ?? 0) + 2 * (b[1] ?? 0) + (cc[1] ?? 0)) / 3;
      const polygon =
        Math.hypot(b1x, b1y) + Math.hypot(b2x - b1x, b2y - b1y) + Math.hypot(b3x - b2x, b3y - b2y);
      starts[p] = total;
      total += Math.max(1, Math.min(32, Math.ceil((polygon * scale) / 4)));
    });
    starts[pieces.length] = total;
    ensure(total + 1);
    const ox = cam.width / 2 - cam.centerX * scale;
    const oy = cam.height / 2 + cam.centerY * scale;
    let k = 0;
    pieces.forEach((c, p) => {
      const [a, b, cc, d] = c as readonly [
        readonly number[],
        readonly number[],
        readonly number[],
        readonly number[],
      ];
      const ax = a[0] ?? 0;
      const ay = a[1] ?? 0;
      const bx = b[0] ?? 0;
      const by = b[1] ?? 0;
      const cx = cc[0] ?? 0;
      const cy = cc[1] ?? 0;
      const dx = d[0] ?? 0;
      const dy = d[1] ?? 0;
      const steps = starts[p + 1]! - starts[p]!;
      // Each piece's end is the next one's start; only the last piece draws its end.
      const last = p === pieces.length - 1 ? steps : steps - 1;
      for (let j = 0; j <= last; j++) {
        const t = j / steps;
        const x = ((ax * t + bx) * t + cx) * t + dx;
        const y = ((ay * t + by) * t + cy) * t + dy;
        const vx = (3 * ax * t + 2 * bx) * t + cx;
        const vy = (3 * ay * t + 2 * by) * t + cy;
        const accX = 6 * ax * t + 2 * bx;
        const accY = 6 * ay * t + 2 * by;
        const speed = Math.hypot(vx, vy);
        xs[k] = ox + x * scale;
        ys[k] = oy - y * scale;
        if (speed > 1e-12) {
          // World left normal (-vy, vx) with y flipped for the screen.
          nxs[k] = -vy / speed;
          nys[k] = -vx / speed;
          ks[k] = (vx * accY - vy * accX) / (speed * speed * speed) / scale;
        } else {
          nxs[k] = k > 0 ? nxs[k - 1]! : 0;
          nys[k] = k > 0 ? nys[k - 1]! : 1;
          ks[k] = 0;
        }
        k++;
      }
    });
    return k;
  }

  /** The polyline offset by `offset` px along the normal. */
  function offsetPath(pen: Pen, count: number, offset: number, dx = 0, dy = 0): void {
    pen.beginPath();
    for (let i = 0; i < count; i++) {
      const x = xs[i]! + nxs[i]! * offset + dx;
      const y = ys[i]! + nys[i]! * offset + dy;
      if (i === 0) pen.moveTo(x, y);
      else pen.lineTo(x, y);
    }
  }

  function drawComb(pen: Pen, count: number, k: number, halfWidth: number): void {
    // Hairs stand outside the bend, from the strip's outer edge, so the wood hides none of them.
    const hair = (i: number): number =>
      Math.max(-COMB_MAX, Math.min(COMB_MAX, ks[i]! * COMB_GAIN)) * k;
    const base = (i: number): number => (ks[i]! > 0 ? halfWidth : ks[i]! < 0 ? -halfWidth : 0);
    pen.save();
    pen.strokeStyle = COMB_COLOR;
    pen.lineWidth = 1 * k;
    pen.globalAlpha = 0.75;
    pen.beginPath();
    const every = Math.max(1, Math.round(count / 400));
    for (let i = 0; i < count; i += every) {
      const from = base(i);
      const to = from + hair(i);
      pen.moveTo(xs[i]! - nxs[i]! * from, ys[i]! - nys[i]! * from);
      pen.lineTo(xs[i]! - nxs[i]! * to, ys[i]! - nys[i]! * to);
    }
    pen.stroke();
    pen.globalAlpha = 1;
    pen.lineWidth = 2 * k;
    pen.beginPath();
    for (let i = 0; i < count; i++) {
      const to = base(i) + hair(i);
      const x = xs[i]! - nxs[i]! * to;
      const y = ys[i]! - nys[i]! * to;
      if (i === 0) pen.moveTo(x, y);
      else pen.lineTo(x, y);
    }
    pen.stroke();
    pen.restore();
  }

  /** A lead weight beside the strip, its hooked neck pressing the strip at the duck's point. */
  function drawDuck(pen: Pen, at: Vec2, nx: number, ny: number, k: number): void {
    // The body sits on the lower side of the strip, where a loftsman's duck rests on the table.
    const side = ny >= 0 ? 1 : -1;
    const ux = nx * side;
    const uy = ny * side;
    const tx = -uy;
    const ty = ux;
    const bx = at[0] + ux * 24 * k;
    const by = at[1] + uy * 24 * k;
    const ra = 15 * k;
    const rb = 8.5 * k;
    const ellipse = (cx: number, cy: number, sa: number, sb: number): void => {
      pen.beginPath();
      for (let i = 0; i <= 24; i++) {
        const th = (i / 24) * Math.PI * 2;
        const ex = Math.cos(th) * sa;
        const ey = Math.sin(th) * sb;
        const x = cx + tx * ex + ux * ey;
        const y = cy + ty * ex + uy * ey;
        if (i === 0) pen.moveTo(x, y);
        else pen.lineTo(x, y);
      }
      pen.closePath();
    };
    pen.save();
    pen.fillStyle = WOOD.shadow;
    ellipse(bx + 2 * k, by + 3 * k, ra, rb);
    pen.fill();
    // Neck: from the body's top to the hook at the strip.
    pen.strokeStyle = LEAD.dark;
    pen.lineCap = 'round';
    pen.lineWidth = 4.5 * k;
    pen.beginPath();
    pen.moveTo(bx - tx * 6 * k, by - ty * 6 * k);
    pen.lineTo(at[0] + ux * 5 * k - tx * 2 * k, at[1] + uy * 5 * k - ty * 2 * k);
    pen.stroke();
    pen.fillStyle = LEAD.body;
    ellipse(bx, by, ra, rb);
    pen.fill();
    pen.strokeStyle = LEAD.dark;
    pen.lineWidth = 1.2 * k;
    pen.stroke();
    // A highlight along the lead's back.
    pen.fillStyle = LEAD.light;
    pen.globalAlpha = 0.55;
    ellipse(bx - tx * 3 * k - ux * 2.5 * k, by - ty * 3 * k - uy * 2.5 * k, ra * 0.5, rb * 0.3);
    pen.fill();
    pen.restore();
  }

  return {
    draw(pen, cam, th, pieces, ducks, comb) {
      const k = th.strokeScale;
      const count = pieces.length > 0 ? sample(cam, pieces) : 0;
      const w = 9 * k;
      if (ducks.length <= 60) {
        // The ducks' bodies go under the strip; their contact points are the plane's handles.
        ducks.forEach((d, i) => {
          const at = worldToScreen(cam, d[0], d[1]);
          // The strip's normal at duck i: the sample where piece i starts.
          const s = Math.min(count - 1, starts[Math.min(i, pieces.length)] ?? 0);
          const nx = count > 0 ? nxs[s]! : 0;
          const ny = count > 0 ? nys[s]! : 1;
          drawDuck(pen, at, nx, ny, k);
        });
      }
      if (count < 2) return;
      if (comb) drawComb(pen, count, k, w / 2 + k);
      pen.save();
      pen.lineJoin = 'round';
      pen.lineCap = 'round';
      // Shadow on the bench, then the strip's body with darker edges.
      pen.strokeStyle = WOOD.shadow;
      pen.lineWidth = w + 2 * k;
      offsetPath(pen, count, 0, 2.5 * k, 3.5 * k);
      pen.stroke();
      pen.strokeStyle = WOOD.edge;
      pen.lineWidth = w + 2 * k;
      offsetPath(pen, count, 0);
      pen.stroke();
      pen.strokeStyle = WOOD.body;
      pen.lineWidth = w;
      offsetPath(pen, count, 0);
      pen.stroke();
      // The lit upper edge and two lines of grain running along the strip.
      pen.strokeStyle = WOOD.light;
      pen.lineWidth = 2 * k;
      pen.globalAlpha = 0.85;
      offsetPath(pen, count, w * 0.3);
      pen.stroke();
      pen.strokeStyle = WOOD.grain;
      pen.lineWidth = 0.9 * k;
      pen.globalAlpha = 0.6;
      pen.setLineDash([26 * k, 7 * k, 44 * k, 5 * k]);
      offsetPath(pen, count, -w * 0.08);
      pen.stroke();
      pen.setLineDash([38 * k, 9 * k, 17 * k, 6 * k]);
      offsetPath(pen, count, -w * 0.3);
      pen.stroke();
      pen.restore();
    },
  };
}
