/**
 * What the continuity scene says about one joint: the sentence naming what is held, the
 * badges (which of C0, G1, C1, G2, C2 hold now, from the math core's continuityAt), and the
 * table of both sides' Q, Q', Q'' at the joint with their gaps.
 */
import type { ContinuityLevel, JointReport, JointValues } from '../../../math';
import {
  CONTINUITY_LEVELS,
  enforcedRows,
  formatDecimal,
  formatPoint,
  formatShowingSign,
} from '../../../math';
import { enforcedEndRows } from '../../../math/segmentChain';
import { appendChildren, h } from '../../kit/dom';
import { appendTexText, onScreen } from '../../kit/texText';
import type { Prose, ScreenWords } from '../../kit/texText';
import type { ChainBasis, LevelChoice } from './chainState';
import { rowLabel } from './chainState';

/** Each level in the slide's words. */
export const LEVEL_MEANING: Readonly<Record<ContinuityLevel, string>> = {
  C0: 'the points coincide; the velocities need not',
  G1: 'the points coincide and the velocities have the same direction',
  C1: 'the points and the velocities coincide',
  G2: 'G1, and the curvature is the same on both sides',
  C2: 'the points, the velocities and the accelerations coincide',
};

/** "P5" → "P_{5}". */
const tex = (label: string): string => `${label[0]}_{${label.slice(1)}}`;

/**
 * One sentence naming what is held at joint j (0-based: segment j + 1 meets segment j + 2),
 * in the names of that joint's points, and one on who follows whom when a point is dragged.
 */
export function heldSentences(
  level: LevelChoice,
  basis: ChainBasis,
  j: number,
  n = 2,
): { held: string; rule: Prose } {
  const a = (row: number): string => tex(rowLabel(basis, j, row));
  const b = (row: number): string => tex(rowLabel(basis, j + 1, row));
  const first = `segment ${j + 1}`;
  const second = `segment ${j + 2}`;
  if (level === 'none') {
    return {
      held: `Nothing is held: each segment is its own cubic, so ${second} need not even start where ${first} ends.`,
      rule: [
        onScreen(
          'Pick a level and watch the segments snap together.',
          'With a level chosen, the segments snap together.',
        ),
      ],
    };
  }
  const bez = basis === 'bezier';
  // Bezier P4, P3, P2 (a's end rows) and P5, P6, P7 (b's start rows); Hermite P4, R4 and P5, R5.
  const [a4, a3, a2] = bez ? [a(3), a(2), a(1)] : [a(1), a(3), a(2)];
  const [b1, b2, b3] = bez ? [b(0), b(1), b(2)] : [b(0), b(2), b(3)];
  const joint = `$${b1} = ${a4}$`;
  const held: Record<ContinuityLevel, string> = {
    C0: `Held at every joint: ${joint} — ${second} starts where ${first} ends, with whatever velocity.`,
    G1: bez
      ? `Held at every joint: ${joint} and $${b2}$ on the ray from $${a3}$ through $${a4}$ — the velocities share a direction, not a length.`
      : `Held at every joint: ${joint} and $${b2} = \\lambda ${a3}$ with $\\lambda > 0$ — the tangents share a direction, not a length.`,
    C1: bez
      ? `Held at every joint: ${joint} and $${b2} - ${b1} = ${a4} - ${a3}$, so the velocities $3(${b2} - ${b1})$ and $3(${a4} - ${a3})$ coincide.`
      : `Held at every joint: ${joint} and $${b2} = ${a3}$ — the points and the tangents coincide.`,
    G2: `Held at every joint: G1 and the same curvature $\\kappa = \\frac{Q' \\times Q''}{|Q'|^3}$ on both sides — the bend matches, the speed need not.`,
    C2: bez
      ? `Held at every joint: C1 and $${b3} - 2${b2} + ${b1} = ${a4} - 2${a3} + ${a2}$, so the accelerations $Q''$ coincide too.`
      : `Held at every joint: C1 and $Q_{${j + 1}}''(1) = Q_{${j + 2}}''(0)$, so the accelerations coincide too.`,
  };
  // The joint point itself is one shared handle once a level holds: name only the others.
  const names = (rows: readonly number[], segment: number, skip: number): string => {
    const shown = rows.filter((r) => r !== skip);
    const list = shown.map((r) => `$${tex(rowLabel(basis, segment, r))}$`).join(', ');
    return `${list} ${shown.length === 1 ? 'moves' : 'move'}`;
  };
  const neighbours = bez ? `$${a3}$ and $${b2}$` : `the tangents $${a3}$ and $${b2}$`;
  const carries = onScreen(
    `The joint $${a4} = ${b1}$ is one handle: dragging it carries ${neighbours} along.`,
    `The joint $${a4} = ${b1}$ is one handle: ${neighbours} move with it.`,
  );
  const rule: (string | ScreenWords)[] =
    level === 'C0'
      ? [carries, ' Every other point moves on its own.']
      : [
          onScreen(
            'Drag a point and its segment keeps the shape you give it',
            'Each segment keeps the shape its points are given',
          ),
          `; across the joint only ${names(enforcedRows(level, basis), j + 1, 0)} to keep ${level} (or ${names(enforcedEndRows(level, basis), j, bez ? 3 : 1)}, `,
          onScreen(`when you drag ${second}`, `when a point of ${second} moves`),
          '). ',
          carries,
        ];
  // Bezier C2: P5, P6, P7 follow the neighbour, so only P8 is the segment's own.
  const ripple =
    level === 'C2' && n > 2
      ? ` With $C^2$ a segment keeps one point of its own (here $${tex(rowLabel(basis, j + 1, bez ? 3 : 1))}$): a change runs down the whole chain and grows about 3.7 times at every joint — one reason long $C^2$ curves are built as B-splines.`
      : '';
  return { held: held[level], rule: [...rule, ripple] };
}

