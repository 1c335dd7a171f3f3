/**
 * Scene `summary`: the lecture's summary, each point linked to the scene that
 * lets you see it, and the lecture's questions as check-yourself prompts.
 */
import { appendChildren, h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import { appendTexText, onScreen } from '../../kit/texText';

/** The lecture's summary points, in its words, and where each lives in the app. */
const POINTS: readonly (readonly [string, string])[] = [
  ['Use of parametric functions for curve modeling', 'representations'],
  ['Enforcing constraints on cubic functions', 'cubic'],
  ['The meaning of basis matrix and geometry vector', 'hermite'],
  ['General procedure for computing the basis matrix', 'constraints'],
  ['Properties of Hermite and Bezier splines', 'bezier'],
  ['The meaning of blending functions', 'blending'],
  ['Enforcing continuity across multiple curve segments', 'continuity'],
];

/** The lecture's own questions first, then the ones its slides raise; prose with `$…$` math. */
const QUESTIONS: readonly (readonly [string, string, string])[] = [
  [
    'What if the curve isn’t a function of $x$?',
    'Then $y = f(x)$ cannot describe it: a vertical line meets it twice. The parametric form $(f(u), g(u))$ has no such limit — every coordinate is a function of the parameter.',
    'representations',
  ],
  [
    'How many constraints do we need to specify to fully determine the cubic $Q(t)$?',
    'Four. Each coordinate is $a t^3 + b t^2 + c t + d$ with four unknown coefficients, so four independent conditions — the four rows of the geometry vector $\\mathbf{G}$ — fix it.',
    'cubic',
  ],
  [
    'Why is the tangent row at $t = 0$ equal to $[0\\;0\\;1\\;0]$?',
    "Because $\\mathbf{T}'(t) = [3t^2\\;2t\\;1\\;0]$; at $t = 0$ that is $[0\\;0\\;1\\;0]$. The slide’s $[0\\;0\\;1\\;1]$ is a slip, and its inverse is not $\\mathbf{M}_h$.",
    'constraints',
  ],
  [
    'What are $R_1$ and $R_4$ of a Bezier curve?',
    '$R_1 = 3(P_2 - P_1)$ and $R_4 = 3(P_4 - P_3)$: the inner control points sit a third of the tangent away from the ends. That relation is the matrix $\\mathbf{M}_{hb}$ with $\\mathbf{G}_h = \\mathbf{M}_{hb}\\mathbf{G}_b$.',
    'bezier',
  ],
  [
    'Why does a Bezier curve stay inside the convex hull of its control points?',
    'Its blending functions (the Bernstein polynomials) are never negative and always sum to 1, so every $Q(t)$ is a convex combination of $P_1 \\dots P_4$.',
    'bernstein',
  ],
  [
    'What’s $C^2$?',
    'The second derivatives — the accelerations — coincide at the joint as well as the points and the velocities. The loftsman’s spline is $C^2$; so is the natural cubic spline.',
    'continuity',
  ],
];

const link = (id: string, text: string): HTMLAnchorElement =>
  h('a', { href: `?scene=${id}`, class: 'scene-link', text });

function questionList(): HTMLElement {
  return h(
    'ol',
    { class: 'questions' },
    ...QUESTIONS.map(([q, a, id]) =>
      h(
        'li',
        {},
        h(
          'details',
          { class: 'question', 'data-check': 'prompt' },
          appendTexText(h('summary', { 'data-check': 'question' }), q),
          appendTexText(h('p', { class: 'answer', 'data-check': 'answer' }), `${a} `),
          h('p', { class: 'answer-link' }, link(id, 'See it in the scene →')),
        ),
      ),
    ),
  );
}

export const scene = defineScene({
  intro: [
    [
      'What this lecture covered, each point ',
      onScreen('one click from', 'with'),
      ' the scene that shows it. Then check yourself: answer each question before you ',
      onScreen('reveal ours', 'read ours at the end'),
      '.',
    ],
  ],
  // The summary keeps no state: its URL names the scene and nothing else.
  parse: () => ({ value: null, messages: [] }),
  build({ frame }) {
    const points = h(
      'ol',
      { class: 'summary-points' },
      ...POINTS.map(([text, id]) => h('li', {}, link(id, text))),
    );
    appendChildren(
      frame.body,
      h(
        'div',
        { class: 'summary-grid' },
        h(
          'section',
          { class: 'part' },
          h('h2', { class: 'part-title', text: 'The lecture in seven points' }),
          points,
        ),
        h(
          'section',
          { class: 'part' },
          h('h2', { class: 'part-title', text: 'Check yourself' }),
          questionList(),
        ),
      ),
    );
  },
});
