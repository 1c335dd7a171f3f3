/**
 * Small honest previews for the table of contents, each drawn from the math
 * core in the manner of its scene (not screenshots, so they never go stale).
 * Each is drawn in a `w` × `h` box of CSS px; the page scales the canvas for its pixel ratio.
 */
import type { Vec2 } from '../math';
import {
  basis,
  bernstein,
  blendingValues,
  coefficients,
  constraintMatrix,
  deCasteljau,
  evaluate,
  geometryMatrix,
  hermiteConstraints,
  naturalSpline,
  sampleCurve,
} from '../math';
import { GEOMETRY_COLORS } from './palette';
import type { Pen } from './pen';
import { pathThrough } from './shapes';
import { circlePath } from './marks';

const INK = '#1c2330';
const FAINT = '#b7bec9';

type Draw = (pen: Pen, w: number, h: number) => void;

/** Maps the unit box [0,1]² (y up) into the preview with a margin. */
const box =
  (w: number, h: number, m = 14) =>
  (x: number, y: number): Vec2 => [m + x * (w - 2 * m), h - m - y * (h - 2 * m)];

function polyline(
  pen: Pen,
  pts: readonly Vec2[],
  color: string,
  width: number,
  dash: number[] = [],
): void {
  pen.save();
  pen.strokeStyle = color;
  pen.lineWidth = width;
  pen.setLineDash(dash);
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  pathThrough(pen, pts);
  pen.stroke();
  pen.restore();
}

function dot(pen: Pen, [x, y]: Vec2, color: string, r = 4): void {
  pen.fillStyle = color;
  circlePath(pen, x, y, r);
  pen.fill();
}

/** The samples of a cubic in the given basis, mapped through `to`. */
function cubic(
  id: Parameters<typeof basis>[0],
  g: readonly Vec2[],
  to: (x: number, y: number) => Vec2,
): Vec2[] {
  const c = coefficients(basis(id).matrix, geometryMatrix(g as [Vec2, Vec2, Vec2, Vec2]));
  const s = sampleCurve(c, new Float64Array(122));
  const out: Vec2[] = [];
  for (let i = 0; i < s.length; i += 2) out.push(to(s[i]!, s[i + 1]!));
  return out;
}

const BEZ: readonly Vec2[] = [
  [0, 0.05],
  [0.2, 0.95],
  [0.8, 1],
  [1, 0.15],
];

