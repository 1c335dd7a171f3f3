/**
 * The four slots of the constraints scene, as pure data: each slot is a constraint
 * Q^(k)(t) = G_i, or the slide's mistaken row for Q'(0) (ERRATA item 1). From the slots
 * come the constraint matrix A, its exact inversion, the URL form, and — when A is
 * singular — a plain-words explanation naming the dependent rows. No DOM: runs in Node.
 */
import type { Constraint, DerivativeOrder, InversionResult, RationalMatrix } from '../../../math';
import {
  Rational,
  constraint,
  constraintRow,
  equalsExact,
  hermiteConstraints,
  invertExact,
} from '../../../math';
import { SLIDE_TANGENT_CLAIM, SLIDE_TANGENT_ROW } from '../../../math/slideErrata';

export type Slot =
  { readonly kind: 'constraint'; readonly constraint: Constraint } | { readonly kind: 'slide' };

export type Slots = readonly [Slot, Slot, Slot, Slot];

/** The parameter values the menu offers; any other rational in [0, 1] can be typed. */
export const MENU_TS: readonly Rational[] = [
  Rational.ZERO,
  Rational.of(1, 3),
  Rational.of(1, 2),
  Rational.of(2, 3),
  Rational.ONE,
];

/** Denominators past this make rows nobody can read (t = 1/997 has t^3 = 1/991026973). */
export const MAX_DENOMINATOR = 100n;

export const slot = (derivative: DerivativeOrder, t: number | Rational): Slot => ({
  kind: 'constraint',
  constraint: constraint(derivative, t),
});

export const SLIDE_SLOT: Slot = { kind: 'slide' };

/** The slot that asks what the slide's row claims to ask: Q'(0). */
const CLAIMED_SLOT: Slot = { kind: 'constraint', constraint: SLIDE_TANGENT_CLAIM };

const third = Rational.of(1, 3);
const twoThirds = Rational.of(2, 3);

/** Q(0), Q(1), Q'(0), Q'(1): the Hermite set, in the order of G_h = [P1; P4; R1; R4]. */
export const HERMITE_SLOTS = hermiteConstraints.map((c): Slot => ({
  kind: 'constraint',
  constraint: c,
})) as unknown as Slots;

export interface Preset {
  readonly id: string;
  /** The button's text. */
  readonly label: string;
  readonly slots: Slots;
}

export const PRESETS: readonly Preset[] = [
  { id: 'hermite', label: "Hermite: Q(0), Q(1), Q'(0), Q'(1)", slots: HERMITE_SLOTS },
  {
    id: 'interpolating',
    label: 'Interpolating: Q(0), Q(1/3), Q(2/3), Q(1)',
    slots: [slot(0, 0), slot(0, third), slot(0, twoThirds), slot(0, 1)],
  },
  {
    id: 'slide',
    label: "The slide's row for Q'(0)",
    slots: [slot(0, 0), slot(0, 1), SLIDE_SLOT, slot(1, 1)],
  },
  {
    id: 'twice',
    label: "Singular: Q'(0) twice",
    slots: [slot(0, 0), slot(0, 1), slot(1, 0), slot(1, 0)],
  },
  {
    id: 'second',
    label: "Singular: three Q''(t)",
    slots: [slot(0, 0), slot(2, 0), slot(2, Rational.of(1, 2)), slot(2, 1)],
  },
];

const PRIMES = ['', "'", "''"] as const;

/** "Q(1/3)", "Q'(0)", "Q''(1)" — as the page writes them (and constraintName). */
export function constraintLabel(c: Constraint): string {
  return `Q${PRIMES[c.derivative]}(${c.t.toString()})`;
}

/** What a slot asks, for labels and messages. */
export function slotLabel(s: Slot): string {
  return s.kind === 'slide' ? "Q'(0) as on the slide" : constraintLabel(s.constraint);
}

/** Short name of a slot for the canvas and handle ids: "Q'(0)", or "slide Q'(0)". */
export function slotHandleLabel(s: Slot): string {
  return s.kind === 'slide' ? "slide Q'(0)" : constraintLabel(s.constraint);
}

/** The slot's row of A: T(t), T'(t), T''(t) — or the slide's [0 0 1 1]. */
export function slotRow(s: Slot): readonly Rational[] {
  return s.kind === 'slide' ? SLIDE_TANGENT_ROW : constraintRow(s.constraint);
}

/** 0 for a value (a point), 1 or 2 for a derivative (a vector); the slide's row claims 1. */
export function slotDerivative(s: Slot): DerivativeOrder {
  return s.kind === 'slide' ? SLIDE_TANGENT_CLAIM.derivative : s.constraint.derivative;
}

