/**
 * The practice scene (issue 17): for every kind, a seeded exercise is answered in the UI — a
 * malformed entry and a wrong one get their messages, the right one is accepted — its worked
 * solution shows the answer in `data-matrix="answer"`, and "See it live" opens the scene of the
 * exercise with the same numbers. The answers come from the core (src/practice, in Node) and,
 * for the seeds below, are also pinned to values worked out by hand, so the test is not
 * circular. Then: a drag that matches a curve, a set, Next, the pickers, progress kept and
 * forgotten, typed answers across a reload, "Practise this", and the embed.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Locator, Page } from '@playwright/test';
import type { Exercise, GridPart, KindId } from '../src/practice';
import { generateExercise, nextSeed, practiceSet } from '../src/practice';
import {
  expect,
  openApp,
  parseBmatrix,
  readMatrix,
  readNumbers,
  settled,
  sharedPageTest,
  storageThrows,
  test,
  texNumber,
} from './fixtures';

const EXERCISE = '.practice-exercise';
const status = (page: Page): Locator => page.locator(`${EXERCISE} .exercise-status`);
const cell = (page: Page, label: string): Locator =>
  page.locator(EXERCISE).getByRole('textbox', { name: label, exact: true });
const button = (page: Page, name: string): Locator =>
  page.getByRole('button', { name, exact: true });

const grids = (e: Exercise): GridPart[] => e.parts.filter((p): p is GridPart => p.kind === 'grid');
const answers = (part: GridPart): string[][] =>
  part.cells.map((row) => row.map((c) => String(c.answer)));
const numbers = (part: GridPart): number[][] =>
  part.cells.map((row) => row.map((c) => c.answer.toNumber()));

async function fill(page: Page, part: GridPart, values: readonly (readonly string[])[]) {
  for (const [i, row] of part.cells.entries())
    for (const [j, c] of row.entries()) await cell(page, c.label).fill(values[i]![j]!);
}

async function check(page: Page): Promise<void> {
  await button(page, 'Check').click();
  await settled(page);
}

/** The last bmatrix in a given's TeX (`G_h = [P1;…] = [numbers]` names its rows first). */
async function givenNumbers(page: Page, name: string): Promise<number[][]> {
  const tex = await page
    .locator(`${EXERCISE} [data-matrix="${name}"] annotation[encoding="application/x-tex"]`)
    .textContent();
  const last = (tex ?? '').lastIndexOf('\\begin{bmatrix}');
  return parseBmatrix((tex ?? '').slice(last)).map((row) => row.map(texNumber));
}

/** Numbers shown with 3 decimals equal exact values to half a unit of the last place. */
function expectShown(shown: readonly (readonly number[])[], exact: readonly (readonly number[])[]) {
  expect(shown.length).toBe(exact.length);
  shown.forEach((row, i) =>
    row.forEach((x, j) =>
      expect(Math.abs(x - exact[i]![j]!), `[${i}][${j}] ${x} vs ${exact[i]![j]}`).toBeLessThan(
        0.0005 + 1e-9,
      ),
    ),
  );
}

/** "(3.75, 1)" → [3.75, 1]. */
const pointOf = (text: string): number[] =>
  text
    .replace(/[()\s]/g, '')
    .split(',')
    .map(Number);

/**
 * The grid parts open now: a malformed entry and a wrong one get their messages (nothing is
 * counted, nothing typed is changed), then the right answers are accepted.
 */
async function answerGrids(page: Page, exercise: Exercise, parts: readonly GridPart[]) {
  const [first] = parts;
  if (!first) return;
  const right = answers(first);
  const firstLabel = first.cells[0]![0]!.label;
  const malformed = right.map((row) => [...row]);
  malformed[0]![0] = '3//8';
  await fill(page, first, malformed);
  await check(page);
  await expect(cell(page, firstLabel)).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator(`${EXERCISE} .cell-message`).first()).toHaveText(
    `${firstLabel}: “3//8” is not a number: type an integer (3), a fraction (3/8) or a decimal (0.375).`,
  );
  await expect(cell(page, firstLabel)).toHaveAccessibleDescription(/not read as a number/);
  await expect(status(page)).toHaveText(/could not be read.*Nothing was counted/);
  await expect(cell(page, firstLabel)).toHaveValue('3//8');

  // A wrong value: one more than the answer.
  const wrong = String(first.cells[0]![0]!.answer.toNumber() + 1);
  await cell(page, firstLabel).fill(wrong);
  await check(page);
  await expect(cell(page, firstLabel)).toHaveAttribute('aria-invalid', 'true');
  await expect(cell(page, firstLabel)).toHaveAccessibleDescription(/^not right/);
  await expect(page.locator(`${EXERCISE} [data-part="${first.id}"] .part-verdict`)).toContainText(
    new RegExp(`not right: ${firstLabel.replace(/[()/]/g, '\\$&')}`, 'i'),
  );
  await expect(status(page)).toHaveText(/^Not yet/);
  if (exercise.kind !== 'basis-matrix' || exercise.parts.length === 1)
    await expect(page.locator('.practice-live')).toBeHidden();

  for (const part of parts) await fill(page, part, answers(part));
  await check(page);
  for (const part of parts)
    for (const row of part.cells)
      for (const c of row) {
        await expect(cell(page, c.label)).not.toHaveAttribute('aria-invalid', /.*/);
        await expect(cell(page, c.label)).toHaveAccessibleDescription(/^right/);
      }
}

