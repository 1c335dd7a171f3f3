/**
 * The loftsman's bench: the spline as a bent strip of wood (shadow, body, a lit edge and
 * grain), the lead ducks holding it, on request the curvature comb, and the duck the readout
 * describes with the strip's velocity there. Samples live in buffers that grow but are never
 * reallocated per frame, so a drag with 1000 ducks costs one pass over the pieces and no
 * garbage.
 */
import type { Matrix, Vec2 } from '../../math';
import type { Camera } from '../camera';
import { screenX, screenY, worldToScreen } from '../camera';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { drawArrow } from '../shapes';
import { circlePath } from '../marks';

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

/** The ducks' handles and the chosen one's ring: Okabe–Ito blue and vermilion, lighter on dark. */
export function duckColors(th: Theme): { readonly duck: string; readonly chosen: string } {
  return th.dark ? { duck: '#56B4E9', chosen: '#E69F00' } : { duck: '#0072B2', chosen: '#D55E00' };
}

/** Comb hair length in px for a curvature of 1/px: a bend of radius 100 px gets a 30 px hair. */
const COMB_GAIN = 3000;
const COMB_MAX = 130;
/** Up to this many ducks, their lead bodies are drawn (beyond, only the handles show them). */
const DRAWN_DUCKS = 60;

/** Samples of the strip on screen: x, y, the unit normal (the world left normal), curvature. */
class StripSamples {
  xs = new Float64Array(0);
  ys = new Float64Array(0);
  nxs = new Float64Array(0);
  nys = new Float64Array(0);
  /** Curvature in 1/px. */
  ks = new Float64Array(0);
  /** Index of the first sample of each piece (and the total at the end). */
  starts = new Int32Array(0);
  count = 0;

  /** Fills the buffers from the pieces' coefficients (rows a, b, c, d; Horner). */
  sample(cam: Camera, pieces: readonly Matrix[]): number {
    this.count = 0;
    if (pieces.length === 0) return 0;
    this.ensure(this.countSamples(cam.scale, pieces) + 1);
    pieces.forEach((c, p) => this.samplePiece(cam, c, p, p === pieces.length - 1));
    return this.count;
  }

  /**
   * Each piece gets samples by its length on screen — its Bezier control polygon, which is
   * never shorter than the piece — so 1000 tiny pieces cost about as much as ten long ones.
   */
  private countSamples(scale: number, pieces: readonly Matrix[]): number {
    if (this.starts.length < pieces.length + 1) this.starts = new Int32Array(2 * pieces.length + 2);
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
      this.starts[p] = total;
      total += Math.max(1, Math.min(32, Math.ceil((polygon * scale) / 4)));
    });
    this.starts[pieces.length] = total;
    return total;
  }

  /** Piece p's samples; each piece's end is the next one's start, so only the last draws its end. */
  private samplePiece(cam: Camera, c: Matrix, p: number, last: boolean): void {
    const row = (i: number): readonly number[] => c[i] ?? [];
    const [ax, ay] = [row(0)[0] ?? 0, row(0)[1] ?? 0];
    const [bx, by] = [row(1)[0] ?? 0, row(1)[1] ?? 0];
    const [cx, cy] = [row(2)[0] ?? 0, row(2)[1] ?? 0];
    const [dx, dy] = [row(3)[0] ?? 0, row(3)[1] ?? 0];
    const steps = this.starts[p + 1]! - this.starts[p]!;
    for (let j = 0; j <= (last ? steps : steps - 1); j++) {
      const t = j / steps;
      const k = this.count++;
      this.xs[k] = screenX(cam, ((ax * t + bx) * t + cx) * t + dx);
      this.ys[k] = screenY(cam, ((ay * t + by) * t + cy) * t + dy);
      const vx = (3 * ax * t + 2 * bx) * t + cx;
      const vy = (3 * ay * t + 2 * by) * t + cy;
      const speed = Math.hypot(vx, vy);
      if (speed > 1e-12) {
        // World left normal (-vy, vx) with y flipped for the screen.
        this.nxs[k] = -vy / speed;
        this.nys[k] = -vx / speed;
        const curl = vx * (6 * ay * t + 2 * by) - vy * (6 * ax * t + 2 * bx);
        this.ks[k] = curl / (speed * speed * speed) / cam.scale;
      } else {
        this.nxs[k] = k > 0 ? this.nxs[k - 1]! : 0;
        this.nys[k] = k > 0 ? this.nys[k - 1]! : 1;
        this.ks[k] = 0;
      }
    }
  }

  private ensure(n: number): void {
    if (this.xs.length >= n) return;
    const size = Math.max(n, this.xs.length * 2);
    this.xs = new Float64Array(size);
    this.ys = new Float64Array(size);
    this.nxs = new Float64Array(size);
    this.nys = new Float64Array(size);
    this.ks = new Float64Array(size);
  }

  /** The polyline offset by `offset` px along the normal (and shifted by dx, dy). */
  offsetPath(pen: Pen, offset: number, dx = 0, dy = 0): void {
    pen.beginPath();
    for (let i = 0; i < this.count; i++) {
      const x = this.xs[i]! + this.nxs[i]! * offset + dx;
      const y = this.ys[i]! + this.nys[i]! * offset + dy;
      if (i === 0) pen.moveTo(x, y);
      else pen.lineTo(x, y);
    }
  }
}

