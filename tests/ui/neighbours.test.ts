// @vitest-environment happy-dom
/**
 * The next and previous scenes made ready at idle (src/ui/shell/neighbours.ts): their code
 * fetched and their prerendered formulas taken into the typeset cache, once each, after the
 * scene shown has had its time; nothing once the scene is left.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { clearTypesets, hasTypeset } from '../../src/ui/kit/texCache';
import { SCENE_CATALOG, sceneEntry, type SceneEntry } from '../../src/ui/scenes/catalog';
import { forgetWarmed, neighboursOf, warmNeighbours } from '../../src/ui/shell/neighbours';

const ids = (entries: readonly SceneEntry[]): string[] => entries.map((e) => e.id);
const entry = (id: string): SceneEntry => sceneEntry(id)!;

/** A prerendered page holding one formula, typeset as KaTeX writes it. */
function pageWith(tex: string): { scene: string; body: HTMLElement } {
  const body = document.createElement('body');
  body.innerHTML = `<span class="katex"><span class="katex-mathml"><math><semantics><mrow></mrow><annotation encoding="application/x-tex">${tex}</annotation></semantics></math></span></span>`;
  return { scene: 'x', body };
}

describe('neighboursOf: where a step through the lecture goes', () => {
  it('is the next scene, then the previous one, in the catalogue’s order', () => {
    const order = ids(SCENE_CATALOG);
    const at = order.indexOf('bezier');
    expect(ids(neighboursOf(entry('bezier')))).toEqual([order[at + 1], order[at - 1]]);
    expect(ids(neighboursOf(SCENE_CATALOG[0]!))).toEqual([order[1]]);
    expect(ids(neighboursOf(SCENE_CATALOG.at(-1)!))).toEqual([order.at(-2)]);
  });
});

describe('warmNeighbours: the neighbours fetched while the page is idle', () => {
  const asked: string[] = [];
  const loads = new Map<string, ReturnType<typeof vi.fn>>();

  beforeEach(() => {
    vi.useFakeTimers();
    clearTypesets();
    forgetWarmed();
    asked.length = 0;
    window.__curvesLabScenePage = (scene) => {
      asked.push(scene);
      return Promise.resolve(pageWith(`\\text{${scene}}`));
    };
    for (const e of SCENE_CATALOG) {
      const load = vi.fn(() => Promise.resolve(undefined as never));
      loads.set(e.id, load);
      vi.spyOn(e, 'load').mockImplementation(load);
    }
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.restoreAllMocks();
    delete window.__curvesLabScenePage;
  });

  it('waits for the scene to settle, then fetches the next scene and the previous one', async () => {
    const [next, prev] = ids(neighboursOf(entry('hermite')));
    warmNeighbours(entry('hermite'));
    await vi.advanceTimersByTimeAsync(1900);
    expect(asked, 'nothing while the scene shown settles').toEqual([]);
    await vi.advanceTimersByTimeAsync(2000);
    expect(asked).toEqual([next, prev]);
    expect(loads.get(next!)).toHaveBeenCalledTimes(1);
    expect(loads.get(prev!)).toHaveBeenCalledTimes(1);
    expect(loads.get('hermite')).not.toHaveBeenCalled();
    expect(hasTypeset(`\\text{${next}}`, false), 'the next scene’s formula is cached').toBe(true);
  });

  it('fetches a scene once, however often the lecture passes it', async () => {
    warmNeighbours(entry('hermite'));
    await vi.advanceTimersByTimeAsync(5000);
    const first = asked.length;
    // One step on: the scene before it is warm already and the scene itself was visited.
    const [next] = ids(neighboursOf(entry('hermite')));
    warmNeighbours(entry(next!));
    await vi.advanceTimersByTimeAsync(5000);
    expect(asked.slice(first)).toEqual(ids(neighboursOf(entry(next!))).slice(0, 1));
    expect(new Set(asked).size).toBe(asked.length);
  });

  it('fetches nothing once the scene is left before it settled', async () => {
    const stop = warmNeighbours(entry('summary'));
    await vi.advanceTimersByTimeAsync(1000);
    stop();
    await vi.advanceTimersByTimeAsync(5000);
    expect(asked).toEqual([]);
    expect(vi.getTimerCount()).toBe(0);
  });

  it('still fetches the code where the build has no pages (dev, the single file)', async () => {
    delete window.__curvesLabScenePage;
    warmNeighbours(entry('cubic'));
    await vi.advanceTimersByTimeAsync(5000);
    for (const n of neighboursOf(entry('cubic'))) expect(loads.get(n.id)).toHaveBeenCalled();
  });
});
