/**
 * The Hermite geometry a Bezier curve implies, live: R1 = 3(P2 − P1), R4 = 3(P4 − P3)
 * with the numbers of the current points, and the product G_h = M_hb · G_b with
 * M_hb exact from the math core (the slide also calls it M_bh: ERRATA item 3).
 */
import type { GeometryVector } from '../../../math';
import {
  formatDecimal,
  geometryFromMatrix,
  geometryMatrix,
  hermiteFromBezier,
  multiply,
  toNumbers,
} from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import type { BezierColors } from '../../../tex/bezierTex';
import { conversionEquations, tangentTex } from '../../../tex/bezierTex';
import { exactTex, geometryTex } from '../../../tex/curveTex';
import { labelColumnTex } from '../../../tex/names';
import type { CurveFigureState } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import type { Store } from '../../kit/store';
import { factor, op } from '../../parts/matrixFactor';
import { TANGENT_COLORS } from './bezierMarks';

/** Colours of G_h's rows in this scene: P1 and P4 as themselves, R1 like P2, R4 like P3. */
export const HERMITE_ROW_COLORS = [
  GEOMETRY_COLORS[0],
  GEOMETRY_COLORS[3],
  TANGENT_COLORS[0],
  TANGENT_COLORS[1],
] as const;

/** The colours of G_h's rows and of G_b's, as the scene's matrices wear them. */
export const BEZIER_COLORS: BezierColors = {
  hermite: HERMITE_ROW_COLORS,
  bezier: GEOMETRY_COLORS,
};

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

export function createConversionPanel(store: Store<CurveFigureState>): ConversionPanel {
  const disposer = new Disposer();

  const tangentLines = (['R1', 'R4'] as const).map((name) => {
    const el = h('p', { class: 'tangent-line', 'data-tangent': name });
    return { el, live: new LiveTex(el) };
  });

  const gh = factor(
    'Gh',
    '\\mathbf{G}_h',
    labelColumnTex(['P1', 'P4', 'R1', 'R4'], HERMITE_ROW_COLORS),
  );
  const mhb = factor('Mhb', '\\mathbf{M}_{hb}');
  const gb = factor(
    'G',
    '\\mathbf{G}_b',
    labelColumnTex(['P1', 'P2', 'P3', 'P4'], GEOMETRY_COLORS),
  );
  mhb.live.set(exactTex(M_HB, GEOMETRY_COLORS));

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
      h('h2', { class: 'part-title' }),
      'The tangents the points imply, and $\\mathbf{G}_h = \\mathbf{M}_{hb}\\,\\mathbf{G}_b$',
    ),
    tangentLines[0]!.el,
    tangentLines[1]!.el,
    product,
  );
  registerTexSource(element, () => {
    const gb = store.get().geometry;
    return conversionEquations(gb, hermiteGeometryOf(gb), BEZIER_COLORS);
  });

  function update(s: CurveFigureState): void {
    const [p1, p2, p3, p4] = s.geometry;
    const g = hermiteGeometryOf(s.geometry);
    const show = (i: 0 | 1, tex: string, r: readonly number[]): void => {
      const { el, live } = tangentLines[i]!;
      live.set(tex);
      el.dataset.x = formatDecimal(r[0]!);
      el.dataset.y = formatDecimal(r[1]!);
    };
    show(0, tangentTex('R1', p1, p2, g[2], TANGENT_COLORS[0]), g[2]);
    show(1, tangentTex('R4', p3, p4, g[3], TANGENT_COLORS[1]), g[3]);
    gh.live.set(geometryTex(g, HERMITE_ROW_COLORS));
    gb.live.set(geometryTex(s.geometry, GEOMETRY_COLORS));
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
