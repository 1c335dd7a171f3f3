/**
 * M_b derived, as the lecture does it: substitute G_h = M_hb · G_b into
 * Q(t) = T · M_h · G_h and regroup, so M_b = M_h · M_hb — every factor exact,
 * the product computed by the math core (multiplyExact), never typed in.
 */
import { bezierBasisEquations } from '../../../tex/bezierTex';
import { h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import { factor, op } from '../../parts/matrixFactor';
import { BEZIER_COLORS } from './conversionPanel';

export function createBasisDerivation(): HTMLElement {
  const steps = h('p', { class: 'derivation-steps' });
  renderTex(
    steps,
    '\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_h\\,\\mathbf{G}_h' +
      ' = \\mathbf{T}\\,\\mathbf{M}_h\\,(\\mathbf{M}_{hb}\\,\\mathbf{G}_b)' +
      ' = \\mathbf{T}\\,(\\mathbf{M}_h\\,\\mathbf{M}_{hb})\\,\\mathbf{G}_b' +
      ' = \\mathbf{T}\\,\\mathbf{M}_b\\,\\mathbf{G}_b',
  );

  const eq = bezierBasisEquations(BEZIER_COLORS);
  const fMh = factor('Mh', '\\mathbf{M}_h');
  fMh.live.set(eq.mh.tex);
  const fMhb = factor('Mhb', '\\mathbf{M}_{hb}');
  fMhb.live.set(eq.mhb.tex);
  const fMb = factor('M', '\\mathbf{M}_b');
  fMb.live.set(eq.mb.tex);

  const element = h(
    'section',
    { class: 'part basis-derivation', 'aria-label': 'The Bezier basis matrix, derived' },
    appendTexText(
      h('h2', { class: 'part-title' }),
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
  registerTexSource(element, () => [eq.mh, eq.mhb, eq.mb]);
  return element;
}