/** "Joint 1: C0, G1 hold; C1, G2, C2 fail." for the live region. */
export function describeHolds(report: JointReport, j: number): string {
  const holds = CONTINUITY_LEVELS.filter((l) => report.holds[l]);
  const fails = CONTINUITY_LEVELS.filter((l) => !report.holds[l]);
  const parts = [
    holds.length ? `${holds.join(', ')} ${holds.length === 1 ? 'holds' : 'hold'}` : '',
    fails.length ? `${fails.join(', ')} ${fails.length === 1 ? 'fails' : 'fail'}` : '',
  ].filter(Boolean);
  return `Joint ${j + 1}: ${parts.join('; ')}.`;
}

export interface Badges {
  readonly element: HTMLElement;
  update(report: JointReport, j: number): void;
}

/** A badge per level with a tick or a cross and the words "holds" / "fails". */
export function createBadges(): Badges {
  const caption = h('span', { class: 'badges-caption', id: 'continuity-badges-caption' });
  const items = CONTINUITY_LEVELS.map((level) => {
    const mark = h('span', { class: 'badge-mark', 'aria-hidden': 'true' });
    const word = h('span', { class: 'badge-word' });
    const li = h(
      'li',
      { class: 'badge', 'data-level': level, title: `${level}: ${LEVEL_MEANING[level]}` },
      mark,
      h('span', { class: 'badge-name', text: level }),
      word,
    );
    return { level, li, mark, word };
  });
  const list = h(
    'ul',
    { class: 'badges', 'aria-labelledby': 'continuity-badges-caption' },
    ...items.map((i) => i.li),
  );
  const element = h('div', { class: 'continuity-badges' }, caption, list);
  let shownJoint = -1;
  return {
    element,
    update(report, j) {
      if (j !== shownJoint) {
        shownJoint = j;
        caption.textContent = `At joint ${j + 1} (t = ${j + 1}):`;
      }
      for (const item of items) {
        const holds = report.holds[item.level];
        const state = holds ? 'true' : 'false';
        if (item.li.dataset.holds === state) continue;
        item.li.dataset.holds = state;
        item.mark.textContent = holds ? '✓' : '✗';
        item.word.textContent = holds ? 'holds' : 'fails';
      }
    },
  };
}

/**
 * A plain-words note when a side of joint j arrives or leaves with no velocity (none above its
 * tolerance, as continuityAt judges it): a tangent of length zero has no direction, so G1 and
 * G2 cannot compare directions there; they hold only because the other side is made to stop
 * too, and the path may turn a corner. Empty when both sides move.
 */