const DRAW: Record<string, Draw> = {
  spline(pen, w, h) {
    const to = box(w, h);
    const ducks: Vec2[] = [
      [0, 0.3],
      [0.25, 0.75],
      [0.5, 0.45],
      [0.75, 0.8],
      [1, 0.35],
    ];
    const pts: Vec2[] = [];
    for (const c of naturalSpline(ducks))
      for (let i = 0; i <= 20; i++) pts.push(to(...(evaluate(c, i / 20) as [number, number])));
    polyline(pen, pts, '#8a5a2b', 5);
    ducks.forEach((d) => dot(pen, to(...d), INK, 5));
  },
  representations(pen, w, h) {
    const to = box(w, h, 18);
    const pts: Vec2[] = [];
    for (let i = 0; i <= 80; i++) {
      const u = (i / 80) * Math.PI * 2;
      pts.push(to(0.5 + 0.32 * Math.cos(u), 0.5 + 0.42 * Math.sin(u)));
    }
    polyline(pen, pts, INK, 2.5);
    polyline(pen, [to(0.62, -0.05), to(0.62, 1.05)], GEOMETRY_COLORS[1], 2, [4, 4]);
    dot(pen, to(0.5 + 0.32 * Math.cos(1), 0.5 + 0.42 * Math.sin(1)), GEOMETRY_COLORS[0], 5);
  },
  cubic(pen, w, h) {
    const to = box(w, h);
    polyline(pen, cubic('bezier', BEZ, to), INK, 3);
    polyline(pen, [to(0.3, 0.62), to(0.55, 0.9)], '#7a2e8e', 2.5, [5, 3]);
    dot(pen, to(0.3, 0.62), INK, 4);
  },
  constraints(pen, w, h) {
    // The Hermite constraint matrix A, as the scene derives it.
    const rows = constraintMatrix(hermiteConstraints);
    pen.font = '600 15px system-ui, sans-serif';
    pen.textAlign = 'center';
    pen.textBaseline = 'middle';
    rows.forEach((r, i) =>
      r.forEach((v, j) => {
        pen.fillStyle = GEOMETRY_COLORS[i] ?? INK;
        pen.fillText(String(v), w / 2 - 60 + j * 40, 22 + i * 25);
      }),
    );
    polyline(
      pen,
      [
        [w / 2 - 80, 10],
        [w / 2 - 86, 10],
        [w / 2 - 86, h - 10],
        [w / 2 - 80, h - 10],
      ],
      INK,
      2,
    );
    polyline(
      pen,
      [
        [w / 2 + 80, 10],
        [w / 2 + 86, 10],
        [w / 2 + 86, h - 10],
        [w / 2 + 80, h - 10],
      ],
      INK,
      2,
    );
  },
  hermite(pen, w, h) {
    const to = box(w, h);
    polyline(pen, cubic('bezier', BEZ, to), INK, 3);
    polyline(pen, [to(...BEZ[0]!), to(...BEZ[1]!)], GEOMETRY_COLORS[2], 2.5);
    polyline(pen, [to(...BEZ[2]!), to(...BEZ[3]!)], GEOMETRY_COLORS[3], 2.5);
    dot(pen, to(...BEZ[0]!), GEOMETRY_COLORS[0], 5);
    dot(pen, to(...BEZ[3]!), GEOMETRY_COLORS[1], 5);
  },
  blending(pen, w, h) {
    const to = box(w, h);
    const m = basis('hermite').matrix;
    for (let j = 0; j < 4; j++) {
      const pts: Vec2[] = [];
      for (let i = 0; i <= 60; i++)
        pts.push(to(i / 60, 0.15 + 0.8 * (blendingValues(m, i / 60)[j] ?? 0)));
      polyline(pen, pts, GEOMETRY_COLORS[j] ?? INK, 2.5, j === 1 ? [6, 4] : j === 2 ? [2, 3] : []);
    }
  },
  continuity(pen, w, h) {
    const to = box(w, h);
    const a: Vec2[] = [
      [0, 0.2],
      [0.15, 0.9],
      [0.35, 0.9],
      [0.5, 0.5],
    ];
    const b: Vec2[] = [
      [0.5, 0.5],
      [0.65, 0.1],
      [0.85, 0.1],
      [1, 0.8],
    ];
    polyline(pen, cubic('bezier', a, to), GEOMETRY_COLORS[0], 3);
    polyline(pen, cubic('bezier', b, to), GEOMETRY_COLORS[1], 3, [7, 4]);
    polyline(pen, [to(...a[2]!), to(...b[1]!)], FAINT, 1.5);
    dot(pen, to(0.5, 0.5), INK, 5);
  },
  bezier(pen, w, h) {
    bezierFigure(pen, box(w, h), deCasteljau(BEZ, 0.4).slice(1, -1));
  },
  bernstein(pen, w, h) {
    const to = box(w, h);
    const n = 5;
    for (let i = 0; i <= n; i++) {
      const pts: Vec2[] = [];
      for (let k = 0; k <= 60; k++) pts.push(to(k / 60, bernstein(n, i, k / 60)));
      polyline(pen, pts, GEOMETRY_COLORS[i % 4] ?? INK, 2);
    }
  },
  summary(pen, w, h) {
    for (let i = 0; i < 5; i++) {
      dot(pen, [24, 22 + i * 19], GEOMETRY_COLORS[i % 4] ?? INK, 3.5);
      polyline(
        pen,
        [
          [36, 22 + i * 19],
          [w - 30 - (i % 3) * 30, 22 + i * 19],
        ],
        FAINT,
        5,
      );
    }
    void h;
  },
  lab(pen, w, h) {
    bezierFigure(pen, box(w, h), []);
  },
};

/** The Bezier curve BEZ with its dashed control polygon and points, and de Casteljau's levels. */
function bezierFigure(
  pen: Pen,
  to: (x: number, y: number) => Vec2,
  levels: readonly (readonly Vec2[])[],
): void {
  polyline(
    pen,
    BEZ.map((p) => to(...p)),
    FAINT,
    1.5,
    [5, 4],
  );
  levels.forEach((lvl, i) =>
    polyline(
      pen,
      lvl.map((p) => to(...p)),
      GEOMETRY_COLORS[i + 2] ?? INK,
      1.5,
    ),
  );
  polyline(pen, cubic('bezier', BEZ, to), INK, 3);
  BEZ.forEach((p, i) => dot(pen, to(...p), GEOMETRY_COLORS[i] ?? INK, levels.length ? 4.5 : 5));
}

export const hasPreview = (id: string): boolean => Object.hasOwn(DRAW, id);

/** Draws scene `id`'s preview (nothing for a scene without one). */
export function drawPreview(pen: Pen, id: string, w: number, h: number): void {
  if (hasPreview(id)) DRAW[id]!(pen, w, h);
}