/** Opens the worked solution: its steps, and the answer laid out as it is filled. */
async function openSolution(page: Page, exercise: Exercise): Promise<void> {
  await button(page, 'Show the worked solution').click();
  const solution = page.locator('.practice-solution');
  await expect(solution).toBeVisible();
  await expect(solution.locator('.solution-steps > li')).toHaveCount(
    exercise.solution.steps.length,
  );
  const answerTex = await solution
    .locator('[data-matrix="answer"] annotation[encoding="application/x-tex"]')
    .textContent();
  // Every grid's answer, as the student fills it, in exact fractions.
  for (const part of grids(exercise)) {
    const tex = part.answerTex.slice(part.answerTex.lastIndexOf('\\begin{bmatrix}'));
    expect(answerTex).toContain(tex);
    expect(parseBmatrix(tex).map((r) => r.map(texNumber))).toEqual(numbers(part));
  }
  await expect(button(page, 'Hide the worked solution')).toHaveAttribute('aria-expanded', 'true');
}

/** Follows "See it live" through the app's navigation (no page load) to the exercise's scene. */
async function seeItLive(page: Page, exercise: Exercise, notice?: string): Promise<void> {
  await page.evaluate(() => ((window as { __stay?: number }).__stay = 1));
  await page.locator('.practice-live a').click();
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', exercise.live.scene);
  await page.waitForSelector('html[data-ready="true"]');
  expect(await page.evaluate(() => (window as { __stay?: number }).__stay)).toBe(1);
  // The scene took every parameter of the link (it would say what it refused).
  if (notice) await expect(page.locator('.notice > span')).toHaveText([notice]);
  else await expect(page.locator('.notice')).toHaveCount(0);
}

interface KindCase {
  readonly kind: KindId;
  readonly seed: number;
  /** Values worked out by hand for this seed (the core must agree). */
  readonly hand: (e: Exercise) => void;
  /** What the page shows of the exercise's givens. */
  readonly givens?: (page: Page, e: Exercise) => Promise<void>;
  /** Answering the parts that are not typed grids (choices), in order. */
  readonly choose?: (page: Page, e: Exercise) => Promise<void>;
  /** The live scene shows the exercise's numbers. */
  readonly live: (page: Page, e: Exercise) => Promise<void>;
  /** What the live scene says on opening, if anything (never a refusal). */
  readonly notice?: string;
}

