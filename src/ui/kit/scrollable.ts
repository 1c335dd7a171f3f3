/**
 * A box that scrolls sideways (a wide formula in large projector type, on a
 * narrow screen) takes keyboard focus while it scrolls, so a keyboard user can
 * scroll it too (WCAG 2.1.1); while it fits, it is no tab stop at all.
 */
export function keyboardScrollable(box: HTMLElement, label: string): () => void {
  const sync = (): void => {
    const scrolls = box.scrollWidth > box.clientWidth + 1;
    if (scrolls === box.hasAttribute('tabindex')) return;
    if (scrolls) {
      box.tabIndex = 0;
      // A focusable box needs a role and a name to be announced as what it is.
      box.setAttribute('role', 'region');
      box.setAttribute('aria-label', label);
    } else {
      box.removeAttribute('tabindex');
      box.removeAttribute('role');
      box.removeAttribute('aria-label');
    }
  };
  // The box resizes with the layout, its content with the type size and the TeX.
  const resized = new ResizeObserver(sync);
  const watchContent = (): void => {
    for (const child of box.children) resized.observe(child);
  };
  const changed = new MutationObserver(() => (watchContent(), sync()));
  resized.observe(box);
  watchContent();
  changed.observe(box, { childList: true });
  return () => {
    resized.disconnect();
    changed.disconnect();
  };
}
