/**
 * The cubic scene's panels: Q(t) = T·C and Q'(t) = T'·C as live matrices, the coefficient
 * matrix C as labelled inputs ("a x" … "d y"), the t control, and the lecture's question
 * "How many constraints determine a cubic?" as a check-yourself prompt.
 */
import { GEOMETRY_COLORS } from '../../../render/palette';
import { coordinateTex, cubicEquations } from '../../../tex/cubicTex';
import { COEFFICIENT_ROWS_TEX, POINT_ROW_TEX } from '../../../tex/curveTex';
import { nameColumnTex } from '../../../tex/names';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex } from '../../kit/katexView';
import { factor, op } from '../../parts/matrixFactor';
import { createNumberGrid } from '../../parts/numberGrid';
import type { AnswerMemory } from '../../kit/scene';
import type { Store } from '../../kit/store';
import { appendTexText, texParagraph } from '../../kit/texText';
import type { CubicState } from './state';
import { ROW_NAMES, withEntry } from './state';

export interface Panel {
  readonly element: HTMLElement;
  destroy(): void;
}

const ROW_COLORS = GEOMETRY_COLORS;

/** Q(t) = T·C and Q'(t) = T'·C, every factor live, plus x(t) and y(t) written out. */
export function createCubicMatrices(store: Store<CubicState>): Panel {
  const disposer = new Disposer();
  const T = factor('T', '\\mathbf{T}(t) = [t^3\\;\\, t^2\\;\\, t\\;\\, 1]');
  const C = factor('C', COEFFICIENT_ROWS_TEX, nameColumnTex(ROW_NAMES, ROW_COLORS));
  const Q = factor('Q', POINT_ROW_TEX);
  const dT = factor("T'", "\\mathbf{T}'(t) = [3t^2\\;\\, 2t\\;\\, 1\\;\\, 0]");
  const dQ = factor("Q'", "[\\,x' \\;\\; y'\\,]");
  const xPoly = h('span', { class: 'cubic-poly-line' });
  const yPoly = h('span', { class: 'cubic-poly-line' });
  const element = h(
    'section',
    {
      class: 'part matrix-panel cubic-matrices',
      'aria-label': 'Q(t) = T·C and Q′(t) = T′·C, live',
    },
    h(
      'div',
      { class: 'matrix-row' },
      h(
        'span',
        { class: 'matrix-group' },
        op('\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{C} ='),
        T.box,
        C.box,
        op('='),
        Q.box,
      ),
    ),
    h(
      'div',
      { class: 'matrix-row' },
      h(
        'span',
        { class: 'matrix-group' },
        op("\\mathbf{Q}'(t) = \\mathbf{T}'\\,\\mathbf{C} ="),
        dT.box,
        op('\\mathbf{C} ='),
        dQ.box,
      ),
    ),
    h('p', { class: 'cubic-poly' }, xPoly, yPoly),
  );
  const xTex = new LiveTex(xPoly);
  const yTex = new LiveTex(yPoly);

  registerTexSource(element, () => {
    const eq = cubicEquations(store.get(), ROW_COLORS);
    return [eq.T, eq.C, eq.Q, eq.dT, eq.dQ];
  });

  function update(s: CubicState): void {
    const eq = cubicEquations(s, ROW_COLORS);
    T.live.set(eq.T.tex);
    dT.live.set(eq.dT.tex);
    C.live.set(eq.C.tex);
    Q.live.set(eq.Q.tex);
    dQ.live.set(eq.dQ.tex);
    xTex.set(coordinateTex(s.c, 0));
    yTex.set(coordinateTex(s.c, 1));
  }
  update(store.get());
  disposer.add(store.subscribe((s) => update(s)));
  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}

/** What each row of C means for the curve: the power of t it multiplies, and what it is. */
const ROW_ROLES = ['× t³', '× t²', '× t — Q′(0)', '× 1 — Q(0)'] as const;

/** C as a table of labelled inputs, two-way with dragging (numberGrid). */
export function createCoefficientTable(store: Store<CubicState>): Panel {
  const grid = createNumberGrid({
    className: 'cubic-coefficients',
    caption: 'Coefficient matrix C: type a number',
    rows: ROW_NAMES.length,
    rowHeader: (i) => [
      h('i', { text: ROW_NAMES[i] }),
      h('span', { class: 'cubic-role', text: ` ${ROW_ROLES[i]}` }),
    ],
    rowColor: (i) => ROW_COLORS[i] ?? '#333',
    label: (i, j) => `${ROW_NAMES[i]} ${j === 0 ? 'x' : 'y'}`,
    read: (i, j) => store.get().c[i]?.[j] ?? 0,
    write(i, j, value) {
      const s = store.get();
      if (value !== (s.c[i]?.[j] ?? 0)) store.set({ ...s, c: withEntry(s.c, i, j, value) });
    },
  });
  grid.element.classList.add('cubic-table');
  const unsubscribe = store.subscribe((s, prev) => (s.c !== prev.c ? grid.show() : undefined));
  return {
    element: grid.element,
    destroy() {
      unsubscribe();
      grid.destroy();
    },
  };
}