const CASES: readonly KindCase[] = [
  {
    kind: 'power-basis',
    seed: 7,
    // C = [4 -4; -3 -4; -3 4; -3 1], t = 1/3: x = 4/27 - 3/9 - 3/3 - 3 = -113/27,
    // y = -4/27 - 4/9 + 4/3 + 1 = 47/27; T'(1/3) = [1/3 2/3 1 0]: x' = 4/3 - 2 - 3 = -11/3, y' = 0.
    hand: (e) => expect(grids(e).map(answers)).toEqual([[['-113/27', '47/27']], [['-11/3', '0']]]),
    givens: async (page) => {
      expect(await givenNumbers(page, 'C')).toEqual([
        [4, -4],
        [-3, -4],
        [-3, 4],
        [-3, 1],
      ]);
      await expect(page.locator(`${EXERCISE} [data-matrix="t"] annotation`)).toHaveText(
        't = \\frac{1}{3}',
      );
    },
    live: async (page, e) => {
      expect(await readNumbers(page, 'C')).toEqual([
        [4, -4],
        [-3, -4],
        [-3, 4],
        [-3, 1],
      ]);
      expectShown(await readNumbers(page, 'Q'), numbers(grids(e)[0]!));
      expectShown(await readNumbers(page, "Q'"), numbers(grids(e)[1]!));
    },
  },
  {
    kind: 'constraint-row',
    seed: 7,
    // Q''(1): T''(t) = [6t 2 0 0] at 1.
    hand: (e) => expect(grids(e).map(answers)).toEqual([[['6', '2', '0', '0']]]),
    live: async (page, e) => {
      const a = (await readMatrix(page, 'A')).map((r) => r.map(texNumber));
      expect(a).toContainEqual(numbers(grids(e)[0]!)[0]);
    },
  },
  {
    kind: 'basis-matrix',
    seed: 7,
    // Q(3/4), Q'(0), Q''(0), Q''(1/2): rows T(3/4) = [27/64 9/16 3/4 1], T'(0) = [0 0 1 0],
    // T''(0) = [0 2 0 0], T''(1/2) = [3 2 0 0]. Column 2 of M is the blending function of G2,
    // B2(t) = t - 3/4: it vanishes at 3/4 with B2'(0) = 1 and no curvature.
    hand: (e) =>
      expect(grids(e).map(answers)).toEqual([
        [
          ['27/64', '9/16', '3/4', '1'],
          ['0', '0', '1', '0'],
          ['0', '2', '0', '0'],
          ['3', '2', '0', '0'],
        ],
        [['0'], ['0'], ['1'], ['-3/4']],
      ]),
    choose: async (page) => {
      // The M part is gated: it opens once "a cubic" is checked right.
      await expect(page.locator('[data-part="M"]')).toHaveCount(0);
      await page.getByRole('radio', { name: /Yes:/ }).check();
      await check(page);
      await expect(status(page)).toHaveText(
        'Right so far: the next part is open; answer it and check again.',
      );
      await expect(page.locator('[data-part="M"]')).toBeVisible();
    },
    live: async (page, e) => {
      const [a, m] = grids(e);
      expect((await readMatrix(page, 'A')).map((r) => r.map(texNumber))).toEqual(numbers(a!));
      const shownM = (await readMatrix(page, 'M')).map((r) => r.map(texNumber));
      expect(shownM.map((r) => [r[1]!])).toEqual(numbers(m!));
    },
  },
  {
    kind: 'basis-matrix',
    seed: 1,
    // Q'(3/4), Q''(0), Q''(3/4), Q''(1): three second-derivative rows [6t 2 0 0] span only a
    // and b, so A is singular and there is no M part at all.
    hand: (e) => {
      expect(e.data.kind === 'basis-matrix' && e.data.singular).toBe(true);
      expect(e.parts.map((p) => p.id)).toEqual(['A', 'cubic']);
    },
    choose: async (page) => {
      await page.getByRole('radio', { name: /No cubic/ }).check();
    },
    live: async (page, e) => {
      expect((await readMatrix(page, 'A')).map((r) => r.map(texNumber))).toEqual(
        numbers(grids(e)[0]!),
      );
    },
  },
  {
    kind: 'hermite-point',
    seed: 7,
    // G_h = [3 2; 0 4; 3 1; -3 -3], t = 3/4: the Hermite weights are 5/32, 27/32, 3/64, -9/64,
    // so x = 15/32 + 9/64 + 27/64 = 33/32 and y = 10/32 + 108/32 + 3/64 + 27/64 = 133/32.
    hand: (e) => expect(grids(e).map(answers)).toEqual([[['33/32', '133/32']]]),
    givens: async (page) => {
      expect(await givenNumbers(page, 'G')).toEqual([
        [3, 2],
        [0, 4],
        [3, 1],
        [-3, -3],
      ]);
    },
    live: async (page, e) => {
      expect(await readNumbers(page, 'G')).toEqual([
        [3, 2],
        [0, 4],
        [3, 1],
        [-3, -3],
      ]);
      expectShown(await readNumbers(page, 'Q'), numbers(grids(e)[0]!));
    },
  },
  {
    kind: 'hermite-weights',
    seed: 7,
    // t = 1/3: 2t³ - 3t² + 1 = 20/27, -2t³ + 3t² = 7/27, t³ - 2t² + t = 4/27, t³ - t² = -2/27.
    hand: (e) => expect(grids(e).map(answers)).toEqual([[['20/27', '7/27', '4/27', '-2/27']]]),
    live: async (page, e) => {
      const shown = await page
        .locator('[data-figure="hermite"] .blending-plot .legend-value')
        .allTextContents();
      expectShown([shown.map((s) => Number(s.replace('=', '')))], numbers(grids(e)[0]!));
    },
  },
  {
    kind: 'bezier-hermite',
    seed: 7,
    // G_b = [4 7; 4 0; 1 5; 7 7]: R1 = 3(P2 - P1) = (0, -21), R4 = 3(P4 - P3) = (18, 6).
    hand: (e) =>
      expect(grids(e).map(answers)).toEqual([
        [
          ['0', '-21'],
          ['18', '6'],
        ],
      ]),
    live: async (page, e) => {
      const gh = await readNumbers(page, 'Gh', '[data-product="hermite-from-bezier"]');
      expect(gh.slice(2)).toEqual(numbers(grids(e)[0]!));
    },
  },
  {
    kind: 'bezier-hermite',
    seed: 1,
    // G_h = [0 3; 2 5; -6 1; 3 1]: P2 = P1 + R1/3 = (-2, 10/3), P3 = P4 - R4/3 = (1, 14/3).
    hand: (e) =>
      expect(grids(e).map(answers)).toEqual([
        [
          ['-2', '10/3'],
          ['1', '14/3'],
        ],
      ]),
    notice:
      'The geometry was given in Hermite terms; it is shown as the same curve’s Bezier points.',
    live: async (page, e) => {
      const g = await readNumbers(page, 'G', '.matrix-panel');
      expectShown(g.slice(1, 3), numbers(grids(e)[0]!));
    },
  },
  {
    kind: 'de-casteljau',
    seed: 7,
    // G_b = [4 1; 3 1; 0 0; 3 4], t = 1/4: P12 = (3/4)(4,1) + (1/4)(3,1) = (15/4, 1),
    // P23 = (9/4, 3/4), P34 = (3/4, 1); then P123 = (27/8, 15/16), P234 = (15/8, 13/16), Q = (3, 29/32).
    hand: (e) =>
      expect(grids(e).map(answers)).toEqual([
        [
          ['15/4', '1'],
          ['9/4', '3/4'],
          ['3/4', '1'],
        ],
        [
          ['27/8', '15/16'],
          ['15/8', '13/16'],
        ],
        [['3', '29/32']],
      ]),
    live: async (page, e) => {
      for (const [k, part] of grids(e).entries()) {
        const shown = await page
          .locator(`.casteljau-levels [data-level="${k + 1}"] .level-point`)
          .allTextContents();
        expectShown(shown.map(pointOf), numbers(part));
      }
    },
  },
  {
    kind: 'bernstein',
    seed: 7,
    // B_{2,5}(1/2) = C(5,2)/2^5 = 10/32 = 5/16; B_{i,n} peaks at i/n = 2/5.
    hand: (e) => expect(grids(e).map(answers)).toEqual([[['5/16']], [['2/5']]]),
    givens: async (page) => {
      await expect(page.locator(`${EXERCISE} [data-matrix="n"] annotation`)).toHaveText(
        /^\\displaystyle \{n = 5\},\\quad\\allowbreak \{i = 2\}$/,
      );
    },
    live: async (page) => {
      await expect(page.locator('[data-value="2"]')).toHaveText('0.313');
      await expect(page.locator('[data-max-t="2"]')).toHaveText('2/5');
    },
  },
  {
    kind: 'continuity',
    seed: 7,
    // P4 = (6, 3) but P5 = (7, 2): the segments do not even meet, so none of them holds.
    hand: (e) => {
      const [levels] = e.parts;
      expect(levels?.kind === 'choice' && levels.answer).toEqual(['none']);
    },
    choose: async (page) => {
      const none = page.getByRole('checkbox', { name: 'None of them' });
      const c0 = page.getByRole('checkbox', { name: /: the points coincide$/ });
      // A wrong choice first; then "None of them", which clears it (it goes alone).
      await c0.check();
      await check(page);
      await expect(page.locator('[data-part="levels"] .part-verdict')).toHaveText(
        /Not right: look again/,
      );
      await expect(status(page)).toHaveText(/^Not yet/);
      await none.check();
      await expect(c0).not.toBeChecked();
    },
    live: async (page) => {
      for (const level of ['C0', 'G1', 'C1', 'C2'])
        await expect(
          page.locator(`.continuity-badges .badge[data-level="${level}"]`),
        ).toHaveAttribute('data-holds', 'false');
    },
  },
  {
    kind: 'continuity',
    seed: 1,
    // C2 at P5 = P4 = (4, 5) after P2 = (1, 0), P3 = (5, 4): P6 = 2P4 - P3 = (3, 6) and
    // P7 = P2 + 4(P4 - P3) = (1, 0) + (-4, 4) = (-3, 4).
    hand: (e) =>
      expect(grids(e).map(answers)).toEqual([
        [
          ['3', '6'],
          ['-3', '4'],
        ],
      ]),
    live: async (page) => {
      for (const level of ['C0', 'G1', 'C1', 'C2'])
        await expect(
          page.locator(`.continuity-badges .badge[data-level="${level}"]`),
        ).toHaveAttribute('data-holds', 'true');
    },
  },
];

