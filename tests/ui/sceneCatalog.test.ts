/**
 * The catalogue is the one place that names the scenes (id, title, summary, loader); the
 * embed's eager list (scenes/all.ts) holds the same scenes' code, keyed by its ids.
 */
import { describe, expect, it } from 'vitest';
import { SCENE_CATALOG, sceneEntry } from '../../src/ui/scenes/catalog';
import { sceneDefinition } from '../../src/ui/scenes/all';
import { SCENE_ORDER } from '../../e2e/sceneOrder';

describe('the scene catalogue', () => {
  it('lists the scenes in the lecture order, the lab last, each id once', () => {
    const ids = SCENE_CATALOG.map((s) => s.id);
    expect(ids).toEqual([...SCENE_ORDER]);
    expect(new Set(ids).size).toBe(ids.length);
    for (const s of SCENE_CATALOG) {
      expect(s.title.length, s.id).toBeGreaterThan(0);
      expect(s.summary.length, s.id).toBeGreaterThan(0);
    }
  });

  it('loads each entry to the very code the eager list holds for its id', async () => {
    for (const entry of SCENE_CATALOG) {
      const eager = sceneDefinition(entry.id);
      expect(eager, entry.id).toBeDefined();
      expect(await entry.load(), entry.id).toBe(eager);
    }
  });

  it('finds entries and code by id, and nothing for an unknown one', () => {
    expect(sceneEntry('bezier')?.title).toBe('Bezier curves');
    for (const unknown of ['nope', '', 'constructor', '__proto__', 'toString']) {
      expect(sceneEntry(unknown), unknown).toBeUndefined();
      expect(sceneDefinition(unknown), unknown).toBeUndefined();
    }
  });
});
