/**
 * Practice on paper, from the practice core alone (src/practice): a sheet of a set's exercises
 * (or of one exercise) with empty boxes laid out as the matrices the answers fill, and its
 * answer key with the worked solutions. The same URL (`set`, `seed`, or `kind`, `seed`) gives
 * the same exercises, with the same numbers, as the practice scene shows on screen.
 */
import type { ChoicePart, Exercise, GridPart, MatchPart, Part } from '../../../practice';
import {
  exerciseAt,
  generateExercise,
  practiceParams,
  practiceSet,
  readPracticeLocation,
} from '../../../practice';
import type { PracticeLocation } from '../../../practice';
import { answerGridTex } from '../../../tex/paperTex';
import { h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import type { Block } from './paperPages';

export interface PracticePaper {
  /** "Review — practice sheet, seed 7". */
  readonly title: string;
  readonly blocks: Block[];
  readonly messages: readonly string[];
}

interface SheetItem {
  readonly exercise: Exercise;
  /** Its own address on screen (`item=k` in a set). */
  readonly params: Record<string, string>;
}

function sheetItems(location: PracticeLocation): SheetItem[] {
  if (location.mode === 'single')
    return [{ exercise: exerciseAt(location), params: practiceParams(location) }];
  return practiceSet(location.set, location.seed).items.map((item, i) => ({
    exercise: generateExercise(item.kind, item.seed),
    params: practiceParams({ ...location, item: i }),
  }));
}

const texBlock = (tex: string, cls: string): HTMLElement => {
  const el = h('div', { class: cls });
  renderTex(el, tex, true);
  return el;
};

const prose = (text: string, cls: string): HTMLElement =>
  appendTexText(h('p', { class: cls }), text);

/** The sentence a gated part opens with: it is to be answered only after the right choice. */
function gateText(exercise: Exercise, part: Part): string | undefined {
  const gate = part.after;
  if (!gate) return undefined;
  const before = exercise.parts.find((p) => p.id === gate.part);
  const option =
    before?.kind === 'choice' ? before.options.find((o) => o.id === gate.option) : undefined;
  return option ? `If your answer above is “${option.label}”:` : undefined;
}

function gridBlank(part: GridPart): HTMLElement {
  return texBlock(
    answerGridTex({
      lhsTex: part.lhsTex,
      rows: part.cells.length,
      columns: part.cells[0]?.length ?? 0,
      rowLabels: part.rowLabels,
      columnLabels: part.columnLabels,
    }),
    'paper-answer-grid',
  );
}

function choiceBlank(part: ChoicePart): HTMLElement {
  const mark = part.multiple ? '☐' : '○';
  return h(
    'ul',
    { class: 'paper-choices' },
    ...part.options.map((o) =>
      appendTexText(h('li', {}, h('span', { class: 'paper-box', text: mark }), ' '), o.label),
    ),
  );
}

/** A match is answered by hand on a live curve: paper says where, in place of its prompt (a drag). */
function matchBlank(part: MatchPart): HTMLElement {
  void part;
  return h('p', {
    class: 'paper-text paper-screen-only-task',
    text: 'This one is answered on screen, by bringing the handles of a curve onto a target: open the sheet’s page (the code at the foot of the page) and try it there.',
  });
}

function partBlock(exercise: Exercise, part: Part): Block {
  const element = h('div', { class: 'paper-part' });
  const gate = gateText(exercise, part);
  if (gate) element.append(h('p', { class: 'paper-gate', text: gate }));
  if (part.kind !== 'match') element.append(prose(part.prompt, 'paper-part-prompt'));
  element.append(
    part.kind === 'grid'
      ? gridBlank(part)
      : part.kind === 'choice'
        ? choiceBlank(part)
        : matchBlank(part),
  );
  return { element };
}

function solutionBlocks(exercise: Exercise): Block[] {
  const steps = exercise.solution.steps.map((step, i): Block => {
    const element = h(
      'div',
      { class: 'paper-step' },
      h('span', { class: 'paper-step-number', text: `${i + 1}.` }),
      prose(step.text, 'paper-step-text'),
    );
    if (step.tex) element.append(texBlock(step.tex, 'paper-step-tex'));
    return { element };
  });
  const answer = h(
    'div',
    { class: 'paper-key-answer' },
    h('p', { class: 'paper-key-answer-title', text: 'The answer' }),
    texBlock(exercise.solution.answerTex, 'paper-equation'),
  );
  return [
    {
      element: h('h3', { class: 'paper-subheading', text: 'Worked solution' }),
      keepWithNext: true,
    },
    ...steps,
    { element: answer },
  ];
}

const liveQuery = (params: Record<string, string>): string =>
  new URLSearchParams(params).toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');

function exerciseBlocks(item: SheetItem, number: number, key: boolean): Block[] {
  const { exercise } = item;
  const head = h(
    'header',
    { class: 'paper-exercise-head' },
    h('h2', { class: 'paper-heading', text: `${number}. ${exercise.title}` }),
    h('p', { class: 'paper-exercise-where', text: `On screen: ?${liveQuery(item.params)}` }),
  );
  const givens = exercise.givens.map((g): Block => ({
    element: texBlock(g.tex, 'paper-equation paper-given'),
  }));
  return [
    { element: head, keepWithNext: true },
    { element: prose(exercise.prompt, 'paper-text'), keepWithNext: givens.length > 0 },
    ...givens,
    ...(key ? solutionBlocks(exercise) : exercise.parts.map((p) => partBlock(exercise, p))),
  ];
}

/** The sheet (or with `key=1` its answer key) that a practice URL names. */
export function practicePaper(params: URLSearchParams): PracticePaper {
  const { location, messages } = readPracticeLocation(params);
  const key = params.get('key') === '1';
  const items = sheetItems(location);
  const name =
    location.mode === 'set'
      ? `${practiceSet(location.set, location.seed).title}, seed ${location.seed}`
      : `${items[0]!.exercise.title}, seed ${location.seed}`;
  const title = `Practice: ${name}${key ? ' — answer key' : ''}`;
  const intro = key
    ? 'Worked solutions, step by step, in exact fractions. The sheet with the same seed has the same numbers.'
    : 'Write each answer into its box, exactly: an integer, a fraction such as 3/8, or a decimal such as 0.375 (a value that does not end, such as 1/3, to at least three places: 0.333).';
  const head = h(
    'header',
    { class: 'paper-scene-head' },
    h('p', {
      class: 'paper-kicker',
      text: key ? 'Curves Lab · Answer key' : 'Curves Lab · Practice sheet',
    }),
    h('h1', { class: 'paper-title', text: name }),
  );
  const blocks: Block[] = [
    { element: head, keepWithNext: true },
    { element: h('p', { class: 'paper-text', text: intro }) },
  ];
  if (!key)
    blocks.push({
      element: h(
        'p',
        { class: 'paper-name-line' },
        h('span', { text: 'Name' }),
        h('span', { class: 'paper-fill' }),
        h('span', { text: 'Date' }),
        h('span', { class: 'paper-fill paper-fill-short' }),
      ),
    });
  items.forEach((item, i) => blocks.push(...exerciseBlocks(item, i + 1, key)));
  return { title, blocks, messages };
}