test.describe('every kind: answered, checked, solved, and seen live', () => {
  for (const c of CASES) {
    sharedPageTest(`${c.kind}, seed ${c.seed}`, async ({ page }) => {
      const exercise = generateExercise(c.kind, c.seed);
      c.hand(exercise);
      await openApp(page, `scene=practice&kind=${c.kind}&seed=${c.seed}`);
      await expect(page.locator(`${EXERCISE} .exercise-title`)).toHaveText(exercise.title);
      const names = await page
        .locator(`${EXERCISE} .exercise-givens [data-matrix]`)
        .evaluateAll((els) => els.map((el) => el.getAttribute('data-matrix')));
      expect(names).toEqual(exercise.givens.map((g) => g.name));
      await c.givens?.(page, exercise);
      // Nothing reveals the answer before a check or the solution.
      await expect(page.locator('.practice-live')).toBeHidden();
      await expect(page.locator('.practice-solution')).toBeHidden();

      await c.choose?.(page, exercise);
      const open = grids(exercise).filter((p) => !p.after);
      await answerGrids(page, exercise, open);
      if (!open.length) await check(page);
      // The gated part (M), now open, answered right too.
      const gated = grids(exercise).filter((p) => p.after);
      if (gated.length) {
        for (const part of gated) await fill(page, part, answers(part));
        await check(page);
      }
      await expect(status(page)).toHaveText(/^Right, all of it\./);
      await expect(page.locator('.practice-live')).toBeVisible();
      await expect(button(page, 'Next exercise →')).toHaveClass(/primary/);

      await openSolution(page, exercise);
      await seeItLive(page, exercise, c.notice);
      await c.live(page, exercise);
    });
  }
});

sharedPageTest(
  'decimals, unreduced fractions and a typographic minus are read exactly; a near miss gets a hint',
  async ({ page }) => {
    // t = 1/3: the weights 20/27, 7/27, 4/27, -2/27 repeat for ever in decimals.
    const exercise = generateExercise('hermite-weights', 7);
    const [weights] = grids(exercise);
    expect(answers(weights!)).toEqual([['20/27', '7/27', '4/27', '-2/27']]);
    await openApp(page, 'scene=practice&kind=hermite-weights&seed=7');
    const labels = ['weight of P1', 'weight of P4', 'weight of R1', 'weight of R4'];
    // Two decimals are not enough for a value that does not terminate: a hint, not the answer.
    await fill(page, weights!, [['0.74', '14/54', '0.148', '−2/27']]);
    await check(page);
    await expect(cell(page, labels[0]!)).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator(`${EXERCISE} .cell-message:visible`)).toHaveText([
      'weight of P1: not right. Close: a decimal needs at least 3 decimals here, or type the exact fraction.',
    ]);
    for (const label of labels.slice(1))
      await expect(cell(page, label)).toHaveAccessibleDescription(/^right/);
    // Rounded to the places typed, it is right; so are 14/54 (not reduced), 0.148 and −2/27.
    await cell(page, labels[0]!).fill('0.741');
    await check(page);
    for (const label of labels) {
      await expect(cell(page, label)).not.toHaveAttribute('aria-invalid', /.*/);
      await expect(cell(page, label)).toHaveAccessibleDescription(/^right/);
    }
    await expect(status(page)).toHaveText(/^Right, all of it\./);
    // Nothing typed was changed: the student's forms stay as typed.
    for (const [i, text] of ['0.741', '14/54', '0.148', '−2/27'].entries())
      await expect(cell(page, labels[i]!)).toHaveValue(text);
  },
);

sharedPageTest(
  'the fields are labelled by matrix, row and column, and Tab follows the rows',
  async ({ page }) => {
    const exercise = generateExercise('basis-matrix', 7);
    const [a] = grids(exercise);
    await openApp(page, 'scene=practice&kind=basis-matrix&seed=7');
    const order = a!.cells.flat().map((c) => c.label);
    expect(order.slice(0, 5)).toEqual([
      'A row 1 column 1',
      'A row 1 column 2',
      'A row 1 column 3',
      'A row 1 column 4',
      'A row 2 column 1',
    ]);
    // Each row is named by its constraint, primes as the lecture writes them (not apostrophes).
    await expect(page.locator(`${EXERCISE} [data-part="A"] .answer-row-label`)).toHaveText([
      'Q(3/4)',
      'Q′(0)',
      'Q″(0)',
      'Q″(1/2)',
    ]);
    // Each field is found by its accessible name (cell() asks for it), and Tab goes along the rows.
    await cell(page, order[0]!).focus();
    for (const label of order) {
      await expect(cell(page, label)).toBeFocused();
      await page.keyboard.press('Tab');
    }
  },
);

