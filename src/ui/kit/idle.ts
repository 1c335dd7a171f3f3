/** Work for when the page has nothing else to do. */

/** Runs `task` when the page is idle (soon, where the browser cannot say). */
export function whenIdle(task: (deadline?: IdleDeadline) => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(task, { timeout: 2000 });
  else setTimeout(() => task(), 200);
}
