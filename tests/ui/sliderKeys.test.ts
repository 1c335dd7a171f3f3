/** The keys of every t control: exact steps on the 0.001 grid, clamped to the slider's ends. */
import { describe, expect, it } from 'vitest';
import { moveValue, sliderMove } from '../../src/ui/kit/sliderKeys';

const press = (key: string, mods: { shift?: boolean; alt?: boolean; ctrl?: boolean } = {}) => ({
  key,
  shiftKey: mods.shift ?? false,
  altKey: mods.alt ?? false,
  ctrlKey: mods.ctrl ?? false,
  metaKey: false,
});

const after = (key: ReturnType<typeof press>, value: number, min = 0, max = 1) => {
  const move = sliderMove(key);
  return move && moveValue(move, value, min, max);
};

describe('slider keys', () => {
  it('arrows step 0.01, Shift 0.1, Alt 0.001; Page Up / Page Down 0.1; Home / End the ends', () => {
    expect(after(press('ArrowRight'), 0.3)).toBe(0.31);
    expect(after(press('ArrowUp'), 0.3)).toBe(0.31);
    expect(after(press('ArrowLeft'), 0.3)).toBe(0.29);
    expect(after(press('ArrowDown'), 0.3)).toBe(0.29);
    expect(after(press('ArrowRight', { shift: true }), 0.31)).toBe(0.41);
    expect(after(press('ArrowLeft', { alt: true }), 0.41)).toBe(0.409);
    expect(after(press('PageUp'), 0.409)).toBe(0.509);
    expect(after(press('PageDown'), 0.509)).toBe(0.409);
    expect(after(press('Home'), 0.409)).toBe(0);
    expect(after(press('End'), 0.409)).toBe(1);
  });

  it('stays within the ends, and on the grid even from a value off it', () => {
    expect(after(press('PageUp'), 0.95)).toBe(1);
    expect(after(press('PageDown'), 0.05)).toBe(0);
    expect(after(press('ArrowRight'), 0.2345)).toBe(0.245);
    // The continuity path runs t from 0 to n; the representations' u to 2π.
    expect(after(press('End'), 1.2, 0, 3)).toBe(3);
    expect(after(press('PageUp'), 2.95, 0, 3)).toBe(3);
    expect(after(press('ArrowRight'), Math.PI, 0, 2 * Math.PI)).toBe(3.152);
    expect(after(press('ArrowRight'), NaN)).toBe(0.01);
  });

  it('leaves every other key, and Ctrl or Cmd combinations, to the page', () => {
    for (const key of ['Tab', 'Enter', ' ', 'f', 'p', '?', 'Escape']) {
      expect(sliderMove(press(key)), key).toBeUndefined();
    }
    expect(sliderMove(press('ArrowRight', { ctrl: true }))).toBeUndefined();
    expect(sliderMove({ ...press('PageUp'), metaKey: true })).toBeUndefined();
  });
});