export interface StripPainter {
  /** The ducks' bodies, the comb (when `comb`), then the strip through the pieces. */
  draw(
    pen: Pen,
    cam: Camera,
    th: Theme,
    pieces: readonly Matrix[],
    ducks: readonly Vec2[],
    comb: boolean,
  ): void;
}

/** A painter with buffers of its own, kept from frame to frame. */
export function createStripPainter(): StripPainter {
  const strip = new StripSamples();
  return {
    draw(pen, cam, th, pieces, ducks, comb) {
      const k = th.strokeScale;
      const count = strip.sample(cam, pieces);
      const w = 9 * k;
      // The ducks' bodies go under the strip; their contact points are the plane's handles.
      if (ducks.length <= DRAWN_DUCKS) drawDucks(pen, cam, k, strip, pieces.length, ducks);
      if (count < 2) return;
      if (comb) drawComb(pen, strip, k, w / 2 + k);
      drawWood(pen, strip, k, w);
    },
  };
}

function drawDucks(
  pen: Pen,
  cam: Camera,
  k: number,
  strip: StripSamples,
  pieces: number,
  ducks: readonly Vec2[],
): void {
  const count = strip.count;
  ducks.forEach((d, i) => {
    // The strip's normal at duck i: the sample where piece i starts.
    const s = Math.min(count - 1, strip.starts[Math.min(i, pieces)] ?? 0);
    const nx = count > 0 ? strip.nxs[s]! : 0;
    const ny = count > 0 ? strip.nys[s]! : 1;
    drawDuck(pen, worldToScreen(cam, d[0], d[1]), nx, ny, k);
  });
}

/** Shadow on the bench, the strip's body with darker edges, a lit edge and two lines of grain. */
function drawWood(pen: Pen, strip: StripSamples, k: number, w: number): void {
  pen.save();
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  pen.strokeStyle = WOOD.shadow;
  pen.lineWidth = w + 2 * k;
  strip.offsetPath(pen, 0, 2.5 * k, 3.5 * k);
  pen.stroke();
  pen.strokeStyle = WOOD.edge;
  pen.lineWidth = w + 2 * k;
  strip.offsetPath(pen, 0);
  pen.stroke();
  pen.strokeStyle = WOOD.body;
  pen.lineWidth = w;
  strip.offsetPath(pen, 0);
  pen.stroke();
  pen.strokeStyle = WOOD.light;
  pen.lineWidth = 2 * k;
  pen.globalAlpha = 0.85;
  strip.offsetPath(pen, w * 0.3);
  pen.stroke();
  pen.strokeStyle = WOOD.grain;
  pen.lineWidth = 0.9 * k;
  pen.globalAlpha = 0.6;
  pen.setLineDash([26 * k, 7 * k, 44 * k, 5 * k]);
  strip.offsetPath(pen, -w * 0.08);
  pen.stroke();
  pen.setLineDash([38 * k, 9 * k, 17 * k, 6 * k]);
  strip.offsetPath(pen, -w * 0.3);
  pen.stroke();
  pen.restore();
}

