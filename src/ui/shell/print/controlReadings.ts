/**
 * What a scene's controls are set to, as words for paper: a slider's value, a check box on
 * or off, a menu's choice, the chosen one of a group of options, a typed value. Found
 * through the page's own accessible names (label, aria-label, the group's name), so a new
 * scene's controls read on paper with no list to keep. Numbers the matrices already show
 * (the geometry table, a grid of coefficients) are left to the matrices.
 */

/** Where typed numbers are the matrices' own entries (shown on paper in the matrices). */
const IN_MATRICES = '.geometry-table, .number-grid, table';

/**
 * Controls that act rather than hold a state (Play's pressed look is a moment, not a state), and
 * a figure's own bar, which paper says in words beside the figure (sceneSheet.ts PAPER_WORDS).
 */
const ACTIONS = '.play, .reset, .fit-button, .handle, [data-paper-words]';

/**
 * An element's words, its KaTeX read once: typeset math holds its text three times (MathML,
 * its TeX annotation, the visible boxes), so only the MathML's is kept ("B0,4", not "B0,4B_{0,4}B0,4").
 */
export function plainText(el: Element | null | undefined): string {
  if (!el) return '';
  let source = el;
  if (el.querySelector('.katex')) {
    source = el.cloneNode(true) as Element;
    for (const x of source.querySelectorAll('.katex-html, annotation')) x.remove();
  }
  return (source.textContent ?? '').replace(/\s+/g, ' ').trim();
}

const text = plainText;

/** Hidden from readers inside `root` (a stage that hides the whole scene does not count). */
function hiddenWithin(root: ParentNode, el: Element): boolean {
  const hidden = el.closest('[aria-hidden="true"]');
  return hidden !== null && root !== hidden && (root as Node).contains(hidden);
}

function shown(el: Element): boolean {
  return el.getClientRects().length > 0;
}

/** A control's name as a screen reader would say it (the parts we use). */
export function controlName(el: HTMLElement): string {
  const aria = el.getAttribute('aria-label');
  if (aria) return aria.trim();
  const by = el.getAttribute('aria-labelledby');
  if (by) {
    const names = by
      .split(/\s+/)
      .map((id) => text(el.ownerDocument.getElementById(id)))
      .filter(Boolean);
    if (names.length) return names.join(' ');
  }
  const labels = (el as HTMLInputElement).labels;
  if (labels && labels.length) return text(labels[0]);
  return '';
}

function groupName(el: Element): string {
  const group = el.closest<HTMLElement>('[role="group"], [role="radiogroup"], fieldset');
  if (!group) return '';
  const legend = group.querySelector(':scope > legend');
  return legend ? text(legend) : controlName(group);
}

function readInput(input: HTMLInputElement, seen: Set<string>): string | undefined {
  const name = controlName(input);
  switch (input.type) {
    case 'checkbox':
      return name ? `${name}: ${input.checked ? 'on' : 'off'}` : undefined;
    case 'radio': {
      if (!input.checked) return undefined;
      const group = groupName(input) || input.name;
      if (seen.has(`radio:${group}`)) return undefined;
      seen.add(`radio:${group}`);
      return group ? `${group}: ${name}` : name;
    }
    case 'range': {
      const value = input.getAttribute('aria-valuetext') || input.value;
      return name ? `${name} = ${value}` : undefined;
    }
    case 'button':
    case 'submit':
    case 'reset':
    case 'hidden':
      return undefined;
    default:
      if (input.closest(IN_MATRICES)) return undefined;
      return name && input.value.trim() ? `${name} = ${input.value.trim()}` : undefined;
  }
}

/** The chosen options of each group of toggle buttons ("Constraint sets to try: Hermite"). */
function pressedGroups(root: ParentNode): string[] {
  const out: string[] = [];
  const groups = new Map<string, string[]>();
  for (const button of root.querySelectorAll<HTMLButtonElement>('button[aria-pressed]')) {
    if (button.matches(ACTIONS) || button.closest(ACTIONS) || !shown(button)) continue;
    const group = groupName(button);
    const name = text(button) || controlName(button);
    if (!group) {
      // A toggle on its own: on or off.
      if (name)
        out.push(`${name}: ${button.getAttribute('aria-pressed') === 'true' ? 'on' : 'off'}`);
      continue;
    }
    const chosen = groups.get(group) ?? [];
    if (button.getAttribute('aria-pressed') === 'true') chosen.push(name);
    groups.set(group, chosen);
  }
  for (const [group, chosen] of groups)
    if (chosen.length) out.push(`${group}: ${chosen.join(', ')}`);
  return out;
}

/** Every shown control's state under `root`, in page order, each once. */
export function controlReadings(root: ParentNode): string[] {
  const out: string[] = [];
  const seen = new Set<string>();
  // A plot's own slider (scrubbing t on it) says again what the t control says.
  const hasRange = root.querySelector('input[type="range"]') !== null;
  const selector = hasRange ? 'input, select' : 'input, select, [role="slider"]';
  for (const el of root.querySelectorAll<HTMLElement>(selector)) {
    if (!shown(el) || el.closest(ACTIONS) || hiddenWithin(root, el)) continue;
    let reading: string | undefined;
    if (el instanceof HTMLInputElement) reading = readInput(el, seen);
    else if (el instanceof HTMLSelectElement) {
      if (el.closest(IN_MATRICES)) continue;
      const name = controlName(el);
      const choice = text(el.selectedOptions[0]);
      reading = name && choice ? `${name}: ${choice}` : undefined;
    } else {
      const name = controlName(el);
      const value = el.getAttribute('aria-valuetext') ?? el.getAttribute('aria-valuenow');
      reading = name && value ? `${name} = ${value}` : undefined;
    }
    if (reading && !seen.has(reading)) {
      seen.add(reading);
      out.push(reading);
    }
  }
  for (const reading of pressedGroups(root)) if (!seen.has(reading)) out.push(reading);
  return out;
}