for (const view of [
  { name: 'beside the exercise at 1280×800', width: 1280, height: 800, mobile: false },
  { name: 'on a phone', width: 390, height: 844, mobile: true },
]) {
  test.describe(`the worked solution ${view.name}`, () => {
    test.use({
      viewport: { width: view.width, height: view.height },
      isMobile: view.mobile,
      hasTouch: view.mobile,
    });
    test('every step is in view: a wide one wraps after its = rather than scroll its result away', async ({
      page,
    }) => {
      await openApp(page, 'scene=practice&kind=hermite-point&seed=7');
      await button(page, 'Show the worked solution').click();
      await settled(page);
      const solution = page.locator('.practice-solution');
      const shown = solution.locator('.step-formula .tex-scroll:visible');
      // Step 2, T(3/4)·M_h = [row][M_h] = [weights], is wider than the column in both.
      await expect(solution.locator('.step-lines:visible')).not.toHaveCount(0);
      const overflow = await shown.evaluateAll((els) =>
        els.map((el) => el.scrollWidth - el.clientWidth),
      );
      expect(overflow.length).toBeGreaterThanOrEqual(3);
      for (const over of overflow) expect(over).toBeLessThanOrEqual(1);
      // The weights, step 2's result, are typeset where they can be read: every piece of its
      // lines ends inside the solution's box.
      const step2 = solution.locator('.solution-steps > li').nth(1);
      const outside = await step2.evaluate((li) => {
        const right = li.closest('.practice-solution')!.getBoundingClientRect().right;
        return [...li.querySelectorAll('.step-lines .katex-html > .base')].filter(
          (b) => b.getBoundingClientRect().right > right,
        ).length;
      });
      expect(outside).toBe(0);
      await expect(step2.locator('.step-lines:visible annotation').last()).toContainText(
        '\\frac{5}{32} & \\frac{27}{32} & \\frac{3}{64} & -\\frac{9}{64}',
      );
    });
  });
}

test.describe('projected at 1920×1080', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });
  test('the exercise, its small print and its worked solution are all in the larger type', async ({
    page,
  }) => {
    await page.addInitScript(() =>
      localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
    );
    await openApp(page, 'scene=practice&kind=basis-matrix&seed=7');
    await cell(page, 'A row 1 column 1').fill('1//');
    await check(page);
    await button(page, 'Show the worked solution').click();
    await settled(page);
    const px = (selector: string) =>
      page
        .locator(selector)
        .first()
        .evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
    const rem = await px('html');
    // 1.15rem for the exercise and the solution alike; the row names and messages 0.85 of it.
    const big = 1.15 * rem;
    expect(await px(EXERCISE)).toBeCloseTo(big, 1);
    expect(await px('.practice-solution .step-text')).toBeCloseTo(big, 1);
    expect(await px('.practice-solution > .part-title')).toBeCloseTo(0.95 * big, 1);
    expect(await px(`${EXERCISE} .answer-row-label`)).toBeCloseTo(0.85 * big, 1);
    expect(await px(`${EXERCISE} .cell-message:not(:empty)`)).toBeCloseTo(0.88 * big, 1);
  });
});

/** A handle's page position and a world → page map, from two point handles a known distance apart. */
async function worldToPage(
  page: Page,
  a: [number, number],
  b: [number, number],
  names: [string, string],
) {
  const box = async (name: string) => {
    const r = (await page.locator(`[data-handle="${name}"]`).boundingBox())!;
    return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
  };
  const [pa, pb] = [await box(names[0]), await box(names[1])];
  const scale = Math.hypot(pb.x - pa.x, pb.y - pa.y) / Math.hypot(b[0] - a[0], b[1] - a[1]);
  return (x: number, y: number) => ({ x: pa.x + (x - a[0]) * scale, y: pa.y - (y - a[1]) * scale });
}

test('matching: dragging each handle onto the target passes, counts, and the lab shows the target', async ({
  page,
}) => {
  const exercise = generateExercise('matching', 7);
  expect(exercise.data.kind === 'matching' && exercise.data.basis).toBe('bezier');
  const part = exercise.parts[0]!;
  if (part.kind !== 'match') throw new Error('a match part');
  // Seed 7's target and start, by hand from the snapshot: P1…P4.
  expect(part.target).toEqual([
    [3, 8],
    [6, 1],
    [6, 7],
    [8, 0],
  ]);
  expect(part.start).toEqual([
    [1, 6],
    [9, 3],
    [6, 4],
    [10, 2],
  ]);
  await openApp(page, 'scene=practice&kind=matching&seed=7');
  const score = page.locator('.match-score');
  await expect(score).toHaveAttribute('data-passed', 'false');
  const toPage = await worldToPage(page, [1, 6], [10, 2], ['P1', 'P4']);
  for (const [i, name] of ['P1', 'P2', 'P3', 'P4'].entries()) {
    const handle = page.locator(`[data-handle="${name}"]`);
    const r = (await handle.boundingBox())!;
    const [x, y] = part.target[i as 0];
    const to = toPage(x, y);
    await page.mouse.move(r.x + r.width / 2, r.y + r.height / 2);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 6 });
    await page.mouse.up();
    await settled(page);
  }
  await expect(score).toHaveAttribute('data-passed', 'true');
  await expect(score).toHaveText(
    /^It matches: the curves are at most [\d.]+ apart \(within 0\.283 passes\)\.$/,
  );
  await expect(status(page)).toHaveText(/^Right, all of it, at the first try\./);
  // Counted once, right at the first try.
  const row = page.locator('.progress-table tr', { hasText: 'Match the curve' });
  await expect(row.locator('td')).toHaveText(['1', '1']);
  // Undo takes one drag back; the curve no longer matches.
  await button(page, 'Undo: move P4').click();
  await expect(score).toHaveAttribute('data-passed', 'false');
  await page.keyboard.press('Control+Shift+Z');
  await expect(score).toHaveAttribute('data-passed', 'true');
  await expect(page.locator('.practice-live')).toBeVisible();
  await seeItLive(page, exercise);
  expect(await readNumbers(page, 'G')).toEqual(part.target.map((p) => [...p]));
});

