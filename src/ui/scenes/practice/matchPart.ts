/**
 * The matching part: the student's curve on the plane with its draggable handles (the curve
 * view every scene uses), the target drawn faintly beneath it, and the score — the largest
 * distance between the two curves — kept up to date once per frame (the store's frame, not
 * every pointer event: scoring costs up to a millisecond when the curves are far apart).
 * Undo, Redo and "Start again" cover the drags; Check gives a hint for the curve as it is.
 */
import type { GeometryVector } from '../../../math';
import { basis, formatDecimal } from '../../../math';
import type { MatchPart, MatchScore, PartVerdict } from '../../../practice';
import { matchHint, sampleMatchCurve, scoreMatch } from '../../../practice';
import type { Camera } from '../../../render/camera';
import type { Pen } from '../../../render/pen';
import type { Theme } from '../../../render/palette';
import { strokeSamples } from '../../../render/shapes';
import { Disposer, h } from '../../kit/dom';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { createStore } from '../../kit/store';
import { createHistoryControls, storeHistory, watchGestures } from '../../kit/undo';
import type { UndoHistory } from '../../kit/undoHistory';
import { appendTexText, onScreen } from '../../kit/texText';
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY } from '../../parts/curveState';
import type { CurveView } from '../../parts/curveView';
import { createCurveView } from '../../parts/curveView';
import type { PartCallbacks, PartView } from './partView';
import { verdictLine, writeVerdict } from './partView';

export interface MatchView extends PartView {
  readonly history: UndoHistory;
}

export interface MatchCallbacks extends PartCallbacks {
  /** The curve passed, having not passed before (it counts as a check). */
  onPass(): void;
}

/** The target: a wide, faint band under the student's curve (matching it is covering it). */
function drawTarget(pen: Pen, cam: Camera, th: Theme, samples: Float64Array): void {
  pen.save();
  pen.globalAlpha = 0.35;
  pen.strokeStyle = th.geometry[0] ?? th.curve;
  pen.lineWidth = 9 * th.strokeScale;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokeSamples(pen, cam, samples);
  pen.restore();
}

function scoreWords(score: MatchScore): string {
  const apart = formatDecimal(score.distance);
  const within = formatDecimal(score.threshold);
  return score.passed
    ? `It matches: the curves are at most ${apart} apart (within ${within} passes).`
    : `The curves are up to ${apart} apart; within ${within} passes.`;
}

/** The student's curve on the plane with the target under it, framed to show both. */
function matchFigure(
  part: MatchPart,
  store: Store<CurveFigureState>,
  theme: FigureTheme,
): CurveView {
  const name = basis(part.basis).name;
  const target = sampleMatchCurve(part.basis, part.target);
  return createCurveView(store, {
    label: `Your ${name} curve and the target`,
    theme,
    underlay: (pen, cam, th) => drawTarget(pen, cam, th, target),
    fitPoints: () => {
      const pts: [number, number][] = [];
      for (let i = 0; i < target.length; i += 16) pts.push([target[i]!, target[i + 1]!]);
      return pts;
    },
    movingPoint: false,
    legend: () => [
      `The wide faint band is the target; the thin solid line is your ${name} curve.`,
      onScreen(' Drag its handles (or focus one and use the arrow keys) until it covers the band.'),
    ],
  });
}

export function createMatchPart(
  part: MatchPart,
  saved: GeometryVector | undefined,
  callbacks: MatchCallbacks,
  theme: FigureTheme,
): MatchView {
  const disposer = new Disposer();
  const store = createStore<CurveFigureState>({
    basis: part.basis,
    geometry: saved ?? part.start,
    t: 0.5,
    playing: false,
    showVelocity: false,
    showHull: false,
  });
  disposer.add(() => store.destroy());
  const history = storeHistory(store, CURVE_HISTORY);
  disposer.add(() => history.destroy());
  const view = matchFigure(part, store, theme);
  disposer.add(() => view.destroy());

  const score = h('p', { class: 'match-score' });
  const hint = appendTexText(h('p', { class: 'match-hint' }), part.hint);
  const verdict = verdictLine();
  const controls = createHistoryControls(history, {
    onReset: () => store.set((s) => ({ ...s, geometry: part.start })),
  });
  disposer.add(() => controls.destroy());
  const element = h(
    'section',
    { class: 'practice-part practice-match', 'data-part': part.id },
    appendTexText(h('p', { class: 'part-prompt' }), part.prompt),
    view.element,
    h('div', { class: 'match-bar' }, score, controls.element),
    hint,
    verdict,
  );
  disposer.add(watchGestures(element, history));

  const writeScore = (now: MatchScore): void => {
    score.textContent = scoreWords(now);
    score.dataset.passed = String(now.passed);
  };
  const first = scoreMatch(part, store.get().geometry);
  writeScore(first);
  // Passing counts once, when it happens (a curve that passed before the reload has counted).
  let passed = first.passed;
  const update = (s: CurveFigureState): void => {
    const now = scoreMatch(part, s.geometry);
    writeScore(now);
    if (now.passed && !passed) callbacks.onPass();
    passed = now.passed;
  };
  disposer.add(
    store.subscribe((s, prev) => {
      if (s.geometry === prev.geometry) return;
      writeVerdict(verdict, undefined, '');
      update(s);
      callbacks.onEdit();
    }),
  );

  return {
    id: part.id,
    element,
    history,
    response: () => ({ kind: 'match', geometry: store.get().geometry }),
    show(v: PartVerdict | undefined) {
      if (v?.kind !== 'match') return writeVerdict(verdict, undefined, '');
      const words = matchHint(part, store.get().geometry);
      writeVerdict(verdict, v.status, words);
    },
    first: () => element.querySelector<HTMLElement>('[data-handle]') ?? undefined,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
