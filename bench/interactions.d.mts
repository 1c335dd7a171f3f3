export type EventEntry = [name: string, interactionId: number, startTime: number, duration: number];
export interface Interaction {
  id: number;
  start: number;
  duration: number;
  names: string[];
}
export declare const EVENT_TIMING_FLOOR_MS: number;
export declare function interactionsOf(entries: readonly EventEntry[]): Interaction[];
export declare function worstInteraction(
  entries: readonly EventEntry[],
  name: string,
  from?: number,
  to?: number,
): { ms: number; underFloor: boolean; count: number };
