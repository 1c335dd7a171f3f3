/**
 * Drawing givens that keep every number hand-friendly: a kind proposes numbers from its
 * stream, and a proposal whose givens or answers leave the FRIENDLY bound is drawn again.
 * Every retry comes from the same seeded stream, so the result is still a function of the
 * seed alone; the fallback (a fixed, friendly proposal) is only there so the loop has an end.
 */

import type { Random } from './random';

/** Proposals tried before the fallback is taken (the tests check no seed needs that many). */
export const MAX_ATTEMPTS = 1000;

/** How often a fallback was taken in this process: a diagnostic for the tests (should stay 0). */
export const drawDiagnostics = { fallbacks: 0 };

/** The first proposal that is not undefined, or the fallback. */
export function drawUntil<T>(
  random: Random,
  propose: (random: Random) => T | undefined,
  fallback: () => T,
): T {
  for (let attempt = 0; attempt < MAX_ATTEMPTS; attempt++) {
    const proposal = propose(random);
    if (proposal !== undefined) return proposal;
  }
  drawDiagnostics.fallbacks++;
  return fallback();
}

/** The scenes' titles, for the "See it live" links' text. */
export const SCENE_TITLES: Readonly<Record<string, string>> = {
  cubic: 'the power-basis scene',
  constraints: 'the constraints scene',
  hermite: 'the Hermite scene',
  blending: 'the blending-functions scene',
  continuity: 'the continuity scene',
  bezier: 'the Bezier scene',
  bernstein: 'the Bernstein scene',
  lab: 'the lab',
};

/** "See it live in the Hermite scene". */
export function liveLabel(scene: string): string {
  return `See it live in ${SCENE_TITLES[scene] ?? `the ${scene} scene`}`;
}
