/**
 * The Hermite geometry a Bezier curve implies, live: R1 = 3(P2 − P1), R4 = 3(P4 − P3)
 * with the numbers of the current points, and the product G_h = M_hb · G_b with
 * M_hb exact from the math core (the slide also calls it M_bh: ERRATA item 3).
 */
import type { GeometryVector, Vec2 } from '../../../math';
import {
  formatDecimal,
  geometryFromMatrix,
  geometryMatrix,
  hermiteFromBezier,
  multiply,
  toNumbers,
} from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { decimalCells, exactCells } from '../../../tex/curveTex';
import type { TexEquation } from '../../../tex/latex';
import { bold } from '../../../tex/latex';
import { bmatrix, colorTex } from '../../../tex/matrixTex';
import type { CurveFigureState } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import type { Store } from '../../kit/store';
import { TANGENT_COLORS } from './bezierMarks';
import { factor, op, rowLabels } from './factors';

/** Colours of G_h's rows in this scene: P1 and P4 as themselves, R1 like P2, R4 like P3. */
export const HERMITE_ROW_COLORS = [
  GEOMETRY_COLORS[0],
  GEOMETRY_COLORS[3],
  TANGENT_COLORS[0],
  TANGENT_COLORS[1],
] as const;

export interface ConversionPanel {
  readonly element: HTMLElement;
  destroy(): void;
}

const M_HB = hermiteFromBezier();
const M_HB_NUMBERS = toNumbers(M_HB);

/** G_h = M_hb · G_b, computed as the product the panel shows. */
export function hermiteGeometryOf(gb: GeometryVector): GeometryVector {
  return geometryFromMatrix(multiply(M_HB_NUMBERS, geometryMatrix(gb)));
}

/** G_h = M_hb · G_b for the TeX export, from the state, coloured as the panel is. */
export function conversionEquations(s: CurveFigureState): TexEquation[] {
  const [gh, mhb, gb] = [bold('G', 'h'), bold('M', 'hb'), bold('G', 'b')];
  const g = hermiteGeometryOf(s.geometry);
  return [
    {
      symbol: gh,
      relation: `${mhb}${gb}`,
      tex: bmatrix(decimalCells(geometryMatrix(g)), { rowColors: HERMITE_ROW_COLORS }),
    },
    { symbol: mhb, tex: bmatrix(exactCells(M_HB), { columnColors: GEOMETRY_COLORS }) },
    {
      symbol: gb,
      tex: bmatrix(decimalCells(geometryMatrix(s.geometry)), { rowColors: GEOMETRY_COLORS }),
    },
  ];
}

const vecTex = (p: Vec2): string => `(${formatDecimal(p[0])},\\, ${formatDecimal(p[1])})`;

export function createConversionPanel(store: Store<CurveFigureState>): ConversionPanel {
  const disposer = new Disposer();

  const tangentLines = (['R1', 'R4'] as const).map((name) => {
    const el = h('p', { class: 'tangent-line', 'data-tangent': name });
    return { el, live: new LiveTex(el) };
  });

  const gh = factor('Gh', '\\mathbf{G}_h', rowLabels(['P1', 'P4', 'R1', 'R4'], HERMITE_ROW_COLORS));
  const mhb = factor('Mhb', '\\mathbf{M}_{hb}');
  const gb = factor('G', '\\mathbf{G}_b', rowLabels(['P1', 'P2', 'P3', 'P4']));
  mhb.live.set(bmatrix(exactCells(M_HB), { columnColors: GEOMETRY_COLORS }));

  const product = h(
    'div',
    {
      class: 'matrix-row conversion-product',
      'data-product': 'hermite-from-bezier',
      role: 'group',
      'aria-label': 'G_h = M_hb · G_b',
    },
    h('span', { class: 'matrix-group' }, op('\\mathbf{G}_h ='), gh.box),
    h('span', { class: 'matrix-group' }, op('='), mhb.box, gb.box),
  );

  const element = h(
    'section',
    { class: 'part conversion-panel', 'aria-label': 'Hermite geometry from the Bezier points' },
    appendTexText(
      h('h3', { class: 'part-title' }),
      'The tangents the points imply, and $\\mathbf{G}_h = \\mathbf{M}_{hb}\\,\\mathbf{G}_b$',
    ),
    tangentLines[0]!.el,
    tangentLines[1]!.el,
    product,
  );
  registerTexSource(element, () => conversionEquations(store.get()));

  function update(s: CurveFigureState): void {
    const [p1, p2, p3, p4] = s.geometry;
    const g = hermiteGeometryOf(s.geometry);
    const r1 = g[2];
    const r4 = g[3];
    const line = (
      i: 0 | 1,
      name: string,
      tex: string,
      a: Vec2,
      b: Vec2,
      r: Vec2,
      color: string,
    ): void => {
      const { el, live } = tangentLines[i]!;
      live.set(
        `${colorTex(`\\mathbf{${name[0]}}_{${name[1]}}`, color)} = ${tex} = 3\\,\\bigl(${vecTex(b)} - ${vecTex(a)}\\bigr) = ${colorTex(vecTex(r), color)}`,
      );
      el.dataset.x = formatDecimal(r[0]);
      el.dataset.y = formatDecimal(r[1]);
    };
    line(0, 'R1', '3(\\mathbf{P}_2 - \\mathbf{P}_1)', p1, p2, r1, TANGENT_COLORS[0]);
    line(1, 'R4', '3(\\mathbf{P}_4 - \\mathbf{P}_3)', p3, p4, r4, TANGENT_COLORS[1]);
    gh.live.set(bmatrix(decimalCells(geometryMatrix(g)), { rowColors: HERMITE_ROW_COLORS }));
    gb.live.set(bmatrix(decimalCells(geometryMatrix(s.geometry)), { rowColors: GEOMETRY_COLORS }));
  }

  update(store.get());
  disposer.add(
    store.subscribe((s, prev) => (s.geometry !== prev.geometry ? update(s) : undefined)),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
