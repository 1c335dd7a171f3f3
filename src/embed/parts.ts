/** The parts a `<curves-figure>` can show, and the `parts` attribute that picks them. */
import type { PartName } from '../ui/shell/exportSnippets';
import { DEFAULT_PARTS, PART_NAMES } from '../ui/shell/exportSnippets';
import { quote } from '../ui/kit/urlState';

export { DEFAULT_PARTS, PART_NAMES };
export type { PartName };

const isPart = (word: string): word is PartName => (PART_NAMES as readonly string[]).includes(word);

/** Reads `parts="curve plot matrices"` (spaces or commas); unknown words are named politely. */
export function parseParts(raw: string | null): { parts: Set<PartName>; messages: string[] } {
  if (raw === null || raw.trim() === '') return { parts: new Set(DEFAULT_PARTS), messages: [] };
  const parts = new Set<PartName>();
  const unknown: string[] = [];
  for (const word of raw
    .toLowerCase()
    .split(/[\s,]+/)
    .filter(Boolean)) {
    if (isPart(word)) parts.add(word);
    else unknown.push(word);
  }
  const messages = unknown.length
    ? [
        `parts: ${unknown.map((w) => quote(w)).join(', ')} ${unknown.length === 1 ? 'is' : 'are'} not a part; the parts are ${PART_NAMES.join(', ')}.`,
      ]
    : [];
  if (parts.size === 0) {
    messages.push('No part was left to show, so the figure shows its usual parts.');
    return { parts: new Set(DEFAULT_PARTS), messages };
  }
  return { parts, messages };
}
