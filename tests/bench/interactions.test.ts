/**
 * The bench's interaction to next paint (bench/interactions.mjs): Event Timing entries grouped
 * by interaction, as web-vitals counts INP.
 */
import { describe, expect, it } from 'vitest';
import {
  EVENT_TIMING_FLOOR_MS,
  interactionsOf,
  worstInteraction,
  type EventEntry,
} from '../../bench/interactions.mjs';

// A drag (pointerdown … pointerup, click: one interaction), moves between (no interaction),
// then two basis switches from the keyboard.
const ENTRIES: EventEntry[] = [
  ['pointerover', 0, 90, 16],
  ['pointerdown', 7, 100, 96],
  ['pointerup', 7, 2100, 24],
  ['click', 7, 2100, 24],
  ['keydown', 9, 3000, 40],
  ['keyup', 9, 3080, 16],
  ['keydown', 11, 3400, 72],
];

describe('interactionsOf', () => {
  it('groups events by interactionId, each lasting as long as its longest event', () => {
    expect(interactionsOf(ENTRIES)).toEqual([
      { id: 7, start: 100, duration: 96, names: ['pointerdown', 'pointerup', 'click'] },
      { id: 9, start: 3000, duration: 40, names: ['keydown', 'keyup'] },
      { id: 11, start: 3400, duration: 72, names: ['keydown'] },
    ]);
  });
});

describe('worstInteraction', () => {
  it('takes the longest interaction with the named event inside the window', () => {
    expect(worstInteraction(ENTRIES, 'pointerdown', 0, 2900)).toEqual({
      ms: 96,
      underFloor: false,
      count: 1,
    });
    expect(worstInteraction(ENTRIES, 'keydown', 2900)).toEqual({
      ms: 72,
      underFloor: false,
      count: 2,
    });
  });

  it('reads "at most the floor" when every interaction was too quick to be reported', () => {
    expect(worstInteraction(ENTRIES, 'keydown', 0, 2900)).toEqual({
      ms: EVENT_TIMING_FLOOR_MS,
      underFloor: true,
      count: 0,
    });
  });
});
