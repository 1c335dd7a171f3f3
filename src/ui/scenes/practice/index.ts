/**
 * Scene `practice`: generated exercises on every idea of the lecture (src/practice), typed
 * answers checked exactly, worked solutions, "See it live" in the scene of the exercise.
 *
 * URL: `kind=<kind>&seed=<n>`, or `set=<set>&seed=<n>&item=<k>` (src/practice/location.ts).
 * The store holds the location; what a student types, and the matching drags, are the
 * exercise's own (exerciseView.ts), so undo is theirs, not the store's.
 */
import './practice.css';
import type { PracticeLocation } from '../../../practice';
import { practiceParams, readPracticeLocation } from '../../../practice';
import { defineScene } from '../../kit/scene';
import { onScreen } from '../../kit/texText';
import { buildPractice } from './build';

/** The URL's parameters of a location, without `scene` (the app adds it). */
function ownParams(location: PracticeLocation): Record<string, string> {
  const params = practiceParams(location);
  delete params.scene;
  return params;
}

export const scene = defineScene<PracticeLocation>({
  intro: [
    [
      onScreen(
        'Compute it by hand, type your answer and check it: integers, fractions ($3/8$) and decimals ($0.375$) are read exactly.',
        'Compute it by hand and write your answer down: integers, fractions ($3/8$) or decimals ($0.375$).',
      ),
      ' Each exercise comes from its seed, so the same link shows the same numbers on every screen.',
    ],
  ],
  parse(params) {
    const { location, messages } = readPracticeLocation(params);
    return { value: location, messages };
  },
  params: ownParams,
  build: buildPractice,
});
