/**
 * Scene `continuity`: two or more cubic segments joined end to start. The student picks the
 * continuity to hold (none, C0, G1, C1, G2, C2) and drags: the level is enforced at every
 * joint by the math core's enforceContinuity, the badges say what holds, the plots of Q, Q'
 * and Q'' across the joint show the jumps, and Play rides the path at constant dt.
 */
import './continuity.css';
import { basis, continuityAt, jointValues } from '../../../math';
import { jointReports } from './jointReports';
import type { JointReport, JointValues } from '../../../math';
import { ChainCurves } from './chainCurves';
import type { ChainFigure } from './chainFigure';
import { createChainFigure } from './chainFigure';
import type { ChainBasis, ChainState, LevelChoice } from './chainState';
import {
  CHAIN_BASES,
  LEVEL_CHOICES,
  MAX_ADDED_SEGMENTS,
  MIN_SEGMENTS,
  defaultChainState,
  segmentOf,
  tryLevel,
  withBasis,
  withSegmentAdded,
  withSegmentRemoved,
} from './chainState';
import { chainParams, parseChainParams } from './chainUrl';
import type { DerivativePlots } from './derivativePlots';
import { createDerivativePlots } from './derivativePlots';
import type { Badges } from './jointReport';
import {
  LEVEL_MEANING,
  createBadges,
  createJointTable,
  describeHolds,
  heldSentences,
} from './jointReport';
import type { PathTControl } from './pathTControl';
import { createPathTControl } from './pathTControl';
import type { Disposer } from '../../kit/dom';
import { appendChildren, clearChildren, h, setChildren } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import type { Store } from '../../kit/store';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import { appendProse, appendTexText, onScreen, texParagraph } from '../../kit/texText';

/** How long the URL waits after a change: a drag writes it once it settles, not every frame. */
const URL_DELAY_MS = 200;

const LEVEL_TEXT: Readonly<Record<LevelChoice, string>> = {
  none: 'None',
  C0: 'C0',
  G1: 'G1',
  C1: 'C1',
  G2: 'G2',
  C2: 'C2',
};

/** A step of the history that no gesture named: the level, the basis or the segment count. */
function describeChainStep(
  a: Pick<ChainState, 'basis' | 'level' | 'segments'>,
  b: Pick<ChainState, 'basis' | 'level' | 'segments'>,
): string {
  if (a.level !== b.level) return b.level === 'none' ? 'hold nothing' : `hold ${b.level}`;
  if (a.basis !== b.basis) return `switch to ${basis(b.basis).name}`;
  if (b.segments.length > a.segments.length) return 'add a segment';
  if (b.segments.length < a.segments.length) return 'remove a segment';
  return 'change';
}

export const scene = defineScene({
  intro: [
    'A long curve is made of cubic segments, and how smoothly they meet is a choice. $C^0$: the points coincide. $G^1$: the velocities also share a direction. $C^1$: the points and the velocities coincide.',
    [
      onScreen(
        'Pick a level and drag any point: the level holds as you move, and the',
        'The level chosen holds at every joint, and the',
      ),
      ' plots show every jump left at the joint.',
      onScreen(' Play rides the path at constant $dt$ — feel the speed change.'),
    ],
  ],
  practice: [{ kind: 'continuity', label: 'continuity at a joint' }],
  parse: parseChainParams,
  defaults: (s: ChainState) => defaultChainState(s.basis),
  params: chainParams,
  paramsDelayMs: URL_DELAY_MS,
  // Undo tracks the segments, their basis and the level held; t and the joint in view
  // are how one looks at them (kept, within the path the step puts back).
  history: {
    pick: (s: ChainState) => ({ basis: s.basis, level: s.level, segments: s.segments }),
    put: (s, v) => ({
      ...s,
      ...v,
      t: Math.min(s.t, v.segments.length),
      joint: Math.min(s.joint, v.segments.length - 2),
    }),
    describe: describeChainStep,
  },
  build(kit) {
    const { store, frame, theme, own } = kit;
    frame.element.classList.add('continuity-scene');
    const curves = new ChainCurves();
    curves.update(store.get().basis, store.get().segments);
    // What is held, and the badges for the joint in view.
    const message = h('p', { class: 'continuity-message', role: 'status' });
    const held = h('div', { class: 'held' });
    const badges = createBadges();
    const status = h('div', { class: 'part continuity-status' }, held, badges.element, message);

    // The joint in view and what holds there, for the badges and the live region.
    const joint: JointInView = { index: 0, report: undefined };
    const figure = own(
      createChainFigure(store, curves, {
        describeJoint: () => (joint.report ? describeHolds(joint.report, joint.index) : ''),
        theme,
      }),
    );
    const fit = (): void => figure.plane.fit();
    const level = levelControl(store, kit.disposer, message, () => figure.fitIfOutside());
    const toolbar = chainControls(store, kit.disposer, fit);
    kit.controls(level.element, toolbar.basis, toolbar.add, toolbar.remove);

    const tControl = own(createPathTControl(store, curves));
    const plots = own(createDerivativePlots(store, curves, theme));
    const joints = jointPart(store, kit.disposer);
    const grid = h(
      'div',
      { class: 'continuity-grid' },
      h('div', { class: 'area-figure' }, figure.element),
      h(
        'div',
        { class: 'area-plots' },
        h(
          'section',
          { class: 'part continuity-plots' },
          h('h2', {
            class: 'part-title',
            text: 'Across the joint: position, velocity, acceleration',
          }),
          tControl.element,
          plots.element,
        ),
      ),
      h('div', { class: 'area-joint' }, joints.element),
      h(
        'div',
        { class: 'area-check' },
        checkYourself(kit.disposer, () => level.choose('C2')),
      ),
    );
    appendChildren(frame.body, status, grid);

    const sync = chainSync({
      curves,
      joint,
      figure,
      plots,
      tControl,
      badges,
      joints,
      held,
      status,
      level,
      toolbar,
    });
    sync(store.get());
    kit.disposer.add(store.subscribe((s) => sync(s)));
    return {
      fit,
      onReset: () => {
        message.textContent = '';
      },
    };
  },
});

