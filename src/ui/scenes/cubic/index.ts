/**
 * Scene `cubic`: the power basis. The coefficient matrix C (rows a, b, c, d; columns x, y)
 * is typed or dragged; Q(t) = T·C and the velocity Q'(t) = T'·C follow as matrices and as
 * the moving point with its arrow. Ends on the lecture's question: how many constraints
 * determine a cubic?
 *
 * URL: `C=ax,ay;bx,by;cx,cy;dx,dy&t=0.3`.
 */
import './cubic.css';
import { createConstraintPrompt, createCoefficientTable, createCubicMatrices } from './panels';
import { createCubicFigure } from './cubicFigure';
import type { CubicState } from './state';
import { cubicParams, defaultCubicState, parseCubicParams } from './state';
import { appendChildren, h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import { createTControl } from '../../parts/tControl';
import { onScreen } from '../../kit/texText';

export const scene = defineScene({
  intro: [
    'Each coordinate is a cubic, $x(t) = a_x t^3 + b_x t^2 + c_x t + d_x$; with the coefficients as the rows of $\\mathbf{C}$, the curve is $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{C}$.',
    [
      "Its velocity is $\\mathbf{Q}'(t) = [3t^2\\;2t\\;1\\;0]\\,\\mathbf{C}$: at $t = 0$ that is the row $c$, just as $Q(0)$ is $d$.",
      onScreen(" Drag a row's tip or type a number."),
    ],
  ],
  practice: [{ kind: 'power-basis', label: 'Q(t) and Q′(t) from C' }],
  parse: parseCubicParams,
  defaults: defaultCubicState,
  params: cubicParams,
  // Undo tracks C; t, play and the sum's drawing are how one looks at it.
  history: {
    pick: (s: CubicState) => s.c,
    put: (s, c) => ({ ...s, c }),
  },
  build({ store, frame, theme, context, disposer, controls, own }) {
    const tControl = own(createTControl(store));
    const sum = h('input', { type: 'checkbox', id: 'cubic-sum' });
    controls(
      tControl.element,
      h('label', { class: 'check' }, sum, ' Show T·C as a sum, tip to tail'),
    );

    const figure = own(createCubicFigure(store, theme));
    const matrices = own(createCubicMatrices(store));
    const table = own(createCoefficientTable(store));
    const prompt = own(createConstraintPrompt(context.answers));
    appendChildren(
      frame.body,
      h(
        'div',
        { class: 'cubic-grid' },
        h('div', { class: 'cubic-area-curve' }, figure.element),
        h('div', { class: 'cubic-area-side' }, table.element),
        h('div', { class: 'cubic-area-matrices' }, matrices.element),
        h('div', { class: 'cubic-area-prompt' }, prompt.element),
      ),
    );
    const sync = (s: CubicState): void => {
      sum.checked = s.showSum;
    };
    sync(store.get());
    disposer.add(store.subscribe(sync));
    disposer.listen(sum, 'change', () => store.set((s) => ({ ...s, showSum: sum.checked })));
    return { fit: () => figure.fit() };
  },
});
