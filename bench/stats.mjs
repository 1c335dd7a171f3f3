// Small statistics for the bench: every figure is a median with its spread.

/** The q-quantile (0..1) of numbers, linearly interpolated; NaN for none. */
export function quantile(values, q) {
  const v = values.filter(Number.isFinite).sort((a, b) => a - b);
  if (v.length === 0) return NaN;
  const at = (v.length - 1) * q;
  const lo = Math.floor(at);
  const hi = Math.ceil(at);
  return v[lo] + (v[hi] - v[lo]) * (at - lo);
}

export const median = (values) => quantile(values, 0.5);

/** median, min and max of the figure over several runs. */
export function spread(values) {
  const v = values.filter(Number.isFinite);
  return {
    median: median(v),
    min: v.length ? Math.min(...v) : NaN,
    max: v.length ? Math.max(...v) : NaN,
    runs: v.length,
  };
}

/** Rounds for the JSON: a few significant digits are all a timing has (counts stay exact). */
export function round(x, digits = 3) {
  if (!Number.isFinite(x) || Number.isInteger(x)) return x;
  const scale = 10 ** Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(x))));
  return Math.round(x * scale) / scale;
}

/** Deep copy with every number rounded. */
export function rounded(value, digits = 3) {
  if (typeof value === 'number') return round(value, digits);
  if (Array.isArray(value)) return value.map((v) => rounded(v, digits));
  if (value && typeof value === 'object') {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, rounded(v, digits)]));
  }
  return value;
}
