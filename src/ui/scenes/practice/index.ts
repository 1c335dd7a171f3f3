/**
 * Scene `practice`: generated exercises on every idea of the lecture (src/practice), typed
 * answers checked exactly, worked solutions, "See it live" in the scene of the exercise.
 *
 * URL: `kind=<kind>&seed=<n>`, or `set=<set>&seed=<n>&item=<k>` (src/practice/location.ts).
 * The entry is the scene's parse and build, nothing else, so it moves onto the kit's scene
 * definition as it stands.
 */
import './practice.css';
import { readPracticeLocation } from '../../../practice';
import type { Scene } from '../../kit/scene';
import { PRACTICE_TITLE, buildPractice } from './build';

export const practiceScene: Scene = {
  id: 'practice',
  title: PRACTICE_TITLE,
  summary:
    'Generated exercises on every idea of the lecture, checked exactly, with worked solutions and the scene in the same state.',
  mount(host, context) {
    const { location, messages } = readPracticeLocation(context.params);
    context.notify(messages);
    return buildPractice(host, context, location);
  },
};
