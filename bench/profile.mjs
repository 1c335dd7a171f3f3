// Attribution of a V8 CPU profile (Chromium's Profiler over CDP) to the app's source files and
// to the parts a store's flush calls, through the build's source maps: a frame's line and column
// say its source file.

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** One line of a source map's `mappings`: [generated column, source index, source line] per segment. */
function decodeLine(line, state) {
  const out = [];
  let column = 0;
  for (const segment of line.split(',')) {
    if (!segment) continue;
    const fields = [];
    let value = 0;
    let shift = 0;
    for (const ch of segment) {
      const digit = B64.indexOf(ch);
      value += (digit & 31) << shift;
      if (digit & 32) shift += 5;
      else {
        fields.push(value & 1 ? -(value >>> 1) : value >>> 1);
        value = 0;
        shift = 0;
      }
    }
    column += fields[0];
    if (fields.length > 1) {
      state.source += fields[1];
      state.line += fields[2];
    }
    out.push([column, fields.length > 1 ? state.source : -1, state.line]);
  }
  return out;
}

/**
 * sourceAt(line, column) for a source map (0-based, as CDP's call frames): the source file and
 * its 1-based line of the segment that covers it, or undefined.
 */
export function sourceLookup(map) {
  const state = { source: 0, line: 0 };
  const lines = map.mappings.split(';').map((line) => decodeLine(line, state));
  return (line, column) => {
    const segments = lines[line] ?? [];
    let hit;
    for (const segment of segments) {
      if (segment[0] > column) break;
      hit = segment;
    }
    return hit === undefined || hit[1] < 0
      ? undefined
      : { source: map.sources[hit[1]], line: hit[2] + 1 };
  };
}

/**
 * The time of each sample of a profile ({ nodes, samples, timeDeltas }) under the store's
 * flush, by part (the source file of the frame the flush called: the listener) and by function
 * (self time, by source file and name), and by source file with all it called (`files`: each file
 * a sample passed through counts it once). `sourceOf(callFrame, withLine)` names a frame's source file (and line);
 * `isFlush(callFrame, callerFrame)` says whether a frame is the flush.
 */
export function flushProfile(profile, sourceOf, isFlush) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const parts = new Map();
  const selfTime = new Map();
  const files = new Map();
  let inFlush = 0;
  let total = 0;
  profile.samples.forEach((id, k) => {
    const dt = (profile.timeDeltas[k + 1] ?? 0) / 1000;
    total += dt;
    // The last sample has no end: nothing to count.
    if (dt === 0) return;
    // The stack from the sampled frame up to the root; the listener is the flush's callee.
    const stack = [];
    for (let at = id; at !== undefined; at = parent.get(at)) stack.push(byId.get(at));
    // The outermost flush: a listener may flush another store.
    const f = stack.findLastIndex((n, i) => isFlush(n.callFrame, stack[i + 1]?.callFrame));
    if (f < 0) return;
    inFlush += dt;
    const listener = f > 0 ? stack[f - 1] : stack[0];
    const part = f > 0 ? sourceOf(listener.callFrame) : '(the flush itself)';
    parts.set(part, (parts.get(part) ?? 0) + dt);
    // Each source file the sample's stack passed through below the flush, counted once.
    for (const file of new Set(stack.slice(0, f + 1).map((n) => sourceOf(n.callFrame))))
      files.set(file, (files.get(file) ?? 0) + dt);
    const leaf = stack[0].callFrame;
    const name = `${sourceOf(leaf, true)} ${leaf.functionName || '(anonymous)'}`;
    selfTime.set(name, (selfTime.get(name) ?? 0) + dt);
  });
  const sorted = (m) => [...m].sort((a, b) => b[1] - a[1]);
  return {
    totalMs: total,
    flushMs: inFlush,
    parts: sorted(parts),
    files: sorted(files),
    self: sorted(selfTime),
  };
}
