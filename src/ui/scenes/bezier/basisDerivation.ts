/**
 * M_b derived, as the lecture does it: substitute G_h = M_hb · G_b into
 * Q(t) = T · M_h · G_h and regroup, so M_b = M_h · M_hb — every factor exact,
 * the product computed by the math core (multiplyExact), never typed in.
 */
import { hermiteBasis, hermiteFromBezier, multiplyExact } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { exactCells } from '../../../tex/curveTex';
import { bold } from '../../../tex/latex';
import { bmatrix } from '../../../tex/matrixTex';
import { h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import { HERMITE_ROW_COLORS } from './conversionPanel';
import { factor, op } from './factors';

export function createBasisDerivation(): HTMLElement {
  const mh = hermiteBasis();
  const mhb = hermiteFromBezier();
  const mb = multiplyExact(mh, mhb);

  const steps = h('p', { class: 'derivation-steps' });
  renderTex(
    steps,
    '\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_h\\,\\mathbf{G}_h' +
      ' = \\mathbf{T}\\,\\mathbf{M}_h\\,(\\mathbf{M}_{hb}\\,\\mathbf{G}_b)' +
      ' = \\mathbf{T}\\,(\\mathbf{M}_h\\,\\mathbf{M}_{hb})\\,\\mathbf{G}_b' +
      ' = \\mathbf{T}\\,\\mathbf{M}_b\\,\\mathbf{G}_b',
  );

  // A column of a factor wears the colour of the geometry row it multiplies.
  const tex = {
    mh: bmatrix(exactCells(mh), { columnColors: HERMITE_ROW_COLORS }),
    mhb: bmatrix(exactCells(mhb), { columnColors: GEOMETRY_COLORS }),
    mb: bmatrix(exactCells(mb), { columnColors: GEOMETRY_COLORS }),
  };
  const fMh = factor('Mh', '\\mathbf{M}_h');
  fMh.live.set(tex.mh);
  const fMhb = factor('Mhb', '\\mathbf{M}_{hb}');
  fMhb.live.set(tex.mhb);
  const fMb = factor('M', '\\mathbf{M}_b');
  fMb.live.set(tex.mb);

  const element = h(
    'section',
    { class: 'part basis-derivation', 'aria-label': 'The Bezier basis matrix, derived' },
    appendTexText(
      h('h3', { class: 'part-title' }),
      'The Bezier basis matrix, derived: $\\mathbf{M}_b = \\mathbf{M}_h\\,\\mathbf{M}_{hb}$',
    ),
    steps,
    h(
      'div',
      {
        class: 'matrix-row',
        'data-product': 'bezier-basis',
        role: 'group',
        'aria-label': 'M_b = M_h · M_hb',
      },
      h(
        'span',
        { class: 'matrix-group' },
        op('\\mathbf{M}_b = \\mathbf{M}_h\\,\\mathbf{M}_{hb} ='),
        fMh.box,
        fMhb.box,
      ),
      h('span', { class: 'matrix-group' }, op('='), fMb.box),
    ),
  );
  // Exact and fixed: the same three matrices whatever the points.
  registerTexSource(element, () => [
    { symbol: bold('M', 'h'), tex: tex.mh },
    { symbol: bold('M', 'hb'), tex: tex.mhb },
    { symbol: bold('M', 'b'), relation: `${bold('M', 'h')}${bold('M', 'hb')}`, tex: tex.mb },
  ]);
  return element;
}
