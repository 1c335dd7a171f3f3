/**
 * Scene `continuity`: two or more cubic segments joined end to start. The student picks the
 * continuity to hold (none, C0, G1, C1, G2, C2) and drags: the level is enforced at every
 * joint by the math core's enforceContinuity, the badges say what holds, the plots of Q, Q'
 * and Q'' across the joint show the jumps, and Play rides the path at constant dt.
 */
import './continuity.css';
import { basis, continuityAt, jointValues } from '../../../math';
import { jointReports } from './jointReports';
import type { JointReport } from '../../../math';
import { ChainCurves } from './chainCurves';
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
import { createDerivativePlots } from './derivativePlots';
import {
  LEVEL_MEANING,
  createBadges,
  createJointTable,
  describeHolds,
  heldSentences,
} from './jointReport';
import { createPathTControl } from './pathTControl';
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import { appendTexText, texParagraph } from '../../kit/texText';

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

export const continuityScene: Scene = {
  id: 'continuity',
  title: 'Continuity across segments',
  summary: 'Join two segments; enforce C0, G1, C1 or C2 and see the jumps in the derivatives.',
  mount(host, context) {
    const disposer = new Disposer();
    const parsed = parseChainParams(context.params);
    context.notify(parsed.messages);
    const store = createStore<ChainState>(parsed.state);
    disposer.add(() => store.destroy());
    // Undo tracks the segments, their basis and the level held; t and the joint in view
    // are how one looks at them (kept, within the path the step puts back).
    const history = storeHistory(store, {
      pick: (s) => ({ basis: s.basis, level: s.level, segments: s.segments }),
      put: (s, v) => ({
        ...s,
        ...v,
        t: Math.min(s.t, v.segments.length),
        joint: Math.min(s.joint, v.segments.length - 2),
      }),
      describe: describeChainStep,
    });
    disposer.add(() => history.destroy());
    const curves = new ChainCurves();
    curves.update(parsed.state.basis, parsed.state.segments);

    const frame = createSceneFrame({
      title: 'Continuity across segments',
      history,
      intro: [
        'A long curve is made of cubic segments, and how smoothly they meet is a choice. $C^0$: the points coincide. $G^1$: the velocities also share a direction. $C^1$: the points and the velocities coincide.',
        'Pick a level and drag any point: the level holds as you move, and the plots show every jump left at the joint. Play rides the path at constant $dt$ — feel the speed change.',
      ],
      onReset: () => {
        message.textContent = '';
        store.set((s) => defaultChainState(s.basis));
        requestAnimationFrame(() => figure.plane.fit());
      },
    });
    frame.element.classList.add('continuity-scene');

    // The level: a radio group, so arrow keys pick a level and Tab leaves it.
    const levelInputs = LEVEL_CHOICES.map((level) => {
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
        if (input.checked) chooseLevel(level);
      });
      return { level, input, label };
    });
    const levelGroup = h(
      'div',
      {
        class: 'control continuity-level',
        role: 'radiogroup',
        'aria-labelledby': 'continuity-level-label',
      },
      h('span', { class: 'control-label', id: 'continuity-level-label', text: 'Continuity' }),
      h('span', { class: 'segmented' }, ...levelInputs.map((l) => l.label)),
    );

    const basisSelect = h(
      'select',
      { id: 'continuity-basis', class: 'select' },
      ...CHAIN_BASES.map((id) => h('option', { value: id, text: basis(id).name })),
    );
    disposer.listen(basisSelect, 'change', () => {
      const id = CHAIN_BASES.find((b) => b === basisSelect.value);
      if (id) store.set((s) => withBasis(s, id as ChainBasis));
    });
    const basisControl = h(
      'div',
      { class: 'control' },
      h('label', { for: 'continuity-basis', class: 'control-label', text: 'Basis' }),
      basisSelect,
    );
    const addButton = h('button', { type: 'button', class: 'chip', text: '+ Add segment' });
    const removeButton = h('button', { type: 'button', class: 'chip', text: '− Remove segment' });
    disposer.listen(addButton, 'click', () => {
      store.set(withSegmentAdded);
      requestAnimationFrame(() => figure.plane.fit());
    });
    disposer.listen(removeButton, 'click', () => {
      store.set(withSegmentRemoved);
      requestAnimationFrame(() => figure.plane.fit());
    });
    addControl(frame, levelGroup, basisControl, addButton, removeButton);

    /** Holds a new level; one that would throw points off the map is declined, politely. */
    function chooseLevel(level: LevelChoice): void {
      const current = store.get();
      const next = tryLevel(current, level);
      if (!next) {
        message.textContent = `Holding ${level} across these ${current.segments.length} segments would push points beyond ±${MAX_MAGNITUDE.toLocaleString('en')}, so ${current.level === 'none' ? 'nothing' : current.level} is still held.`;
        for (const l of levelInputs) l.input.checked = l.level === current.level;
        return;
      }
      message.textContent = '';
      store.set(next);
      // Enforcing can move the later segments a long way: keep them in the picture.
      requestAnimationFrame(() => figure.fitIfOutside());
    }

    // What is held, and the badges for the joint in view.
    const message = h('p', { class: 'continuity-message', role: 'status' });
    const held = h('div', { class: 'held' });
    const badges = createBadges();
    const status = h('div', { class: 'part continuity-status' }, held, badges.element, message);

    let report: JointReport | undefined;
    let reportJoint = 0;
    const figure = createChainFigure(store, curves, {
      describeJoint: () => (report ? describeHolds(report, reportJoint) : ''),
    });
    disposer.add(() => figure.destroy());

    const tControl = createPathTControl(store, curves);
    disposer.add(() => tControl.destroy());
    const plots = createDerivativePlots(store, curves);
    disposer.add(() => plots.destroy());
    const plotsPart = h(
      'section',
      { class: 'part continuity-plots' },
      h('h2', { class: 'part-title', text: 'Across the joint: position, velocity, acceleration' }),
      tControl.element,
      plots.element,
    );

    const table = createJointTable();
    const jointSelect = h('select', { id: 'continuity-joint', class: 'select' });
    const jointControl = h(
      'div',
      { class: 'control joint-control' },
      h('label', { for: 'continuity-joint', class: 'control-label', text: 'Joint' }),
      jointSelect,
    );
    table.head.append(jointControl);
    disposer.listen(jointSelect, 'change', () => {
      const j = Number(jointSelect.value);
      if (Number.isInteger(j)) store.set((s) => ({ ...s, joint: j }));
    });

    // "What's C2?" — the slide's question, answered on request.
    const tryC2 = h('button', { type: 'button', class: 'chip', text: 'Hold C2 and see' });
    disposer.listen(tryC2, 'click', () => chooseLevel('C2'));
    const check = h(
      'section',
      { class: 'part check-yourself' },
      h('h2', { class: 'part-title', text: 'Check yourself' }),
      h(
        'details',
        { class: 'question', 'data-check': 'prompt' },
        appendTexText(h('summary', { 'data-check': 'question' }), 'The slide asks: what’s $C^2$?'),
        appendTexText(
          h('p', { class: 'answer', 'data-check': 'answer' }),
          "$C^2$: the points, the velocities and the second derivatives — the accelerations — all coincide: $Q_1(1) = Q_2(0)$, $Q_1'(1) = Q_2'(0)$ and $Q_1''(1) = Q_2''(0)$. For Bezier segments the last is $P_7 - 2P_6 + P_5 = P_4 - 2P_3 + P_2$. The loftsman’s spline is $C^2$ at every duck: the bottom plot then has no jump at all.",
        ),
        h(
          'p',
          { class: 'answer-actions' },
          tryC2,
          ' ',
          h('a', { href: '?scene=spline', text: 'The loftsman’s spline →' }),
        ),
      ),
    );

    const grid = h(
      'div',
      { class: 'continuity-grid' },
      h('div', { class: 'area-figure' }, figure.element),
      h('div', { class: 'area-plots' }, plotsPart),
      h('div', { class: 'area-joint' }, table.element),
      h('div', { class: 'area-check' }, check),
    );
    frame.body.append(status, grid);
    host.append(frame.element);

    let urlTimer = 0;
    disposer.add(() => window.clearTimeout(urlTimer));
    const scheduleUrl = (): void => {
      if (urlTimer) return;
      urlTimer = window.setTimeout(() => {
        urlTimer = 0;
        context.setParams(chainParams(store.get()));
      }, URL_DELAY_MS);
    };

    let shown = { level: '', basis: '', joint: -1, n: 0, several: false };
    const sync = (s: ChainState): void => {
      curves.update(s.basis, s.segments);
      const n = s.segments.length;
      // With several joints the rule under the figure adds a word on C2's ripple.
      const several = n > 2;
      const j = Math.max(0, Math.min(n - 2, s.joint));
      const a = segmentOf(s.basis, s.segments[j]!);
      const b = segmentOf(s.basis, s.segments[j + 1]!);
      report = jointReports(s.basis, s.segments)[j] ?? continuityAt(a, b);
      reportJoint = j;
      figure.render();
      plots.draw();
      tControl.show(s);
      badges.update(report, j);
      table.update(j, jointValues(a, 1), jointValues(b, 0), report);

      if (
        s.level !== shown.level ||
        s.basis !== shown.basis ||
        j !== shown.joint ||
        several !== shown.several
      ) {
        const sentences = heldSentences(s.level, s.basis, j, n);
        held.replaceChildren(texParagraph(sentences.held, 'held-sentence'));
        figure.rule.replaceChildren();
        appendTexText(figure.rule, sentences.rule);
      }
      if (s.level !== shown.level) {
        for (const l of levelInputs) l.input.checked = l.level === s.level;
        status.dataset.level = s.level;
      }
      if (s.basis !== shown.basis) basisSelect.value = s.basis;
      if (n !== shown.n) {
        addButton.disabled = n >= MAX_ADDED_SEGMENTS;
        removeButton.disabled = n <= MIN_SEGMENTS;
        jointSelect.replaceChildren(
          ...Array.from({ length: n - 1 }, (_, i) =>
            h('option', { value: String(i), text: `${i + 1} (t = ${i + 1})` }),
          ),
        );
        jointControl.hidden = n <= 2;
      }
      if (jointSelect.value !== String(j)) jointSelect.value = String(j);
      shown = { level: s.level, basis: s.basis, joint: j, n, several };
      scheduleUrl();
    };
    sync(store.get());
    disposer.add(store.subscribe((s) => sync(s)));

    return {
      history,
      destroy() {
        disposer.dispose();
        frame.element.remove();
      },
    };
  },
};
