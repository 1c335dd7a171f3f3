/** Work for when the page has nothing else to do. */

/**
 * Runs `task` when the page is idle, and at the latest after `timeoutMs` (soon, where the
 * browser cannot say). Returns the function that cancels it.
 */
export function whenIdle(task: (deadline?: IdleDeadline) => void, timeoutMs = 2000): () => void {
  if (typeof requestIdleCallback === 'function') {
    const id = requestIdleCallback(task, { timeout: timeoutMs });
    return () => cancelIdleCallback(id);
  }
  const id = setTimeout(() => task(), Math.min(200, timeoutMs));
  return () => clearTimeout(id);
}