sharedPageTest(
  'a set: item by item, Next and Previous, the URL naming each one',
  async ({ page }) => {
    const set = practiceSet('review', 7).items;
    await openApp(page, 'scene=practice&set=review&seed=7');
    const position = page.locator('.practice-position');
    await expect(position).toHaveText(`Exercise 1 of ${set.length}`);
    await expect(page.getByLabel('Set', { exact: true })).toHaveValue('review');
    await expect(page.locator(`${EXERCISE} .exercise-title`)).toHaveText(
      generateExercise(set[0]!.kind, set[0]!.seed).title,
    );
    await expect.poll(() => new URL(page.url()).searchParams.get('item')).toBe('1');
    await button(page, 'Next exercise →').click();
    await expect(position).toHaveText(`Exercise 2 of ${set.length}`);
    await expect(page.locator(`${EXERCISE} .exercise-title`)).toHaveText(
      generateExercise(set[1]!.kind, set[1]!.seed).title,
    );
    await expect(page.locator(`${EXERCISE} .exercise-title`)).toBeFocused();
    await expect.poll(() => new URL(page.url()).searchParams.get('item')).toBe('2');
    expect(new URL(page.url()).searchParams.get('set')).toBe('review');
    expect(new URL(page.url()).searchParams.get('seed')).toBe('7');
    await button(page, '← Previous').click();
    await expect(position).toHaveText(`Exercise 1 of ${set.length}`);
    await expect(button(page, '← Previous')).toHaveAttribute('aria-disabled', 'true');
    // The same URL opened afresh is the same exercise (what a projected link gives every student).
    await openApp(page, 'scene=practice&set=review&seed=7&item=2');
    await expect(position).toHaveText(`Exercise 2 of ${set.length}`);
    // Leaving the set keeps the exercise on the screen.
    await page.getByLabel('Set', { exact: true }).selectOption('');
    await expect.poll(() => new URL(page.url()).searchParams.get('kind')).toBe(set[1]!.kind);
    expect(new URL(page.url()).searchParams.get('seed')).toBe(String(set[1]!.seed));
    await expect(position).toBeHidden();
  },
);

sharedPageTest(
  'Next exercise, the kind picker and the seed field write the URL',
  async ({ page }) => {
    await openApp(page, 'scene=practice&kind=hermite-point&seed=7');
    const next = nextSeed('hermite-point', 7);
    await button(page, 'Next exercise →').click();
    await expect.poll(() => new URL(page.url()).searchParams.get('seed')).toBe(String(next));
    const after = generateExercise('hermite-point', next);
    expect(await givenNumbers(page, 'G')).toEqual(
      after.data.kind === 'hermite-point'
        ? after.data.g.map((r) => r.map((x) => x.toNumber()))
        : [],
    );
    await page.getByLabel('Exercise', { exact: true }).selectOption('bernstein');
    await expect.poll(() => new URL(page.url()).searchParams.get('kind')).toBe('bernstein');
    await expect(page.locator(`${EXERCISE} .exercise-title`)).toHaveText('Bernstein polynomials');
    const seed = page.getByLabel('Seed', { exact: true });
    await seed.fill('seven');
    await seed.press('Enter');
    await expect(seed).toHaveAttribute('aria-invalid', 'true');
    await expect(seed).toHaveAccessibleDescription(
      '“seven” is not a seed: a seed is a whole number from 0 to 4294967295.',
    );
    expect(new URL(page.url()).searchParams.get('seed')).toBe(String(next));
    await seed.fill('42');
    await seed.press('Enter');
    await expect.poll(() => new URL(page.url()).searchParams.get('seed')).toBe('42');
    await expect(seed).not.toHaveAttribute('aria-invalid', /.*/);
    // A bad URL is refused politely and the default exercise shown.
    await openApp(page, 'scene=practice&kind=hermite&seed=-1');
    await expect(page.locator('.notice')).toHaveCount(2);
    await expect(page.locator('.notice').first()).toContainText('seed=“-1” was ignored');
    await expect(page.getByLabel('Exercise', { exact: true })).toHaveValue('power-basis');
  },
);

