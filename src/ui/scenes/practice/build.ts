/**
 * The practice scene on the page: the toolbar's pickers, the exercise at the current location
 * with its worked solution beside it, and the progress panel. Moving on (Next, a picker, a
 * kind in the progress table) builds the new exercise in place and writes its location into
 * the URL, so the address bar always names the exercise on the screen.
 */
import type { KindId, PracticeLocation } from '../../../practice';
import { exerciseAt, nextLocation, practiceParams, practiceSet, SETS } from '../../../practice';
import { Disposer, h } from '../../kit/dom';
import type { SceneContext, SceneInstance } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import type { ExerciseView } from './exerciseView';
import { createExerciseView } from './exerciseView';
import { createPickers } from './pickers';
import { createProgressPanel } from './progressPanel';
import { createProgressStore } from './progressStore';

export const PRACTICE_TITLE = 'Practice';

/** Where the exercise stands, in a line above its title. */
function whereText(location: PracticeLocation): string {
  if (location.mode === 'single') return `Seed ${location.seed}`;
  const title = SETS.find((s) => s.id === location.set)?.title ?? location.set;
  const size = practiceSet(location.set, location.seed).items.length;
  return `${title}, exercise ${location.item + 1} of ${size} (set seed ${location.seed})`;
}

/** The URL's parameters of a location, without `scene` (the app adds it). */
function ownParams(location: PracticeLocation): Record<string, string> {
  const params = practiceParams(location);
  delete params.scene;
  return params;
}

export function buildPractice(
  host: HTMLElement,
  context: SceneContext,
  first: PracticeLocation,
): SceneInstance {
  const disposer = new Disposer();
  // The app gives a memory (typed answers per tab; progress in localStorage); an embedded
  // figure gives none, and keeps nothing in its host page's storage.
  const progress = createProgressStore(
    context.answers ? () => window.localStorage : undefined,
    window,
  );
  disposer.add(() => progress.destroy());
  const frame = createSceneFrame({
    title: PRACTICE_TITLE,
    intro: [
      'Compute it by hand, type your answer and check it: integers, fractions ($3/8$) and decimals ($0.375$) are read exactly. Each exercise comes from its seed, so the same link shows the same numbers on every screen.',
    ],
  });
  let location = first;
  let view: ExerciseView | undefined;
  const pickers = createPickers((to) => show(to, true));
  disposer.add(() => pickers.destroy());
  addControl(frame, ...pickers.controls);
  const main = h('div', { class: 'practice-area-main' });
  const aside = h('div', { class: 'practice-area-aside' });
  const panel = createProgressPanel(progress, (kind: KindId) =>
    show({ mode: 'single', kind, seed: location.seed }, true),
  );
  disposer.add(() => panel.destroy());
  aside.append(panel.element);
  frame.body.append(h('div', { class: 'practice-grid' }, main, aside));
  host.append(frame.element);

  function show(to: PracticeLocation, focus: boolean): void {
    view?.destroy();
    location = to;
    const exercise = exerciseAt(to);
    view = createExerciseView({
      exercise,
      where: whereText(to),
      progress,
      answers: context.answers,
      onNext: () => show(nextLocation(location), true),
    });
    main.append(view.element);
    aside.prepend(view.solution);
    pickers.show(to);
    panel.current(exercise.kind);
    context.setParams(ownParams(to));
    if (focus) view.focus();
  }
  show(first, false);

  return {
    // The matching exercise's drags can be undone (Ctrl+Z); the typed fields have their own.
    get history() {
      return view?.history;
    },
    destroy() {
      view?.destroy();
      disposer.dispose();
      frame.element.remove();
    },
  };
}