/** The t the slot speaks about (the slide's row claims t = 0). */
export function slotT(s: Slot): Rational {
  return s.kind === 'slide' ? SLIDE_TANGENT_CLAIM.t : s.constraint.t;
}

export function sameSlot(a: Slot, b: Slot): boolean {
  if (a.kind === 'slide' || b.kind === 'slide') return a.kind === b.kind;
  return (
    a.constraint.derivative === b.constraint.derivative && a.constraint.t.equals(b.constraint.t)
  );
}

export function sameSlots(a: Slots, b: Slots): boolean {
  return a.every((s, i) => sameSlot(s, b[i as 0]));
}

/** A: one row per slot, in the order of G. */
export function slotsMatrix(slots: Slots): RationalMatrix {
  return slots.map(slotRow);
}

// Inverting is cheap, but a drag re-reads M every frame: remember the last few sets.
const inversions = new Map<string, InversionResult>();

/** M = A^-1 exactly, or why there is none (memoised by the slots' URL form). */
export function invertSlots(slots: Slots): InversionResult {
  const key = slotsParam(slots);
  const hit = inversions.get(key);
  if (hit) return hit;
  const result = invertExact(slotsMatrix(slots));
  if (inversions.size > 64) inversions.clear();
  inversions.set(key, result);
  return result;
}

/** Why a typed t can't be used, or undefined when it can. */
export function tProblem(t: Rational): string | undefined {
  if (t.sign() < 0 || t.compare(Rational.ONE) > 0)
    return 'the segment runs over 0 ≤ t ≤ 1, so t must lie in it.';
  if (t.den > MAX_DENOMINATOR)
    return `keep the denominator at most ${MAX_DENOMINATOR} so the rows stay readable.`;
  return undefined;
}

const LETTER: Record<DerivativeOrder, string> = { 0: 'v', 1: 'd', 2: 'dd' };

/** The compact URL token: v0, v1/3, d0, dd1 (value, derivative, second derivative) or slide. */
export function slotToken(s: Slot): string {
  return s.kind === 'slide'
    ? 'slide'
    : `${LETTER[s.constraint.derivative]}${s.constraint.t.toString()}`;
}

/** `c=v0,v1,d0,d1`: the URL form of the four slots. */
export function slotsParam(slots: Slots): string {
  return slots.map(slotToken).join(',');
}