export function zeroTangentNote(j: number, report: JointReport): string {
  const [endMoving, startMoving] = report.moving;
  if (endMoving && startMoving) return '';
  const which =
    !endMoving && !startMoving
      ? `Both segments ${j + 1} and ${j + 2} have zero velocity at joint ${j + 1}`
      : !endMoving
        ? `Segment ${j + 1} arrives at joint ${j + 1} with zero velocity`
        : `Segment ${j + 2} leaves joint ${j + 1} with zero velocity`;
  return `${which}, so the tangent there has no direction and G1 and G2 have no directions to compare: they hold only by stopping both sides at the joint, and the path can turn a sharp corner there.`;
}

/**
 * A gap as the table prints it: 0 when the test says the two values coincide, and otherwise
 * with as many digits as it takes not to read as 0 — so a ✗ never stands beside a gap of "0".
 */
export function gapText(gap: number, coincide: boolean): string {
  return coincide ? '0' : formatShowingSign(gap);
}

/**
 * " (12.5° apart)" beside the velocity gap, when the directions differ visibly, or at all where
 * the directions are why G1 fails (then with the digits it takes to show the angle).
 */
function apartText(report: JointReport): string {
  const degrees = (report.angle * 180) / Math.PI;
  const directionFails = report.holds.C0 && !report.holds.G1 && report.moving.every(Boolean);
  const text = directionFails ? formatShowingSign(degrees) : formatDecimal(degrees);
  return text === '0' ? '' : ` (${text}° apart)`;
}

export interface JointTable {
  readonly element: HTMLElement;
  /** The joint chooser goes here (shown when there are several joints). */
  readonly head: HTMLElement;
  update(j: number, end: JointValues, start: JointValues, report: JointReport): void;
}

const ROWS = [
  { key: 'position', name: 'point', symbol: 'Q', gap: 'positionGap', order: 0 },
  { key: 'velocity', name: 'velocity', symbol: "Q'", gap: 'velocityGap', order: 1 },
  { key: 'acceleration', name: 'acceleration', symbol: "Q''", gap: 'accelerationGap', order: 2 },
] as const;

/** Both sides of the joint, Q_j(1) against Q_{j+1}(0), with the size of each gap. */
export function createJointTable(): JointTable {
  const title = h('h2', { class: 'part-title' });
  const head = h('div', { class: 'joint-head' }, title);
  const endHead = h('th', { scope: 'col' });
  const startHead = h('th', { scope: 'col' });
  const cells = ROWS.map((row) => {
    const end = h('td', { 'data-joint-value': `${row.key}-end` });
    const start = h('td', { 'data-joint-value': `${row.key}-start` });
    const gap = h('td', { 'data-joint-gap': row.key });
    const th = h('th', { scope: 'row' }, `${row.name} `);
    appendChildren(th, appendTexText(h('span'), `$${row.symbol}$`));
    return { row, tr: h('tr', {}, th, end, start, gap), end, start, gap };
  });
  const table = h(
    'table',
    { class: 'readout-table joint-table' },
    h(
      'thead',
      {},
      h('tr', {}, h('td'), endHead, startHead, h('th', { scope: 'col', text: 'gap' })),
    ),
    h('tbody', {}, ...cells.map((c) => c.tr)),
  );
  const note = h('p', { class: 'joint-note', 'data-joint-note': '' });
  const element = h('section', { class: 'part joint-part' }, head, table, note);
  let shownJoint = -1;
  const set = (el: HTMLElement, text: string): void => {
    if (el.textContent !== text) el.textContent = text;
  };
  return {
    element,
    head,
    update(j, end, start, report) {
      if (j !== shownJoint) {
        shownJoint = j;
        title.textContent = `Joint ${j + 1}: where segment ${j + 1} ends and segment ${j + 2} begins (t = ${j + 1})`;
        endHead.textContent = `end of segment ${j + 1} (u = 1)`;
        startHead.textContent = `start of segment ${j + 2} (u = 0)`;
      }
      for (const c of cells) {
        set(c.end, formatPoint(end[c.row.key]));
        set(c.start, formatPoint(start[c.row.key]));
        const gap = gapText(report[c.row.gap], report.coincide[c.row.order]);
        set(c.gap, c.row.key === 'velocity' ? gap + apartText(report) : gap);
      }
      set(note, zeroTangentNote(j, report));
      note.hidden = note.textContent === '';
    },
  };
}