/** The feedback for a typed guess: right, right for both coordinates together, or a hint. */
export function guessFeedback(text: string): string {
  const n = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(n)) return 'Type a number, then Check.';
  if (n === 4) return 'Yes: four — per coordinate. Show the answer for why.';
  if (n === 8)
    return 'That counts x and y together: 8 numbers. But one set of four constraints fixes both at once — per coordinate it is 4.';
  if (n === 12)
    return 'That counts x, y and z together. Per coordinate it is 4, and one set of four constraints fixes all three.';
  if (n < 4)
    return `Not quite: with ${n} you can't pin down all of a, b, c and d. Count the unknowns in x(t).`;
  return `More than needed: x(t) has only four unknowns, so a fifth condition would repeat or contradict the others.`;
}

/** Where the typed guess is kept (AnswerMemory: per tab in the app). */
const GUESS_KEY = 'cubic-constraints';

/** The answer behind "Show the answer": four per coordinate, and why (C and G have four rows). */
function constraintAnswer(): HTMLElement {
  return h(
    'div',
    { id: 'cubic-answer', class: 'cubic-answer', 'data-check': 'answer', hidden: true },
    appendTexText(
      h('p', {}, h('strong', { text: 'Four, per coordinate.' }), ' '),
      "$x(t) = a_x t^3 + b_x t^2 + c_x t + d_x$ has four unknown coefficients, so it takes four independent conditions — values $Q(t)$ or derivatives $Q'(t)$, $Q''(t)$ at chosen $t$ — to fix them. The same four conditions fix $y(t)$ (and $z(t)$) at once.",
    ),
    texParagraph(
      'That is why $\\mathbf{C}$ has four rows $a, b, c, d$, and why the geometry vector $\\mathbf{G}$ has four rows too: $\\mathbf{C} = \\mathbf{M}\\,\\mathbf{G}$.',
    ),
    h(
      'p',
      {},
      'Which four, and how they become a basis matrix: ',
      h('a', { href: '?scene=constraints', text: 'the constraints scene →' }),
    ),
  );
}

/** The question's controls: the student's guess, Check, Show the answer, and the feedback. */
function guessControls() {
  const guess = h('input', {
    id: 'cubic-guess',
    type: 'text',
    inputmode: 'numeric',
    autocomplete: 'off',
    class: 'cubic-guess',
  });
  const check = h('button', { type: 'button', class: 'chip primary', text: 'Check' });
  const feedback = h('p', { class: 'cubic-feedback', role: 'status', 'aria-live': 'polite' });
  const reveal = h('button', {
    type: 'button',
    class: 'chip',
    'aria-expanded': 'false',
    'aria-controls': 'cubic-answer',
    text: 'Show the answer',
  });
  return { guess, check, feedback, reveal };
}

/**
 * "How many constraints determine a cubic?" — guess, check, and reveal the answer. Checking is
 * the primary action (a filled button); the answer is there, plainer, for after.
 */
export function createConstraintPrompt(answers?: AnswerMemory): Panel {
  const disposer = new Disposer();
  const { guess, check, feedback, reveal } = guessControls();
  const answer = constraintAnswer();
  const element = h(
    'section',
    {
      class: 'part cubic-prompt',
      'aria-labelledby': 'cubic-prompt-title',
      'data-check': 'prompt',
    },
    h('h2', { class: 'part-title', id: 'cubic-prompt-title', text: 'Check yourself' }),
    h('p', {
      class: 'cubic-question',
      'data-check': 'question',
      text: 'How many constraints determine a cubic Q(t)?',
    }),
    h(
      'div',
      { class: 'cubic-guess-row' },
      h('label', { for: 'cubic-guess', class: 'control-label', text: 'Your answer' }),
      guess,
      check,
      reveal,
    ),
    feedback,
    answer,
  );
  const checkGuess = (): void => {
    feedback.textContent = guessFeedback(guess.value);
  };
  // A reload (or a step away and back) finds the guess as typed; Check is still the student's.
  guess.value = answers?.recall(GUESS_KEY) ?? '';
  disposer.listen(guess, 'input', () => answers?.remember(GUESS_KEY, guess.value));
  disposer.listen(check, 'click', checkGuess);
  disposer.listen(guess, 'keydown', (e) => {
    if ((e as KeyboardEvent).key === 'Enter') checkGuess();
  });
  disposer.listen(reveal, 'click', () => {
    const open = answer.hidden;
    answer.hidden = !open;
    reveal.setAttribute('aria-expanded', String(open));
    reveal.textContent = open ? 'Hide the answer' : 'Show the answer';
  });
  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
