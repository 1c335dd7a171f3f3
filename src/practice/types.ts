/**
 * What an exercise is, as data the practice scene renders: givens as TeX, parts to answer
 * (typed cells laid out as the matrix they fill, choices, or a curve to drag), a worked
 * solution, and a link to the scene that shows the same state. Text is plain with `$…$`
 * inline TeX (ui/texText.ts renders it); `tex` fields are display TeX (KaTeX).
 */

import type { BasisId, Constraint, DerivativeOrder, GeometryVector, Rational } from '../math';
import type { RationalMatrix } from '../math';

/** The exercise kinds, one or more per idea of the lecture (PRODUCT.md's contract, its order). */
export type KindId =
  | 'power-basis'
  | 'constraint-row'
  | 'basis-matrix'
  | 'hermite-point'
  | 'hermite-weights'
  | 'bezier-hermite'
  | 'de-casteljau'
  | 'bernstein'
  | 'continuity'
  | 'matching';

export const KIND_IDS: readonly KindId[] = Object.freeze([
  'power-basis',
  'constraint-row',
  'basis-matrix',
  'hermite-point',
  'hermite-weights',
  'bezier-hermite',
  'de-casteljau',
  'bernstein',
  'continuity',
  'matching',
]);

/** s names a kind (for reading a URL). */
export function isKindId(s: string): s is KindId {
  return (KIND_IDS as readonly string[]).includes(s);
}

/** A given of the exercise, typeset in an element `data-matrix="<name>"` (G, C, t, …). */
export interface Given {
  readonly name: string;
  readonly tex: string;
}

/** One typed answer: its accessible label ("M row 2 column 3", "Q(t) x") and exact value. */
export interface Cell {
  readonly label: string;
  readonly answer: Rational;
}

/** A part shown only once another part is answered right with a given option (see README). */
export interface Gate {
  readonly part: string;
  readonly option: string;
}

/** Cells laid out as the matrix or vector they fill, Tab order along the rows. */
export interface GridPart {
  readonly kind: 'grid';
  /** Unique within the exercise: the key of its response. */
  readonly id: string;
  readonly prompt: string;
  /** TeX left of the grid: `\mathbf{Q}(\tfrac{1}{3}) =`. */
  readonly lhsTex: string;
  /** Plain-text names of the rows ("P12") and columns ("x"), for headers; may be empty. */
  readonly rowLabels: readonly string[];
  readonly columnLabels: readonly string[];
  /** rows × columns cells. */
  readonly cells: readonly (readonly Cell[])[];
  /** The answer as the student fills it: lhsTex and the grid of exact values. */
  readonly answerTex: string;
  readonly after?: Gate;
}

export interface ChoiceOption {
  readonly id: string;
  /** Plain text with `$…$` TeX. */
  readonly label: string;
  /** Chosen alone or not at all ("none of them"). */
  readonly exclusive?: boolean;
}

/** Answered by choosing: one option (radio) or a set of them (check boxes). */
export interface ChoicePart {
  readonly kind: 'choice';
  readonly id: string;
  readonly prompt: string;
  readonly multiple: boolean;
  readonly options: readonly ChoiceOption[];
  /** The option ids that are right, together (one for a single choice). */
  readonly answer: readonly string[];
  readonly answerTex: string;
  readonly after?: Gate;
}

/** Drag the handles of `start` until the curve matches `target` (matching.ts scores it). */
export interface MatchPart {
  readonly kind: 'match';
  readonly id: string;
  readonly prompt: string;
  readonly basis: BasisId;
  /** The faint target curve's geometry, and where the student's handles start. */
  readonly target: GeometryVector;
  readonly start: GeometryVector;
  /** Passed when the largest distance between the curves is at most this (world units). */
  readonly threshold: number;
  /** A first hint, before any dragging (matchHint gives one for the current curve). */
  readonly hint: string;
  readonly answerTex: string;
  readonly after?: Gate;
}

export type Part = GridPart | ChoicePart | MatchPart;

/** One step of a worked solution: a sentence, and display TeX when there is a formula. */
export interface Step {
  readonly text: string;
  readonly tex?: string;
}

export interface Solution {
  readonly steps: readonly Step[];
  /** Every part's answer, laid out as it is filled (for `data-matrix="answer"`). */
  readonly answerTex: string;
}

/** "See it live": the URL parameters of a scene in this exercise's state (scene included). */
export interface LiveLink {
  readonly scene: string;
  readonly params: Readonly<Record<string, string>>;
  /** The link's text: "See it live in the Hermite scene". */
  readonly label: string;
}

/** The givens as numbers, per kind: for figures, tests and the determinism snapshot. */
export type ExerciseData =
  | { readonly kind: 'power-basis'; readonly c: RationalMatrix; readonly t: Rational }
  | { readonly kind: 'constraint-row'; readonly derivative: DerivativeOrder; readonly t: Rational }
  | {
      readonly kind: 'basis-matrix';
      readonly constraints: readonly Constraint[];
      readonly singular: boolean;
      /** The column of M asked for (0-based), or undefined for all of M. */
      readonly column: number | undefined;
    }
  | { readonly kind: 'hermite-point'; readonly g: RationalMatrix; readonly t: Rational }
  | { readonly kind: 'hermite-weights'; readonly t: Rational; readonly derivative: 0 | 1 }
  | {
      readonly kind: 'bezier-hermite';
      /** to-hermite: given G_b, find R1, R4; to-bezier: given G_h, find P2, P3. */
      readonly direction: 'to-hermite' | 'to-bezier';
      readonly g: RationalMatrix;
    }
  | { readonly kind: 'de-casteljau'; readonly g: RationalMatrix; readonly t: Rational }
  | { readonly kind: 'bernstein'; readonly n: number; readonly i: number; readonly t: Rational }
  | {
      readonly kind: 'continuity';
      readonly question: 'levels';
      /** Bezier P1..P4 and P5..P8. */
      readonly first: RationalMatrix;
      readonly second: RationalMatrix;
    }
  | {
      readonly kind: 'continuity';
      readonly question: 'place';
      readonly level: 'C1' | 'C2';
      readonly first: RationalMatrix;
      /** The second segment with the answer in place (P5 = P4 given; P6, and for C2 P7, asked). */
      readonly second: RationalMatrix;
    }
  | {
      readonly kind: 'matching';
      readonly basis: BasisId;
      readonly target: RationalMatrix;
      readonly start: RationalMatrix;
    };

export interface Exercise {
  readonly kind: KindId;
  readonly seed: number;
  readonly title: string;
  readonly prompt: string;
  readonly givens: readonly Given[];
  readonly parts: readonly Part[];
  readonly solution: Solution;
  readonly live: LiveLink;
  readonly data: ExerciseData;
}
