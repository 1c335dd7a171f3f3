// Interaction to next paint from Event Timing entries, as web-vitals counts it: the events of
// one interaction share an interactionId, and the interaction lasts as long as its longest event
// (from the input's timeStamp to the next paint after its handlers). Pointer moves are no
// interaction (they have id 0): a drag's interaction is its pointerdown, pointerup and click.

/** The API reports only events of at least this many ms (its lowest threshold). */
export const EVENT_TIMING_FLOOR_MS = 16;

/**
 * entries: [name, interactionId, startTime, duration]. Returns one { id, start, duration,
 * names } per interaction, in the order they started.
 */
export function interactionsOf(entries) {
  const byId = new Map();
  for (const [name, id, start, duration] of entries) {
    if (!id) continue;
    const it = byId.get(id) ?? { id, start, duration: 0, names: [] };
    it.start = Math.min(it.start, start);
    it.duration = Math.max(it.duration, duration);
    if (!it.names.includes(name)) it.names.push(name);
    byId.set(id, it);
  }
  return [...byId.values()].sort((a, b) => a.start - b.start);
}

/**
 * The latency of the interactions that started within [from, to] and include an event named
 * `name`: the longest of them. None reported means every one was under the API's floor, so
 * the floor is the honest upper bound (flagged `underFloor`).
 */
export function worstInteraction(entries, name, from = -Infinity, to = Infinity) {
  const hits = interactionsOf(entries).filter(
    (it) => it.names.includes(name) && it.start >= from && it.start <= to,
  );
  if (hits.length === 0) return { ms: EVENT_TIMING_FLOOR_MS, underFloor: true, count: 0 };
  return { ms: Math.max(...hits.map((it) => it.duration)), underFloor: false, count: hits.length };
}
