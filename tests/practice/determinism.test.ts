/**
 * The givens of a few seeds of every kind, written down. Instructors project "seed 7" and
 * every student must see the same numbers, today and after the next release: a change that
 * alters what a seed shows fails here. If the change is deliberate (a kind's numbers were
 * unfriendly, say), update these lines knowingly and say so in the commit — old links and
 * printed sheets then show other numbers.
 */
import { describe, expect, it } from 'vitest';
import { KIND_IDS, generateExercise, givensKey, practiceSet } from '../../src/practice';

const table = (seeds: readonly number[]) =>
  KIND_IDS.flatMap((kind) =>
    seeds.map((seed) => `${kind} ${seed}: ${givensKey(generateExercise(kind, seed))}`),
  );

describe('seeds are a contract', () => {
  it('seed 7 and friends show these givens', () => {
    expect(table([0, 7, 2026, 4294967295])).toMatchInlineSnapshot(`
      [
        "power-basis 0: {"kind":"power-basis","c":[["0","2"],["-2","-2"],["-4","2"],["4","-5"]],"t":"1/2"}",
        "power-basis 7: {"kind":"power-basis","c":[["4","-4"],["-3","-4"],["-3","4"],["-3","1"]],"t":"1/3"}",
        "power-basis 2026: {"kind":"power-basis","c":[["-3","-2"],["1","0"],["3","0"],["0","2"]],"t":"3/4"}",
        "power-basis 4294967295: {"kind":"power-basis","c":[["-5","5"],["4","0"],["0","-6"],["4","1"]],"t":"1"}",
        "constraint-row 0: {"kind":"constraint-row","derivative":2,"t":"1"}",
        "constraint-row 7: {"kind":"constraint-row","derivative":2,"t":"1"}",
        "constraint-row 2026: {"kind":"constraint-row","derivative":2,"t":"2/3"}",
        "constraint-row 4294967295: {"kind":"constraint-row","derivative":0,"t":"1/4"}",
        "basis-matrix 0: {"kind":"basis-matrix","constraints":[{"derivative":0,"t":"1/2"},{"derivative":1,"t":"1/2"},{"derivative":1,"t":"3/4"},{"derivative":2,"t":"0"}],"singular":false,"column":3}",
        "basis-matrix 7: {"kind":"basis-matrix","constraints":[{"derivative":0,"t":"3/4"},{"derivative":1,"t":"0"},{"derivative":2,"t":"0"},{"derivative":2,"t":"1/2"}],"singular":false,"column":1}",
        "basis-matrix 2026: {"kind":"basis-matrix","constraints":[{"derivative":1,"t":"1"},{"derivative":2,"t":"1/2"},{"derivative":2,"t":"3/4"},{"derivative":2,"t":"1"}],"singular":true}",
        "basis-matrix 4294967295: {"kind":"basis-matrix","constraints":[{"derivative":0,"t":"1/4"},{"derivative":0,"t":"1"},{"derivative":1,"t":"1/3"},{"derivative":2,"t":"1/2"}],"singular":false}",
        "hermite-point 0: {"kind":"hermite-point","g":[["0","1"],["0","3"],["-3","3"],["-3","1"]],"t":"3/4"}",
        "hermite-point 7: {"kind":"hermite-point","g":[["3","2"],["0","4"],["3","1"],["-3","-3"]],"t":"3/4"}",
        "hermite-point 2026: {"kind":"hermite-point","g":[["3","3"],["4","0"],["-3","3"],["-3","-6"]],"t":"1/2"}",
        "hermite-point 4294967295: {"kind":"hermite-point","g":[["5","2"],["0","5"],["-2","-5"],["-4","4"]],"t":"1/2"}",
        "hermite-weights 0: {"kind":"hermite-weights","t":"3/4","derivative":1}",
        "hermite-weights 7: {"kind":"hermite-weights","t":"1/3","derivative":0}",
        "hermite-weights 2026: {"kind":"hermite-weights","t":"3/4","derivative":1}",
        "hermite-weights 4294967295: {"kind":"hermite-weights","t":"2/3","derivative":1}",
        "bezier-hermite 0: {"kind":"bezier-hermite","direction":"to-hermite","g":[["7","7"],["7","3"],["2","2"],["8","0"]]}",
        "bezier-hermite 7: {"kind":"bezier-hermite","direction":"to-hermite","g":[["4","7"],["4","0"],["1","5"],["7","7"]]}",
        "bezier-hermite 2026: {"kind":"bezier-hermite","direction":"to-hermite","g":[["4","2"],["2","0"],["0","3"],["5","6"]]}",
        "bezier-hermite 4294967295: {"kind":"bezier-hermite","direction":"to-hermite","g":[["0","7"],["0","5"],["1","6"],["8","2"]]}",
        "de-casteljau 0: {"kind":"de-casteljau","g":[["1","4"],["0","1"],["1","0"],["1","1"]],"t":"1/4"}",
        "de-casteljau 7: {"kind":"de-casteljau","g":[["4","1"],["3","1"],["0","0"],["3","4"]],"t":"1/4"}",
        "de-casteljau 2026: {"kind":"de-casteljau","g":[["1","1"],["3","1"],["1","1"],["2","3"]],"t":"1/3"}",
        "de-casteljau 4294967295: {"kind":"de-casteljau","g":[["2","0"],["4","2"],["0","0"],["1","1"]],"t":"3/4"}",
        "bernstein 0: {"kind":"bernstein","n":2,"i":1,"t":"1/3"}",
        "bernstein 7: {"kind":"bernstein","n":5,"i":2,"t":"1/2"}",
        "bernstein 2026: {"kind":"bernstein","n":2,"i":0,"t":"1/2"}",
        "bernstein 4294967295: {"kind":"bernstein","n":4,"i":3,"t":"1/2"}",
        "continuity 0: {"kind":"continuity","question":"levels","first":[["2","6"],["1","1"],["5","2"],["6","5"]],"second":[["4","7"],["5","10"],["9","1"],["12","2"]]}",
        "continuity 7: {"kind":"continuity","question":"levels","first":[["2","2"],["2","4"],["4","0"],["6","3"]],"second":[["7","2"],["6","2"],["8","5"],["12","3"]]}",
        "continuity 2026: {"kind":"continuity","question":"place","level":"C1","first":[["1","4"],["0","1"],["4","6"],["6","1"]],"second":[["6","1"],["8","-4"],["12","1"],["6","3"]]}",
        "continuity 4294967295: {"kind":"continuity","question":"levels","first":[["1","4"],["0","2"],["4","0"],["5","3"]],"second":[["5","3"],["6","6"],["7","2"],["8","6"]]}",
        "matching 0: {"kind":"matching","basis":"bezier","target":[["7","7"],["6","6"],["5","0"],["3","2"]],"start":[["7","7"],["8","4"],["2","-2"],["6","1"]]}",
        "matching 7: {"kind":"matching","basis":"bezier","target":[["3","8"],["6","1"],["6","7"],["8","0"]],"start":[["1","6"],["9","3"],["6","4"],["10","2"]]}",
        "matching 2026: {"kind":"matching","basis":"catmull-rom","target":[["0","2"],["6","6"],["2","8"],["2","1"]],"start":[["2","4"],["6","6"],["-1","10"],["-1","-1"]]}",
        "matching 4294967295: {"kind":"matching","basis":"hermite","target":[["3","6"],["5","0"],["-6","-2"],["3","-2"]],"start":[["5","5"],["7","2"],["-3","-3"],["3","-5"]]}",
      ]
    `);
  });

  it('set review with seed 7 is these exercises', () => {
    expect(practiceSet('review', 7).items.map((item) => `${item.kind} ${item.seed}`))
      .toMatchInlineSnapshot(`
        [
          "power-basis 647811961",
          "constraint-row 1993872735",
          "basis-matrix 651066002",
          "hermite-point 1614229149",
          "hermite-weights 494237120",
          "continuity 3180306893",
          "bezier-hermite 751033718",
          "de-casteljau 1640578525",
          "bernstein 2512294457",
          "matching 3182364609",
        ]
      `);
    expect(practiceSet('mixed', 7).items.map((item) => `${item.kind} ${item.seed}`))
      .toMatchInlineSnapshot(`
        [
          "continuity 894815783",
          "de-casteljau 2804589733",
          "matching 3098680970",
          "hermite-point 786985265",
          "power-basis 300661419",
          "continuity 3048372175",
          "power-basis 2989643407",
          "constraint-row 3763559275",
        ]
      `);
  });
});
