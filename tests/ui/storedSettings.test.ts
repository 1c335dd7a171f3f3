/** Saved display settings: whatever storage holds (or throws), valid settings come out. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  BLOCKED,
  MAX_STORED_LENGTH,
  SETTINGS_KEY,
  readStoredSettings,
  type SettingsStorage,
} from '../../src/ui/kit/storedSettings';

/** A storage holding one value, recording what was removed. */
function fake(value: string | null): SettingsStorage & { removed: string[] } {
  const removed: string[] = [];
  return {
    removed,
    getItem: (key) => (key === SETTINGS_KEY ? value : null),
    removeItem: (key) => void removed.push(key),
  };
}

describe('readStoredSettings', () => {
  it('reads what the app saved, and nothing saved is no problem', () => {
    expect(readStoredSettings(() => fake('{"projector":true}'))).toEqual({ projector: true });
    expect(readStoredSettings(() => fake('{"projector":false}'))).toEqual({ projector: false });
    expect(readStoredSettings(() => fake(null))).toEqual({ projector: false });
    expect(readStoredSettings(() => undefined)).toEqual({ projector: false });
  });

  it('discards garbage JSON, wrong types and huge strings, and says so', () => {
    const bad = [
      '{',
      'not json',
      'undefined',
      '',
      'null',
      'true',
      '[true]',
      '"projector"',
      '{"projector":"true"}',
      '{"projector":1}',
      '{"projector":null}',
      '{}',
      `{"projector":true,"pad":"${'x'.repeat(MAX_STORED_LENGTH)}"}`,
    ];
    for (const raw of bad) {
      const storage = fake(raw);
      const read = readStoredSettings(() => storage);
      expect(read.projector, raw).toBe(false);
      expect(read.problem, raw).toBe('Saved display settings were unreadable and have been reset.');
      expect(storage.removed, raw).toEqual([SETTINGS_KEY]);
    }
  });

  it('survives storage that throws: on access, on reading, on removing', () => {
    const denied = (): never => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    };
    expect(readStoredSettings(denied)).toEqual({ projector: false, problem: BLOCKED });
    expect(readStoredSettings(() => ({ getItem: denied, removeItem: denied }))).toEqual({
      projector: false,
      problem: BLOCKED,
    });
    const stuck = { getItem: () => '{', removeItem: denied };
    expect(readStoredSettings(() => stuck).problem).toMatch(/reset/);
  });

  it('never throws and always gives a boolean, whatever is stored', () => {
    fc.assert(
      fc.property(fc.oneof(fc.string({ unit: 'binary', maxLength: 2000 }), fc.json()), (raw) => {
        const storage = fake(raw);
        const read = readStoredSettings(() => storage);
        expect(typeof read.projector).toBe('boolean');
        const valid = raw === '{"projector":true}' || raw === '{"projector":false}';
        // Anything else that is not exactly { projector: boolean } is reported and removed.
        if (read.problem) expect(storage.removed).toEqual([SETTINGS_KEY]);
        if (valid) expect(read.problem).toBeUndefined();
      }),
      { numRuns: 2000 },
    );
  });
});