interface JointInView {
  index: number;
  report: JointReport | undefined;
}

/** The parts a change of the chain updates. */
interface ChainParts {
  readonly curves: ChainCurves;
  readonly joint: JointInView;
  readonly figure: ChainFigure;
  readonly plots: DerivativePlots;
  readonly tControl: PathTControl;
  readonly badges: Badges;
  readonly joints: { show: JointShow };
  readonly held: HTMLElement;
  readonly status: HTMLElement;
  readonly level: { show(level: LevelChoice): void };
  readonly toolbar: { showBasis(id: ChainBasis): void; showCount(n: number): void };
}

/** Shows a state of the chain: every part, and the sentences only when what they say changed. */
function chainSync(parts: ChainParts): (s: ChainState) => void {
  const { curves, joint, figure, plots, tControl, badges, joints, held, status } = parts;
  let shown = { level: '', basis: '', joint: -1, n: 0, several: false };
  return (s) => {
    curves.update(s.basis, s.segments);
    const n = s.segments.length;
    // With several joints the rule under the figure adds a word on C2's ripple.
    const several = n > 2;
    const j = Math.max(0, Math.min(n - 2, s.joint));
    const a = segmentOf(s.basis, s.segments[j]!);
    const b = segmentOf(s.basis, s.segments[j + 1]!);
    const report = jointReports(s.basis, s.segments)[j] ?? continuityAt(a, b);
    joint.report = report;
    joint.index = j;
    figure.render();
    plots.draw();
    tControl.show(s);
    badges.update(report, j);
    joints.show(j, n, jointValues(a, 1), jointValues(b, 0), report);
    if (
      s.level !== shown.level ||
      s.basis !== shown.basis ||
      j !== shown.joint ||
      several !== shown.several
    ) {
      const sentences = heldSentences(s.level, s.basis, j, n);
      setChildren(held, texParagraph(sentences.held, 'held-sentence'));
      clearChildren(figure.rule);
      appendProse(figure.rule, sentences.rule);
    }
    if (s.level !== shown.level) {
      parts.level.show(s.level);
      status.dataset.level = s.level;
    }
    if (s.basis !== shown.basis) parts.toolbar.showBasis(s.basis);
    if (n !== shown.n) parts.toolbar.showCount(n);
    shown = { level: s.level, basis: s.basis, joint: j, n, several };
  };
}

/** The level: a radio group, so arrow keys pick a level and Tab leaves it. */
function levelControl(
  store: Store<ChainState>,
  disposer: Disposer,
  message: HTMLElement,
  keepInView: () => void,
): { element: HTMLElement; choose(level: LevelChoice): void; show(level: LevelChoice): void } {
  const inputs = LEVEL_CHOICES.map((level) => {
    const input = h('input', {
      type: 'radio',
      name: 'continuity-level',
      value: level,
      class: 'segmented-input',
    });
    const label = h(
      'label',
      {
        class: 'segmented-option',
        title: level === 'none' ? 'Hold nothing' : `${level}: ${LEVEL_MEANING[level]}`,
      },
      input,
      h('span', { text: LEVEL_TEXT[level] }),
    );
    disposer.listen(input, 'change', () => {
      if (input.checked) choose(level);
    });
    return { level, input, label };
  });
  const show = (level: LevelChoice): void => {
    for (const l of inputs) l.input.checked = l.level === level;
  };
  /** Holds a new level; one that would throw points off the map is declined, politely. */
  function choose(level: LevelChoice): void {
    const current = store.get();
    const next = tryLevel(current, level);
    if (!next) {
      message.textContent = `Holding ${level} across these ${current.segments.length} segments would push points beyond ±${MAX_MAGNITUDE.toLocaleString('en')}, so ${current.level === 'none' ? 'nothing' : current.level} is still held.`;
      show(current.level);
      return;
    }
    message.textContent = '';
    store.set(next);
    // Enforcing can move the later segments a long way: keep them in the picture.
    requestAnimationFrame(keepInView);
  }
  const element = h(
    'div',
    {
      class: 'control continuity-level',
      role: 'radiogroup',
      'aria-labelledby': 'continuity-level-label',
    },
    h('span', { class: 'control-label', id: 'continuity-level-label', text: 'Continuity' }),
    h('span', { class: 'segmented' }, ...inputs.map((l) => l.label)),
  );
  return { element, choose, show };
}