test('progress: counted per kind, kept across a reload, forgotten on request; nothing else stored', async ({
  page,
}) => {
  const row = (name: string) => page.locator('.progress-table tr', { hasText: name }).locator('td');
  const e = generateExercise('hermite-point', 7);
  await openApp(page, 'scene=practice&kind=hermite-point&seed=7');
  await expect(row('A Hermite point')).toHaveText(['0', '0']);
  await fill(page, grids(e)[0]!, answers(grids(e)[0]!));
  await check(page);
  await expect(row('A Hermite point')).toHaveText(['1', '1']);
  // Checking again counts nothing more.
  await check(page);
  await expect(row('A Hermite point')).toHaveText(['1', '1']);
  // Another, wrong first: attempted, not right at the first try.
  await button(page, 'Next exercise →').click();
  const other = generateExercise('hermite-point', nextSeed('hermite-point', 7));
  await cell(page, 'Q(t) x').fill('1000');
  await check(page);
  await expect(row('A Hermite point')).toHaveText(['2', '1']);
  await fill(page, grids(other)[0]!, answers(grids(other)[0]!));
  await check(page);
  await expect(row('A Hermite point')).toHaveText(['2', '1']);
  // The solution of a third counts it as attempted.
  await button(page, 'Next exercise →').click();
  await button(page, 'Show the worked solution').click();
  await expect(row('A Hermite point')).toHaveText(['3', '1']);
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(row('A Hermite point')).toHaveText(['3', '1']);
  await expect(row('The power basis')).toHaveText(['0', '0']);
  const stored = await page.evaluate(() => Object.keys(localStorage));
  expect(stored).toEqual(['curves-lab:practice-progress']);

  await button(page, 'Forget my progress').click();
  await expect(button(page, 'Keep it')).toBeFocused();
  await button(page, 'Keep it').click();
  await expect(row('A Hermite point')).toHaveText(['3', '1']);
  await button(page, 'Forget my progress').click();
  await button(page, 'Yes, forget it').click();
  await expect(row('A Hermite point')).toHaveText(['0', '0']);
  await expect(page.locator('.progress-said')).toHaveText(
    'Your progress is forgotten: every count is back at 0.',
  );
  expect(
    await page.evaluate(() => localStorage.getItem('curves-lab:practice-progress')),
  ).toBeNull();
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(row('A Hermite point')).toHaveText(['0', '0']);
});

test('progress in storage that holds garbage or throws: a polite note, nothing logged', async ({
  page,
}) => {
  await page.addInitScript(() => {
    if (!sessionStorage.getItem('seeded')) {
      sessionStorage.setItem('seeded', '1');
      localStorage.setItem('curves-lab:practice-progress', '{"version":1,"kinds":');
    }
  });
  await openApp(page, 'scene=practice&kind=bernstein&seed=7');
  await expect(page.locator('.progress-note')).toHaveText(
    'Your saved progress could not be read, so it starts afresh.',
  );
  expect(
    await page.evaluate(() => localStorage.getItem('curves-lab:practice-progress')),
  ).toBeNull();
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.locator('.progress-note')).toBeHidden();
});

test('progress where storage throws (a sandboxed frame): counted for the visit, said so', async ({
  page,
}) => {
  await storageThrows(page, 'localStorage');
  const e = generateExercise('bernstein', 7);
  await openApp(page, 'scene=practice&kind=bernstein&seed=7');
  await expect(page.locator('.progress-note')).toHaveText(
    /does not let the page keep your progress.*counts for this visit only/,
  );
  for (const part of grids(e)) await fill(page, part, answers(part));
  await check(page);
  await expect(status(page)).toHaveText(/^Right, all of it, at the first try/);
  await expect(
    page.locator('.progress-table tr', { hasText: 'Bernstein polynomials' }).locator('td'),
  ).toHaveText(['1', '1']);
});

sharedPageTest(
  'a reload keeps what was typed, the marks of a check and the open solution',
  async ({ page }) => {
    const e = generateExercise('de-casteljau', 7);
    await openApp(page, 'scene=practice&kind=de-casteljau&seed=7');
    await cell(page, 'P12 x').fill('15/4');
    await cell(page, 'P12 y').fill('2');
    await cell(page, 'P23 x').fill('9//4');
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    await expect(cell(page, 'P12 x')).toHaveValue('15/4');
    await expect(cell(page, 'P12 y')).toHaveValue('2');
    await expect(cell(page, 'P23 x')).toHaveValue('9//4');
    await expect(cell(page, 'P12 y')).not.toHaveAttribute('aria-invalid', /.*/);
    await check(page);
    await button(page, 'Show the worked solution').click();
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    await expect(cell(page, 'P12 y')).toHaveAttribute('aria-invalid', 'true');
    await expect(cell(page, 'P12 x')).toHaveAccessibleDescription(/^right/);
    await expect(page.locator('.cell-message', { hasText: 'P23 x' })).toHaveText(
      /^P23 x: “9\/\/4” is not a number/,
    );
    await expect(page.locator('.practice-solution')).toBeVisible();
    await expect(page.locator('.practice-live')).toBeVisible();
    // Stepping away and back (the scene menu) finds the same.
    await page.locator('.scene-select').selectOption('lab');
    await page.waitForSelector('html[data-ready="true"]');
    await page.locator('.scene-select').selectOption('practice');
    await page.waitForSelector('html[data-ready="true"]');
    expect(new URL(page.url()).searchParams.get('kind')).toBe('de-casteljau');
    await expect(cell(page, 'P23 x')).toHaveValue('9//4');
    void e;
  },
);

sharedPageTest(
  '"Practise this" in a lecture scene opens its exercises through the app',
  async ({ page }) => {
    await openApp(page, 'scene=constraints');
    await page.evaluate(() => ((window as { __stay?: number }).__stay = 1));
    await expect(page.locator('.scene-practice')).toHaveText(
      'Practise this: a constraint as a row · M from four constraints',
    );
    await page.getByRole('link', { name: 'M from four constraints' }).click();
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'practice');
    await page.waitForSelector('html[data-ready="true"]');
    expect(await page.evaluate(() => (window as { __stay?: number }).__stay)).toBe(1);
    await expect(page.getByLabel('Exercise', { exact: true })).toHaveValue('basis-matrix');
    await expect.poll(() => new URL(page.url()).searchParams.get('seed')).toBe('1');
    // Back returns to the scene it came from.
    await page.goBack();
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'constraints');
    for (const [scene, kinds] of [
      ['cubic', ['power-basis']],
      ['hermite', ['hermite-point']],
      ['blending', ['hermite-weights']],
      ['continuity', ['continuity']],
      ['bezier', ['bezier-hermite', 'de-casteljau']],
      ['bernstein', ['bernstein']],
      ['lab', ['matching']],
    ] as const) {
      await openApp(page, `scene=${scene}`);
      const hrefs = await page
        .locator('.scene-practice a')
        .evaluateAll((as) => as.map((a) => a.getAttribute('href')));
      expect(hrefs, scene).toEqual(kinds.map((k) => `?scene=practice&kind=${k}`));
    }
  },
);

