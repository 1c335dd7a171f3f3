import { describe, expect, it } from 'vitest';
import {
  checkChoice,
  checkExercise,
  checkGrid,
  checkPart,
  generateExercise,
} from '../../src/practice';
import type { ChoicePart } from '../../src/practice';
import { grid, rightResponse } from './support';

const levels = (): ChoicePart => {
  const part = generateExercise('continuity', 7).parts[0];
  if (part?.kind !== 'choice') throw new Error('choice');
  return part;
};

describe('checking a grid', () => {
  const part = grid(generateExercise('hermite-point', 7), 'Q'); // Q = (33/32, 133/32)

  it('marks each cell right, wrong, empty or malformed, and the part by the worst of them', () => {
    const v = checkGrid(part, [['33/32', '4']]);
    expect(v.status).toBe('wrong');
    expect(v.kind === 'grid' && v.cells[0]!.map((c) => c.status)).toEqual(['right', 'wrong']);
    expect(checkGrid(part, [['33/32', '']]).status).toBe('incomplete');
    expect(checkGrid(part, [['1.03125', '4.15625']]).status).toBe('right');
    const malformed = checkGrid(part, [['33//32', '133/32']]);
    expect(malformed.status).toBe('incomplete');
    expect(malformed.kind === 'grid' && malformed.cells[0]![0]!.message).toContain(
      '“33//32” is not a number',
    );
  });

  it('takes missing rows and cells as empty, and a response of another kind as none', () => {
    expect(checkGrid(part, []).status).toBe('incomplete');
    expect(checkGrid(part, undefined).status).toBe('incomplete');
    expect(checkPart(part, { kind: 'choice', chosen: ['x'] }).status).toBe('incomplete');
  });
});

describe('checking a choice', () => {
  it('is right for exactly the right set, in any order, and wrong for any other', () => {
    const e = generateExercise('continuity', 2); // all four hold
    const part = e.parts[0] as ChoicePart;
    expect(checkChoice(part, ['C2', 'C0', 'G1', 'C1']).status).toBe('right');
    expect(checkChoice(part, ['C0', 'G1', 'C1']).status).toBe('wrong');
    expect(checkChoice(part, ['C0', 'G1', 'C1', 'C2', 'C2']).status).toBe('right');
    expect(checkChoice(part, []).status).toBe('incomplete');
    expect(checkChoice(part, ['bogus']).status).toBe('incomplete');
  });

  it('takes “none of them” alone, and says so politely', () => {
    const part = levels(); // none hold
    expect(checkChoice(part, ['none']).status).toBe('right');
    const both = checkChoice(part, ['none', 'C0']);
    expect(both.status).toBe('incomplete');
    expect(both.kind === 'choice' && both.message).toBe(
      '“None of them” goes alone: choose it, or the ones that hold.',
    );
    expect(checkChoice(part, ['C0']).status).toBe('wrong');
  });

  it('wants one option where only one is asked for', () => {
    const e = generateExercise('basis-matrix', 7);
    const part = e.parts.find((p) => p.id === 'cubic') as ChoicePart;
    const v = checkChoice(part, ['cubic', 'none']);
    expect(v.status).toBe('incomplete');
    expect(v.kind === 'choice' && v.message).toBe('Choose one answer.');
  });
});

describe('checking an exercise', () => {
  it('reports what is entered, wrong, malformed and solved', () => {
    const e = generateExercise('power-basis', 7);
    expect(checkExercise(e, {})).toMatchObject({
      solved: false,
      anyEntered: false,
      anyWrong: false,
      anyMalformed: false,
    });
    expect(checkExercise(e, { Q: { kind: 'grid', cells: [['  ', '']] } }).anyEntered).toBe(false);
    const partial = checkExercise(e, { Q: { kind: 'grid', cells: [['-113/27', '']] } });
    expect(partial).toMatchObject({ solved: false, anyEntered: true, anyWrong: false });
    expect(checkExercise(e, { Q: { kind: 'grid', cells: [['0', '']] } }).anyWrong).toBe(true);
    expect(checkExercise(e, { Q: { kind: 'grid', cells: [['1/0', '']] } }).anyMalformed).toBe(true);
    expect(checkExercise(e, rightResponse(e))).toMatchObject({
      solved: true,
      anyWrong: false,
      open: ['Q', "Q'"],
    });
  });

  it('does not change what was typed', () => {
    const e = generateExercise('power-basis', 7);
    const cells = [[' −113/27 ', '1,74']];
    const response = { Q: { kind: 'grid' as const, cells } };
    checkExercise(e, response);
    expect(cells).toEqual([[' −113/27 ', '1,74']]);
  });
});