const COMPACT = /^(v|d|dd)([0-9./\s+-]+)$/i;
const LONG = /^Q\s*(['′’]{0,2}|″)\s*\((.+)\)$/i;

export type ParsedSlot = { ok: true; slot: Slot } | { ok: false; why: string };

/** Reads one token: compact (v1/3, d0, dd1), as written (Q(0), Q'(1/3), Q''(1)), or slide. */
export function parseSlotToken(raw: string): ParsedSlot {
  const text = raw.trim();
  if (/^slide$/i.test(text)) return { ok: true, slot: SLIDE_SLOT };
  let derivative: number;
  let tText: string;
  const compact = COMPACT.exec(text);
  const long = LONG.exec(text);
  if (compact) {
    derivative = (compact[1] ?? '').length === 2 ? 2 : compact[1]?.toLowerCase() === 'd' ? 1 : 0;
    tText = compact[2] ?? '';
  } else if (long) {
    const primes = long[1] ?? '';
    derivative = primes === '″' ? 2 : primes.length;
    tText = long[2] ?? '';
  } else {
    return { ok: false, why: "is not a constraint (write v0, d1/3, dd1, or Q(0), Q'(1))." };
  }
  const t = Rational.parse(tText);
  if (t === undefined) return { ok: false, why: `has no readable t (“${tText.trim()}”).` };
  const problem = tProblem(t);
  if (problem) return { ok: false, why: `has t = ${t.toString()}: ${problem}` };
  return { ok: true, slot: slot(derivative as DerivativeOrder, t) };
}

export type ParsedSlots = { ok: true; slots: Slots } | { ok: false; why: string };

/** Reads `c`: four tokens separated by commas (or semicolons). */
export function parseSlotsParam(raw: string): ParsedSlots {
  if (raw.length > 200) return { ok: false, why: 'it is far too long.' };
  // Q'(1/3) contains no comma, so splitting on commas is safe for both forms.
  const tokens = raw.split(/[,;]/);
  if (tokens.length !== 4)
    return { ok: false, why: `a cubic takes exactly 4 constraints, and it has ${tokens.length}.` };
  const slots: Slot[] = [];
  for (const [i, token] of tokens.entries()) {
    const parsed = parseSlotToken(token);
    if (!parsed.ok) return { ok: false, why: `constraint ${i + 1} ${parsed.why}` };
    slots.push(parsed.slot);
  }
  return { ok: true, slots: slots as unknown as Slots };
}

/** "2", "−1", "(1/3)", "(−3/2)": a factor in front of a row, with a typographic minus. */
export function factorText(r: Rational): string {
  const text = r.toString().replace('-', '−');
  return r.isInteger() ? text : `(${text})`;
}

/** "row 2", "2·row 2", "(1/2)·row 2" — a term without its sign. */
function termText(coefficient: Rational, what: string): string {
  const magnitude = coefficient.sign() < 0 ? coefficient.neg() : coefficient;
  return magnitude.equals(Rational.ONE) ? what : `${factorText(magnitude)}·${what}`;
}

/** "2·row 1 − row 3": a combination of rows, signs between the terms. */
export function combinationText(
  combination: readonly { row: number; coefficient: Rational }[],
  name: (row: number) => string = (row) => `row ${row + 1}`,
): string {
  if (combination.length === 0) return '0';
  return combination
    .map(({ row, coefficient }, i) => {
      const term = termText(coefficient, name(row));
      if (i === 0) return coefficient.sign() < 0 ? `−${term}` : term;
      return coefficient.sign() < 0 ? `− ${term}` : `+ ${term}`;
    })
    .join(' ');
}

/** "1", "1 and 2", "1, 2 and 3". */
function listText(items: readonly string[]): string {
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} and ${items[items.length - 1]}`;
}

export interface SingularExplanation {
  /** One sentence per dependent row, naming it and the rows it repeats. */
  readonly dependencies: readonly string[];
  /** What that means for the cubic. */
  readonly consequence: string;
  /** Extra hints that say why this particular set can't work (columns nothing fixes). */
  readonly hints: readonly string[];
}

/** Plain words for a singular A: which constraints repeat which, and why that sinks the cubic. */
export function explainSingular(
  slots: Slots,
  result: Extract<InversionResult, { kind: 'singular' }>,
): SingularExplanation {
  const dependencies = result.dependent.map(({ row, combination }) => {
    const s = slots[row as 0];
    const first = combination[0];
    if (
      combination.length === 1 &&
      first !== undefined &&
      first.coefficient.equals(Rational.ONE) &&
      sameSlot(s, slots[first.row as 0])
    ) {
      return `Constraint ${row + 1} is the same as constraint ${first.row + 1}: ${slotLabel(s)} twice says nothing new, so the cubic is not determined.`;
    }
    if (combination.length === 0) {
      return `Constraint ${row + 1}, ${slotLabel(s)}, has a row of zeros: it constrains nothing.`;
    }
    const others = listText(combination.map((term) => String(term.row + 1)));
    const plural = combination.length > 1 ? 's' : '';
    return `Constraint ${row + 1}, ${slotLabel(s)}, is a combination of constraint${plural} ${others}: row ${row + 1} = ${combinationText(combination)}. Whatever those fix, it repeats (or contradicts), so it adds nothing new.`;
  });
  const independent = result.rank;
  const consequence = `Only ${independent} of the 4 constraints are independent (A has rank ${independent}), so A has no inverse: no basis matrix M, and the cubic is not determined — some geometry gives no cubic at all, the rest gives infinitely many.`;

  const hints: string[] = [];
  const rows = slotsMatrix(slots);
  const columnIsZero = (j: number): boolean => rows.every((r) => r[j]?.isZero() ?? true);
  if (columnIsZero(2) && columnIsZero(3)) {
    hints.push(
      'Every row ends in 0 0: no constraint sees c or d, so the start point and start velocity are free.',
    );
  } else if (columnIsZero(3)) {
    hints.push(
      'Every row ends in 0: with no value constraint Q(t), nothing fixes d — the curve could be shifted anywhere.',
    );
  }
  const seconds = slots.filter((s) => slotDerivative(s) === 2 && s.kind === 'constraint').length;
  if (seconds >= 3) {
    hints.push(
      "T''(t) = [6t 2 0 0] has room for only a and b: at most two second derivatives can be independent.",
    );
  }
  return { dependencies, consequence, hints };
}

/** Whether the four slots are the Hermite set in the lecture's order (so M should be M_h). */
export function isHermite(slots: Slots): boolean {
  return sameSlots(slots, HERMITE_SLOTS);
}

export function hasSlideRow(slots: Slots): boolean {
  return slots.some((s) => s.kind === 'slide');
}

/** The same slots with the slide's row replaced by the correct T'(0). */
export function corrected(slots: Slots): Slots {
  return slots.map((s) => (s.kind === 'slide' ? CLAIMED_SLOT : s)) as unknown as Slots;
}

/** a = b exactly, re-exported for the scene's checks (A·M = I, M = M_h). */
export const sameMatrix = equalsExact;