test.describe('embedded', () => {
  const pages = new Map<string, string>();
  let server: Server | undefined;
  let hostOrigin = '';
  test.beforeAll(async () => {
    // A course page on another origin (the app's own port is the figure's).
    server = createServer((req, res) => {
      const body = pages.get((req.url ?? '').split('?')[0] ?? '');
      if (body === undefined) res.writeHead(404).end();
      else res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(body);
    });
    await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
    hostOrigin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  });
  test.afterAll(async () => {
    await new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve()));
  });

  test('<curves-figure scene="practice" kind seed>: answered, kept nowhere, and seen live in place', async ({
    page,
  }) => {
    const script = new URL('embed/curves-figure.js', test.info().project.use.baseURL).href;
    pages.set(
      '/course.html',
      `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title></head>
<body><h1>Exercise</h1><curves-figure scene="practice" kind="hermite-point" seed="7"></curves-figure>
<script type="module" src="${script}"></script></body></html>`,
    );
    await page.goto(`${hostOrigin}/course.html`);
    await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
    const figure = page.locator('curves-figure');
    await figure.evaluate((el) => (el as unknown as { ready: Promise<void> }).ready);
    const e = generateExercise('hermite-point', 7);
    await expect(figure.locator('.exercise-title')).toHaveText(e.title);
    expect(await givenNumbers(page, 'G')).toEqual([
      [3, 2],
      [0, 4],
      [3, 1],
      [-3, -3],
    ]);
    await expect(figure.locator('.progress-note')).toHaveText(
      'An exercise embedded in a course page keeps no record in that page: open it in Curves Lab to keep your progress.',
    );
    await figure.getByRole('textbox', { name: 'Q(t) x', exact: true }).fill('33/32');
    await figure.getByRole('textbox', { name: 'Q(t) y', exact: true }).fill('4.15625');
    await figure.getByRole('button', { name: 'Check', exact: true }).click();
    await expect(figure.locator('.exercise-status')).toHaveText(
      /^Right, all of it, at the first try/,
    );
    await expect(
      figure.locator('.progress-table tr', { hasText: 'A Hermite point' }).locator('td'),
    ).toHaveText(['1', '1']);
    // The course page's storage is the host's: the figure wrote nothing into it.
    expect(await page.evaluate(() => [localStorage.length, sessionStorage.length])).toEqual([0, 0]);
    // Next: the figure's attributes name the new exercise.
    const changed = figure.evaluate(
      (el) =>
        new Promise<string>((r) =>
          el.addEventListener('change', () => r(el.getAttribute('seed') ?? ''), { once: true }),
        ),
    );
    await figure.getByRole('button', { name: 'Next exercise →', exact: true }).click();
    expect(await changed).toBe(String(nextSeed('hermite-point', 7)));
    await expect(figure).toHaveAttribute('kind', 'hermite-point');
    // Back to seed 7 from outside, solution, and "See it live": the Hermite curve, here.
    await figure.evaluate((el) => el.setAttribute('seed', '7'));
    await expect(figure.locator('.exercise-where')).toHaveText('Seed 7');
    await figure.getByRole('button', { name: 'Show the worked solution', exact: true }).click();
    await figure.locator('.practice-live a').click();
    await expect(figure).toHaveAttribute('scene', 'hermite');
    await expect(figure).toHaveAttribute('g', '3,2;0,4;3,1;-3,-3');
    await expect(figure).toHaveAttribute('t', '0.75');
    await figure.evaluate((el) => (el as unknown as { ready: Promise<void> }).ready);
    const q = await figure
      .locator('[data-matrix="Q"] annotation[encoding="application/x-tex"]')
      .first()
      .textContent();
    expect(parseBmatrix(q ?? '')).toEqual([['1.031', '4.156']]);
    expect(page.url()).toBe(`${hostOrigin}/course.html`);
  });

  test('embed.html?scene=practice&kind=…&seed=…: the same exercise, answered', async ({ page }) => {
    await page.goto(
      new URL('embed.html?scene=practice&kind=bernstein&seed=7', test.info().project.use.baseURL)
        .href,
    );
    await page.waitForSelector('html[data-ready="true"]');
    const figure = page.locator('curves-figure');
    await expect(figure.locator('.exercise-title')).toHaveText('Bernstein polynomials');
    await figure.getByRole('textbox', { name: 'B(2,5) at t = 1/2', exact: true }).fill('0.3125');
    await figure
      .getByRole('textbox', { name: 't where B(2,5) is largest', exact: true })
      .fill('0,4');
    await figure.getByRole('button', { name: 'Check', exact: true }).click();
    await expect(figure.locator('.exercise-status')).toHaveText(/^Right, all of it/);
  });
});

test.describe('TeX export', () => {
  test.use({ permissions: ['clipboard-read', 'clipboard-write'] });
  test('copies the exercise’s givens for a worksheet, never its answers', async ({ page }) => {
    await openApp(page, 'scene=practice&kind=hermite-point&seed=7');
    await page.evaluate(() => navigator.clipboard.writeText(''));
    await page.locator('.tex-toggle').click();
    await page.locator('[data-export="tex-plain"]').click();
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).not.toBe('');
    const tex = await page.evaluate(() => navigator.clipboard.readText());
    expect(tex).toContain('\\mathbf{G}_h');
    expect(tex).toContain('-3 & -3');
    expect(tex).toContain('t &= \\frac{3}{4}');
    expect(tex).not.toContain('33');
  });
});
