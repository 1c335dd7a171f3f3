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
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { createTControl } from '../../parts/tControl';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';

export const cubicScene: Scene = {
  id: 'cubic',
  title: 'The cubic in the power basis',
  summary:
    'Edit the coefficients C (rows a, b, c, d); watch Q(t) = T·C and its velocity Q′(t) = T′·C.',
  mount(host, context) {
    const disposer = new Disposer();
    const { state, messages } = parseCubicParams(context.params);
    context.notify(messages);
    const store = createStore(state);
    disposer.add(() => store.destroy());
    // Undo tracks C; t, play and the sum's drawing are how one looks at it.
    const history = storeHistory(store, {
      pick: (s) => s.c,
      put: (s, c) => ({ ...s, c }),
    });
    disposer.add(() => history.destroy());

    const frame = createSceneFrame({
      title: this.title,
      history,
      practice: [{ kind: 'power-basis', label: 'Q(t) and Q′(t) from C' }],
      intro: [
        'Each coordinate is a cubic, $x(t) = a_x t^3 + b_x t^2 + c_x t + d_x$; with the coefficients as the rows of $\\mathbf{C}$, the curve is $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{C}$.',
        "Its velocity is $\\mathbf{Q}'(t) = [3t^2\\;2t\\;1\\;0]\\,\\mathbf{C}$: at $t = 0$ that is the row $c$, just as $Q(0)$ is $d$. Drag a row's tip or type a number.",
      ],
      onReset: () => {
        store.set(defaultCubicState());
        requestAnimationFrame(() => figure.fit());
      },
    });

    const tControl = createTControl(store);
    const sum = h('input', { type: 'checkbox', id: 'cubic-sum' });
    addControl(
      frame,
      tControl.element,
      h('label', { class: 'check' }, sum, ' Show T·C as a sum, tip to tail'),
    );

    const figure = createCubicFigure(store);
    const matrices = createCubicMatrices(store);
    const table = createCoefficientTable(store);
    const prompt = createConstraintPrompt(context.answers);
    frame.body.append(
      h(
        'div',
        { class: 'cubic-grid' },
        h('div', { class: 'cubic-area-curve' }, figure.element),
        h('div', { class: 'cubic-area-side' }, table.element),
        h('div', { class: 'cubic-area-matrices' }, matrices.element),
        h('div', { class: 'cubic-area-prompt' }, prompt.element),
      ),
    );
    host.append(frame.element);

    const sync = (s: CubicState): void => {
      sum.checked = s.showSum;
      context.setParams(cubicParams(s));
    };
    sync(state);
    disposer.add(store.subscribe(sync));
    disposer.listen(sum, 'change', () => store.set((s) => ({ ...s, showSum: sum.checked })));

    return {
      history,
      destroy() {
        figure.destroy();
        matrices.destroy();
        table.destroy();
        prompt.destroy();
        tControl.destroy();
        disposer.dispose();
        host.replaceChildren();
      },
    };
  },
};
