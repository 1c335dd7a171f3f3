import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { loadEssentialFonts } from '../../src/embed/fonts';

// Vitest hands a stylesheet's `?raw` over empty; the faces are read from KaTeX's own file.
vi.mock('katex/dist/katex.min.css?raw', async () => {
  const { readFileSync } = await import('node:fs');
  return { default: readFileSync('node_modules/katex/dist/katex.min.css', 'utf8') };
});

/** A face whose download the test finishes (or never finishes). */
class TestFace {
  static made: TestFace[] = [];
  status = 'unloaded';
  #done!: () => void;
  readonly #loaded = new Promise<void>((r) => (this.#done = r));
  constructor(readonly family: string) {
    TestFace.made.push(this);
  }
  load(): Promise<void> {
    return this.#loaded;
  }
  finish(): void {
    this.status = 'loaded';
    this.#done();
  }
}

/** A course page's document as far as the faces need one. */
const page = (): Document => ({ fonts: { add: () => undefined } }) as unknown as Document;

describe('loadEssentialFonts: the wait before a figure is shown', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    TestFace.made = [];
    vi.stubGlobal('FontFace', TestFace);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('leaves no timer once the faces have come (a page adding and removing figures)', async () => {
    const doc = page();
    const waiting = loadEssentialFonts(doc);
    expect(TestFace.made.length).toBeGreaterThan(3);
    expect(vi.getTimerCount()).toBe(1);
    TestFace.made.forEach((f) => f.finish());
    await waiting;
    expect(vi.getTimerCount()).toBe(0);
  });

  it('is one wait a document, however many figures ask', async () => {
    const doc = page();
    const first = loadEssentialFonts(doc);
    expect(loadEssentialFonts(doc)).toBe(first);
    expect(vi.getTimerCount()).toBe(1);
    expect(loadEssentialFonts(page())).not.toBe(first);
  });

  it('shows the figure after 3 s when the faces never come', async () => {
    let shown = false;
    void loadEssentialFonts(page()).then(() => (shown = true));
    await vi.advanceTimersByTimeAsync(2999);
    expect(shown).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(shown).toBe(true);
    expect(vi.getTimerCount()).toBe(0);
  });
});
