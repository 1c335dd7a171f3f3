/**
 * Chromium's trace of what the page's main thread did while a test acted: the complete events
 * ('X') of the renderer's main thread, for the specs that count layouts and restyles.
 */
import type { Page } from '@playwright/test';

export interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  args?: {
    name?: string;
    elementCount?: number;
    beginData?: {
      dirtyObjects?: number;
      stackTrace?: { functionName: string; url: string }[];
    };
  };
}

/** Runs `act` under tracing with `categories`; returns the main thread's complete events. */
export async function traceMainThread(
  page: Page,
  categories: string[],
  act: () => Promise<void>,
): Promise<TraceEvent[]> {
  const browser = page.context().browser()!;
  await browser.startTracing(page, { categories });
  await act();
  const events = (
    JSON.parse((await browser.stopTracing()).toString()) as { traceEvents: TraceEvent[] }
  ).traceEvents;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  if (!main) throw new Error('no renderer main thread in the trace');
  return events.filter(
    (e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur !== undefined,
  );
}
