/**
 * One exercise on the page: its title and prompt, the givens typeset in `data-matrix`
 * elements, the parts to answer (only those open now: a gated part appears once its gate is
 * answered right), Check, the worked solution on request, "See it live" once the exercise is
 * solved or its solution is open, and a polite status that says how the check went. Every
 * entry is kept in the tab's answer memory as it is typed; checks and solutions are counted
 * in the progress store.
 */
import type {
  Exercise,
  ExerciseResponse,
  ExerciseVerdict,
  Part,
  PartResponse,
} from '../../../practice';
import {
  checkExercise,
  exerciseState,
  initiallyOpen,
  recordCheck,
  recordSolutionShown,
} from '../../../practice';
import type { TexEquation } from '../../../tex/latex';
import { appendChildren, Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import type { FigureTheme } from '../../kit/figureTheme';
import type { AnswerMemory } from '../../kit/scene';
import { appendTexText } from '../../kit/texText';
import type { UndoHistory } from '../../kit/undoHistory';
import { createChoicePart } from './choicePart';
import { createGridPart } from './gridPart';
import type { MatchView } from './matchPart';
import { createMatchPart } from './matchPart';
import type { PartCallbacks, PartView } from './partView';
import { freshId } from './partView';
import type { ProgressStore } from './progressStore';
import type { SavedAnswers } from './savedAnswers';
import { createAnswerKeeper } from './savedAnswers';
import type { SolutionView } from './solutionView';
import { createSolutionView } from './solutionView';
import { typesetWrapping } from './wrapTex';

export interface ExerciseViewOptions {
  readonly exercise: Exercise;
  /** "Seed 7", "Review, exercise 3 of 10 (seed 7)". */
  readonly where: string;
  readonly progress: ProgressStore;
  /** The tab's memory of typed answers (absent in the embed: nothing is kept). */
  readonly answers: AnswerMemory | undefined;
  /** The scheme the matching figure draws in (the scene's). */
  readonly theme: FigureTheme;
  onNext(): void;
}

export interface ExerciseView {
  /** The exercise: prompt, givens, parts, actions. */
  readonly element: HTMLElement;
  /** The worked solution (hidden until asked for); the scene places it beside the exercise. */
  readonly solution: HTMLElement;
  /** The matching part's undo history, when there is one. */
  readonly history: UndoHistory | undefined;
  /** Moves the focus to the exercise's title (after "Next exercise"). */
  focus(): void;
  destroy(): void;
}

/** `\mathbf{C} = …` as the TeX export's equation: its name, and what it equals. */
function givenEquation(tex: string): TexEquation {
  const at = tex.indexOf(' = ');
  return at < 0 ? { symbol: tex, tex: '' } : { symbol: tex.slice(0, at), tex: tex.slice(at + 3) };
}

function givensElement(exercise: Exercise): HTMLElement {
  const element = h(
    'div',
    { class: 'exercise-givens' },
    ...exercise.givens.map((given) => {
      const el = h('div', { class: 'practice-given', 'data-matrix': given.name });
      typesetWrapping(el, given.tex);
      return el;
    }),
  );
  // TeX exports the givens (a worksheet's numbers), never the answers.
  if (exercise.givens.length)
    registerTexSource(element, () => exercise.givens.map((g) => givenEquation(g.tex)));
  return element;
}

/** The link to the scene in this exercise's state, as the app writes its URLs (`,` and `;` plain). */
export function liveHref(exercise: Exercise): string {
  const query = new URLSearchParams(exercise.live.params).toString();
  return `?${query.replace(/%2C/gi, ',').replace(/%3B/gi, ';')}`;
}

/** What the status says after a check. */
function checkWords(
  exercise: Exercise,
  verdict: ExerciseVerdict,
  before: ExerciseVerdict | undefined,
  firstTry: boolean,
): string {
  if (verdict.solved) {
    return firstTry
      ? 'Right, all of it, at the first try. On to the next exercise when you are ready.'
      : 'Right, all of it. On to the next exercise when you are ready.';
  }
  const opened = verdict.open.filter(
    (id) => !(before?.open ?? initiallyOpen(exercise)).includes(id),
  );
  const rest = restWords(exercise, verdict);
  // The part opens above this line (between the parts and Check), so no "below".
  if (opened.length)
    return verdict.anyWrong || verdict.anyMalformed
      ? `The next part is open. ${rest}`
      : 'Right so far: the next part is open; answer it and check again.';
  return rest;
}

/** What the status says of a check that neither solved the exercise nor opened a part. */
function restWords(exercise: Exercise, verdict: ExerciseVerdict): string {
  if (!verdict.anyEntered) {
    return exercise.kind === 'matching'
      ? 'Drag the handles of your curve onto the faint band first.'
      : 'Type or choose your answers first: integers, fractions such as 3/8, or decimals such as 0.375.';
  }
  if (verdict.anyMalformed)
    return 'Some entries could not be read: see the messages under them. Nothing was counted.';
  if (verdict.anyWrong)
    return 'Not yet: what is marked ✗ is not right. Correct it and check again, or open the worked solution.';
  return exercise.kind === 'matching'
    ? 'Not yet: the hint above says where the curves are furthest apart.'
    : 'Right so far. Some answers are still to come.';
}

/** A part's view, built from what the tab kept of it. */
function partView(
  part: Part,
  saved: SavedAnswers,
  callbacks: PartCallbacks,
  onPass: () => void,
  theme: FigureTheme,
): PartView | MatchView {
  if (part.kind === 'grid') return createGridPart(part, saved.cells[part.id], callbacks);
  if (part.kind === 'choice') return createChoicePart(part, saved.chosen[part.id], callbacks);
  return createMatchPart(part, saved.geometry, { ...callbacks, onPass }, theme);
}

interface ExerciseDom {
  readonly element: HTMLElement;
  readonly title: HTMLElement;
  readonly partsArea: HTMLElement;
  readonly status: HTMLElement;
  readonly check: HTMLButtonElement;
  readonly reveal: HTMLButtonElement;
  readonly next: HTMLButtonElement;
  readonly live: HTMLElement;
}

/** The exercise's page: head, prompt, givens, the parts' place, the actions, status, live link. */
function exerciseDom(exercise: Exercise, where: string, solutionId: string): ExerciseDom {
  const title = h('h2', {
    class: 'exercise-title',
    id: freshId('exercise-title'),
    tabindex: '-1',
    text: exercise.title,
  });
  const partsArea = h('div', { class: 'exercise-parts' });
  const status = h('p', { class: 'exercise-status', role: 'status', 'aria-live': 'polite' });
  const check = h('button', { type: 'button', class: 'chip primary', text: 'Check' });
  const reveal = h('button', {
    type: 'button',
    class: 'chip',
    'aria-expanded': 'false',
    'aria-controls': solutionId,
    text: 'Show the worked solution',
  });
  const next = h('button', { type: 'button', class: 'chip', text: 'Next exercise →' });
  const live = h(
    'p',
    { class: 'practice-live', hidden: true },
    h('a', { class: 'chip', href: liveHref(exercise), text: `${exercise.live.label} →` }),
  );
  const element = h(
    'section',
    { class: 'part practice-exercise', 'aria-labelledby': title.id },
    h('div', { class: 'exercise-head' }, title, h('p', { class: 'exercise-where', text: where })),
    appendTexText(h('p', { class: 'exercise-prompt' }), exercise.prompt),
    givensElement(exercise),
    partsArea,
    h('div', { class: 'exercise-actions' }, check, reveal, next),
    status,
    live,
  );
  return { element, title, partsArea, status, check, reveal, next, live };
}

/** The parts' views, built when first open, in the exercise's order inside `area`. */
function createPartViews(
  exercise: Exercise,
  area: HTMLElement,
  make: (part: Part) => PartView | MatchView,
) {
  const views = new Map<string, PartView | MatchView>();
  return {
    /** Builds, shows and hides the parts so that exactly those in `open` are on the page. */
    open(open: readonly string[]): void {
      for (const part of exercise.parts) {
        const shown = open.includes(part.id);
        let view = views.get(part.id);
        if (shown && !view) views.set(part.id, (view = make(part)));
        if (!view) continue;
        view.element.hidden = !shown;
        // In the exercise's order, whichever opened first.
        appendChildren(area, view.element);
      }
    },
    responses: (): [string, PartResponse | undefined][] =>
      [...views].map(([id, view]) => [id, view.response()]),
    show(verdict: ExerciseVerdict): void {
      for (const [id, view] of views) view.show(verdict.parts.find((p) => p.part === id));
    },
    history: (): UndoHistory | undefined =>
      [...views.values()].find((v): v is MatchView => 'history' in v)?.history,
    destroy(): void {
      for (const view of views.values()) view.destroy();
    },
  };
}

export function createExerciseView(options: ExerciseViewOptions): ExerciseView {
  const { exercise, progress } = options;
  const disposer = new Disposer();
  const kept = createAnswerKeeper(options.answers, exercise);
  const solution: SolutionView = createSolutionView(exercise);
  const dom = exerciseDom(exercise, options.where, solution.id);
  let verdict: ExerciseVerdict | undefined;
  const parts = createPartViews(exercise, dom.partsArea, (part) =>
    partView(part, kept.get(), callbacks, () => runCheck(true), options.theme),
  );
  const remember = (): void => kept.keep(parts.responses());
  const showLive = (): void => {
    dom.live.hidden = !(verdict?.solved || solution.isOpen);
  };

  /** Checks every open part: the marks, the parts a gate opens, and (counted) the progress. */
  const runCheck = (count: boolean): void => {
    const before = verdict;
    const stateBefore = exerciseState(progress.get(), exercise.kind, exercise.seed);
    const now = checkExercise(exercise, Object.fromEntries(parts.responses()) as ExerciseResponse);
    verdict = now;
    parts.open(now.open);
    parts.show(now);
    if (count) {
      const firstTry = stateBefore !== 'missed' && stateBefore !== 'solved';
      progress.set(recordCheck(progress.get(), exercise, now));
      dom.status.textContent = checkWords(exercise, now, before, firstTry);
      remember();
      kept.mark({ checked: true });
    }
    dom.next.classList.toggle('primary', now.solved);
    dom.check.classList.toggle('primary', !now.solved);
    showLive();
  };
  const callbacks: PartCallbacks = { onEdit: remember, onSubmit: () => runCheck(true) };

  const showSolution = (open: boolean, count: boolean): void => {
    if (open) solution.open();
    else solution.element.hidden = true;
    dom.reveal.setAttribute('aria-expanded', String(open));
    dom.reveal.textContent = open ? 'Hide the worked solution' : 'Show the worked solution';
    if (count && open) progress.set(recordSolutionShown(progress.get(), exercise));
    if (count) kept.mark({ solution: open });
    showLive();
  };

  disposer.listen(dom.check, 'click', () => runCheck(true));
  disposer.listen(dom.next, 'click', () => options.onNext());
  disposer.listen(dom.reveal, 'click', () => showSolution(!solution.isOpen, true));

  // What the tab kept: the entries, the marks of a check (counted once, already), the solution.
  parts.open(initiallyOpen(exercise));
  if (kept.get().checked) runCheck(false);
  if (kept.get().solution) showSolution(true, false);

  return {
    element: dom.element,
    solution: solution.element,
    get history() {
      return parts.history();
    },
    focus: () => dom.title.focus(),
    destroy() {
      disposer.dispose();
      parts.destroy();
      solution.destroy();
      dom.element.remove();
    },
  };
}
