/** The tab's memory of each scene's state and of typed answers: whatever storage holds or does. */
import { describe, expect, it } from 'vitest';
import {
  MAX_ANSWER_LENGTH,
  MAX_REMEMBERED_LENGTH,
  createTabMemory,
  type MemoryStorage,
} from '../../src/ui/shell/tabMemory';

function fake(): MemoryStorage & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (key) => data.get(key) ?? null,
    setItem: (key, value) => void data.set(key, value),
    removeItem: (key) => void data.delete(key),
  };
}

const KEY = 'curves-lab:scene:hermite';

describe('tab memory: scenes', () => {
  it('gives back what it was given, without the scene id; nothing remembered is no problem', () => {
    const storage = fake();
    const memory = createTabMemory(() => storage);
    expect(memory.recallScene('hermite', 'Hermite curves')).toEqual({});
    memory.rememberScene('hermite', { scene: 'hermite', g: '0,0;3,1;3,6;3,-6', t: '0.4' });
    expect(memory.recallScene('hermite', 'Hermite curves')).toEqual({
      params: { g: '0,0;3,1;3,6;3,-6', t: '0.4' },
    });
    // Each scene its own.
    expect(memory.recallScene('bezier', 'Bezier curves')).toEqual({});
    memory.rememberScene('hermite', undefined);
    expect(storage.data.has(KEY)).toBe(false);
  });

  it('drops what it did not write, and says so once', () => {
    const garbage = [
      '{',
      'null',
      '[1,2]',
      '"g=1"',
      '{"g":7}',
      '{"scene":"lab"}',
      '{"g":{"x":1}}',
      JSON.stringify(Object.fromEntries(Array.from({ length: 40 }, (_, i) => [`k${i}`, 'v']))),
      JSON.stringify({ pad: 'x'.repeat(MAX_REMEMBERED_LENGTH) }),
    ];
    for (const raw of garbage) {
      const storage = fake();
      storage.data.set(KEY, raw);
      const memory = createTabMemory(() => storage);
      const recalled = memory.recallScene('hermite', 'Hermite curves');
      expect(recalled.params, raw.slice(0, 20)).toBeUndefined();
      expect(recalled.problem).toBe(
        'The state this tab remembered for the Hermite curves scene was unreadable, so it opens as new.',
      );
      expect(storage.data.has(KEY)).toBe(false);
      expect(memory.recallScene('hermite', 'Hermite curves')).toEqual({});
    }
  });

  it('keeps a state too long to be one nowhere, and survives storage that throws or is full', () => {
    const storage = fake();
    const memory = createTabMemory(() => storage);
    memory.rememberScene('spline', { p: 'x'.repeat(MAX_REMEMBERED_LENGTH) });
    expect(storage.data.size).toBe(0);

    const blocked = createTabMemory(() => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    });
    expect(() => blocked.rememberScene('hermite', { t: '0.5' })).not.toThrow();
    expect(blocked.recallScene('hermite', 'Hermite curves')).toEqual({});
    expect(blocked.recallAnswer('cubic-constraints')).toBe('');

    const full = fake();
    full.setItem = () => {
      throw new DOMException('Quota exceeded', 'QuotaExceededError');
    };
    const fullMemory = createTabMemory(() => full);
    expect(() => fullMemory.rememberScene('hermite', { t: '0.5' })).not.toThrow();
    expect(() => fullMemory.rememberAnswer('cubic-constraints', '4')).not.toThrow();
    expect(createTabMemory(() => undefined).recallScene('lab', 'Lab')).toEqual({});
  });
});

describe('tab memory: typed answers', () => {
  it('keeps a typed answer, forgets an emptied one, and ignores one too long to be an answer', () => {
    const storage = fake();
    const memory = createTabMemory(() => storage);
    expect(memory.recallAnswer('cubic-constraints')).toBe('');
    memory.rememberAnswer('cubic-constraints', ' 4 ');
    expect(memory.recallAnswer('cubic-constraints')).toBe(' 4 ');
    memory.rememberAnswer('cubic-constraints', '');
    expect(storage.data.size).toBe(0);
    storage.data.set('curves-lab:answer:cubic-constraints', 'x'.repeat(MAX_ANSWER_LENGTH + 1));
    expect(memory.recallAnswer('cubic-constraints')).toBe('');
  });
});
