/** The app's lazy scene catalog against the scenes themselves (the embed's up-front list). */
import { describe, expect, it } from 'vitest';
import { SCENE_CATALOG, sceneEntry } from '../../src/ui/scenes/catalog';
import { SCENES } from '../../src/ui/scenes/all';

describe('the scene catalog', () => {
  it('lists the scenes in the lecture order, with their own titles and summaries', () => {
    const card = (s: { id: string; title: string; summary: string }) => [s.id, s.title, s.summary];
    expect(SCENE_CATALOG.map(card)).toEqual(SCENES.map(card));
    expect(SCENE_CATALOG.at(-1)?.id).toBe('lab');
  });

  it('loads each entry to the very scene object it names', async () => {
    for (const [i, entry] of SCENE_CATALOG.entries()) {
      expect(await entry.load()).toBe(SCENES[i]);
    }
  });

  it('finds entries by id, and nothing for an unknown one', () => {
    expect(sceneEntry('bezier')?.title).toBe('Bezier curves');
    expect(sceneEntry('nope')).toBeUndefined();
    expect(sceneEntry('')).toBeUndefined();
  });
});