/** Hairs stand outside the bend, from the strip's outer edge, so the wood hides none of them. */
function drawComb(pen: Pen, strip: StripSamples, k: number, halfWidth: number): void {
  const { xs, ys, nxs, nys, ks, count } = strip;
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

/** An ellipse with semi-axes sa along (tx, ty) and sb along (ux, uy), as a closed polyline. */
function ellipsePath(pen: Pen, c: Vec2, sa: number, sb: number, u: Vec2, tan: Vec2): void {
  pen.beginPath();
  for (let i = 0; i <= 24; i++) {
    const th = (i / 24) * Math.PI * 2;
    const ex = Math.cos(th) * sa;
    const ey = Math.sin(th) * sb;
    const x = c[0] + tan[0] * ex + u[0] * ey;
    const y = c[1] + tan[1] * ex + u[1] * ey;
    if (i === 0) pen.moveTo(x, y);
    else pen.lineTo(x, y);
  }
  pen.closePath();
}

/** A lead weight beside the strip, its hooked neck pressing the strip at the duck's point. */
function drawDuck(pen: Pen, at: Vec2, nx: number, ny: number, k: number): void {
  // The body sits on the lower side of the strip, where a loftsman's duck rests on the table.
  const side = ny >= 0 ? 1 : -1;
  const u: Vec2 = [nx * side, ny * side];
  const tan: Vec2 = [-u[1], u[0]];
  const body: Vec2 = [at[0] + u[0] * 24 * k, at[1] + u[1] * 24 * k];
  const ra = 15 * k;
  const rb = 8.5 * k;
  pen.save();
  pen.fillStyle = WOOD.shadow;
  ellipsePath(pen, [body[0] + 2 * k, body[1] + 3 * k], ra, rb, u, tan);
  pen.fill();
  // Neck: from the body's top to the hook at the strip.
  pen.strokeStyle = LEAD.dark;
  pen.lineCap = 'round';
  pen.lineWidth = 4.5 * k;
  pen.beginPath();
  pen.moveTo(body[0] - tan[0] * 6 * k, body[1] - tan[1] * 6 * k);
  pen.lineTo(at[0] + u[0] * 5 * k - tan[0] * 2 * k, at[1] + u[1] * 5 * k - tan[1] * 2 * k);
  pen.stroke();
  pen.fillStyle = LEAD.body;
  ellipsePath(pen, body, ra, rb, u, tan);
  pen.fill();
  pen.strokeStyle = LEAD.dark;
  pen.lineWidth = 1.2 * k;
  pen.stroke();
  // A highlight along the lead's back.
  pen.fillStyle = LEAD.light;
  pen.globalAlpha = 0.55;
  const back: Vec2 = [
    body[0] - tan[0] * 3 * k - u[0] * 2.5 * k,
    body[1] - tan[1] * 3 * k - u[1] * 2.5 * k,
  ];
  ellipsePath(pen, back, ra * 0.5, rb * 0.3, u, tan);
  pen.fill();
  pen.restore();
}

/**
 * The duck the readout describes: a ring round it, and the strip's velocity there (a third of
 * it, as the curve view draws R) over a halo that keeps it readable along the wood.
 */
export function drawChosenDuck(
  pen: Pen,
  cam: Camera,
  th: Theme,
  duck: Vec2,
  velocity: Vec2 | undefined,
): void {
  const k = th.strokeScale;
  const at = worldToScreen(cam, duck[0], duck[1]);
  pen.save();
  pen.strokeStyle = duckColors(th).chosen;
  pen.lineWidth = 2.5 * k;
  circlePath(pen, at[0], at[1], 13 * Math.sqrt(k) + 3);
  pen.stroke();
  pen.restore();
  if (!velocity) return;
  const tip = worldToScreen(cam, duck[0] + velocity[0] / 3, duck[1] + velocity[1] / 3);
  drawArrow(pen, at, tip, th.background, 5 * k);
  drawArrow(pen, at, tip, th.velocity, 2.5 * k);
}