/** The basis of every segment, and a segment more or less. */
function chainControls(
  store: Store<ChainState>,
  disposer: Disposer,
  fit: () => void,
): {
  basis: HTMLElement;
  add: HTMLButtonElement;
  remove: HTMLButtonElement;
  showBasis(id: ChainBasis): void;
  showCount(n: number): void;
} {
  const basisSelect = h(
    'select',
    { id: 'continuity-basis', class: 'select' },
    ...CHAIN_BASES.map((id) => h('option', { value: id, text: basis(id).name })),
  );
  disposer.listen(basisSelect, 'change', () => {
    const id = CHAIN_BASES.find((b) => b === basisSelect.value);
    if (id) store.set((s) => withBasis(s, id as ChainBasis));
  });
  const add = h('button', { type: 'button', class: 'chip', text: '+ Add segment' });
  const remove = h('button', { type: 'button', class: 'chip', text: '− Remove segment' });
  disposer.listen(add, 'click', () => {
    store.set(withSegmentAdded);
    requestAnimationFrame(fit);
  });
  disposer.listen(remove, 'click', () => {
    store.set(withSegmentRemoved);
    requestAnimationFrame(fit);
  });
  return {
    basis: h(
      'div',
      { class: 'control' },
      h('label', { for: 'continuity-basis', class: 'control-label', text: 'Basis' }),
      basisSelect,
    ),
    add,
    remove,
    showBasis(id) {
      basisSelect.value = id;
    },
    showCount(n) {
      add.disabled = n >= MAX_ADDED_SEGMENTS;
      remove.disabled = n <= MIN_SEGMENTS;
    },
  };
}

/** The table of the joint in view, with its picker once there are several joints. */
function jointPart(
  store: Store<ChainState>,
  disposer: Disposer,
): { element: HTMLElement; show: JointShow } {
  const table = createJointTable();
  const jointSelect = h('select', { id: 'continuity-joint', class: 'select' });
  const jointControl = h(
    'div',
    { class: 'control joint-control' },
    h('label', { for: 'continuity-joint', class: 'control-label', text: 'Joint' }),
    jointSelect,
  );
  appendChildren(table.head, jointControl);
  disposer.listen(jointSelect, 'change', () => {
    const j = Number(jointSelect.value);
    if (Number.isInteger(j)) store.set((s) => ({ ...s, joint: j }));
  });
  let count = 0;
  const show: JointShow = (j, n, end, start, report) => {
    table.update(j, end, start, report);
    if (n !== count) {
      count = n;
      setChildren(
        jointSelect,
        ...Array.from({ length: n - 1 }, (_, i) =>
          h('option', { value: String(i), text: `${i + 1} (t = ${i + 1})` }),
        ),
      );
      jointControl.hidden = n <= 2;
    }
    if (jointSelect.value !== String(j)) jointSelect.value = String(j);
  };
  return { element: table.element, show };
}

/** Shows joint `j` of a chain of `n` segments: the values either side, the report. */
type JointShow = (
  j: number,
  n: number,
  end: JointValues,
  start: JointValues,
  report: JointReport,
) => void;

/** The answer of a check-yourself prompt, marked for paper (the print view lists it at the end). */
function checkAnswer(p: HTMLParagraphElement): HTMLParagraphElement {
  p.dataset.check = 'answer';
  return p;
}

/** "What's C2?" — the slide's question, answered on request. */
function checkYourself(disposer: Disposer, tryC2: () => void): HTMLElement {
  const button = h('button', { type: 'button', class: 'chip', text: 'Hold C2 and see' });
  disposer.listen(button, 'click', tryC2);
  return h(
    'section',
    { class: 'part check-yourself' },
    h('h2', { class: 'part-title', text: 'Check yourself' }),
    h(
      'details',
      { class: 'question', 'data-check': 'prompt' },
      appendTexText(h('summary', { 'data-check': 'question' }), 'The slide asks: what’s $C^2$?'),
      checkAnswer(
        texParagraph(
          "$C^2$: the points, the velocities and the second derivatives — the accelerations — all coincide: $Q_1(1) = Q_2(0)$, $Q_1'(1) = Q_2'(0)$ and $Q_1''(1) = Q_2''(0)$. For Bezier segments the last is $P_7 - 2P_6 + P_5 = P_4 - 2P_3 + P_2$. The loftsman’s spline is $C^2$ at every duck: the bottom plot then has no jump at all.",
          'answer',
        ),
      ),
      h(
        'p',
        { class: 'answer-actions' },
        button,
        ' ',
        h('a', { href: '?scene=spline', text: 'The loftsman’s spline →' }),
      ),
    ),
  );
}
